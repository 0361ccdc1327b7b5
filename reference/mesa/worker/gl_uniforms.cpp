// Uniform upload for gl_program.h.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "reference/mesa/worker/gl_program.h"

namespace fragcheck::reference::mesa {
namespace {

enum class Scalar { kFloat, kInt, kUint, kBool };

struct TypeInfo {
  Scalar scalar;
  int columns;  // 1 for scalars and vectors
  int rows;     // vector size; matrix rows
  const char* glsl;
  int components() const { return columns * rows; }
};

// clang-format off
std::optional<TypeInfo> type_info(GLenum type) {
  switch (type) {
    case GL_FLOAT: return TypeInfo{Scalar::kFloat, 1, 1, "float"};
    case GL_FLOAT_VEC2: return TypeInfo{Scalar::kFloat, 1, 2, "vec2"};
    case GL_FLOAT_VEC3: return TypeInfo{Scalar::kFloat, 1, 3, "vec3"};
    case GL_FLOAT_VEC4: return TypeInfo{Scalar::kFloat, 1, 4, "vec4"};
    case GL_INT: return TypeInfo{Scalar::kInt, 1, 1, "int"};
    case GL_INT_VEC2: return TypeInfo{Scalar::kInt, 1, 2, "ivec2"};
    case GL_INT_VEC3: return TypeInfo{Scalar::kInt, 1, 3, "ivec3"};
    case GL_INT_VEC4: return TypeInfo{Scalar::kInt, 1, 4, "ivec4"};
    case GL_UNSIGNED_INT: return TypeInfo{Scalar::kUint, 1, 1, "uint"};
    case GL_UNSIGNED_INT_VEC2: return TypeInfo{Scalar::kUint, 1, 2, "uvec2"};
    case GL_UNSIGNED_INT_VEC3: return TypeInfo{Scalar::kUint, 1, 3, "uvec3"};
    case GL_UNSIGNED_INT_VEC4: return TypeInfo{Scalar::kUint, 1, 4, "uvec4"};
    case GL_BOOL: return TypeInfo{Scalar::kBool, 1, 1, "bool"};
    case GL_BOOL_VEC2: return TypeInfo{Scalar::kBool, 1, 2, "bvec2"};
    case GL_BOOL_VEC3: return TypeInfo{Scalar::kBool, 1, 3, "bvec3"};
    case GL_BOOL_VEC4: return TypeInfo{Scalar::kBool, 1, 4, "bvec4"};
    case GL_FLOAT_MAT2: return TypeInfo{Scalar::kFloat, 2, 2, "mat2"};
    case GL_FLOAT_MAT3: return TypeInfo{Scalar::kFloat, 3, 3, "mat3"};
    case GL_FLOAT_MAT4: return TypeInfo{Scalar::kFloat, 4, 4, "mat4"};
    case GL_FLOAT_MAT2x3: return TypeInfo{Scalar::kFloat, 2, 3, "mat2x3"};
    case GL_FLOAT_MAT2x4: return TypeInfo{Scalar::kFloat, 2, 4, "mat2x4"};
    case GL_FLOAT_MAT3x2: return TypeInfo{Scalar::kFloat, 3, 2, "mat3x2"};
    case GL_FLOAT_MAT3x4: return TypeInfo{Scalar::kFloat, 3, 4, "mat3x4"};
    case GL_FLOAT_MAT4x2: return TypeInfo{Scalar::kFloat, 4, 2, "mat4x2"};
    case GL_FLOAT_MAT4x3: return TypeInfo{Scalar::kFloat, 4, 3, "mat4x3"};
    // Every sampler takes its texture unit as one int.
    case GL_SAMPLER_1D: case GL_SAMPLER_2D: case GL_SAMPLER_3D: case GL_SAMPLER_CUBE:
    case GL_SAMPLER_1D_SHADOW: case GL_SAMPLER_2D_SHADOW: case GL_SAMPLER_1D_ARRAY:
    case GL_SAMPLER_2D_ARRAY: case GL_SAMPLER_1D_ARRAY_SHADOW: case GL_SAMPLER_2D_ARRAY_SHADOW:
    case GL_SAMPLER_CUBE_SHADOW: case GL_SAMPLER_2D_RECT: case GL_SAMPLER_2D_RECT_SHADOW:
    case GL_SAMPLER_BUFFER: case GL_SAMPLER_2D_MULTISAMPLE: case GL_SAMPLER_CUBE_MAP_ARRAY:
    case GL_SAMPLER_CUBE_MAP_ARRAY_SHADOW:
    case GL_INT_SAMPLER_1D: case GL_INT_SAMPLER_2D: case GL_INT_SAMPLER_3D:
    case GL_INT_SAMPLER_CUBE: case GL_INT_SAMPLER_1D_ARRAY: case GL_INT_SAMPLER_2D_ARRAY:
    case GL_INT_SAMPLER_2D_RECT: case GL_INT_SAMPLER_BUFFER: case GL_INT_SAMPLER_CUBE_MAP_ARRAY:
    case GL_UNSIGNED_INT_SAMPLER_1D: case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_UNSIGNED_INT_SAMPLER_3D: case GL_UNSIGNED_INT_SAMPLER_CUBE:
    case GL_UNSIGNED_INT_SAMPLER_1D_ARRAY: case GL_UNSIGNED_INT_SAMPLER_2D_ARRAY:
    case GL_UNSIGNED_INT_SAMPLER_2D_RECT: case GL_UNSIGNED_INT_SAMPLER_BUFFER:
    case GL_UNSIGNED_INT_SAMPLER_CUBE_MAP_ARRAY:
      return TypeInfo{Scalar::kInt, 1, 1, "sampler"};
    default: return std::nullopt;
  }
}
// clang-format on

struct ActiveUniform {
  GLenum type = 0;
  GLint size = 1;  // array length, 1 for a non-array
};

// Keyed by the name without the "[0]" GL appends to arrays of basic types, so "a", "a[2]" and
// "s[1].v" all resolve by at most stripping one trailing index.
std::map<std::string, ActiveUniform> active_uniforms(GLuint program) {
  GLint count = 0, max_length = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &max_length);
  std::map<std::string, ActiveUniform> uniforms;
  std::string name(static_cast<size_t>(std::max(max_length, 1)), '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    ActiveUniform u;
    glGetActiveUniform(program, static_cast<GLuint>(i), static_cast<GLsizei>(name.size()), &length,
                       &u.size, &u.type, name.data());
    std::string key(name.data(), static_cast<size_t>(std::max(length, 0)));
    if (key.ends_with("[0]")) key.resize(key.size() - 3);
    uniforms[key] = u;
  }
  return uniforms;
}

struct Target {
  ActiveUniform active;
  int first_element = 0;
};

std::optional<Target> find_uniform(const std::map<std::string, ActiveUniform>& uniforms,
                                   const std::string& name) {
  if (auto it = uniforms.find(name); it != uniforms.end()) return Target{it->second, 0};
  if (!name.ends_with(']')) return std::nullopt;
  const size_t open = name.rfind('[');
  if (open == std::string::npos) return std::nullopt;
  int index = 0;
  const char* first = name.data() + open + 1;
  const char* last = name.data() + name.size() - 1;
  const auto [end, ec] = std::from_chars(first, last, index);
  if (ec != std::errc() || end != last || first == last || index < 0) return std::nullopt;
  if (auto it = uniforms.find(name.substr(0, open)); it != uniforms.end()) {
    return Target{it->second, index};
  }
  return std::nullopt;
}

std::string format_value(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// GL takes ints and uints exactly, so a value that is not one is an error, not a rounding.
std::string to_integers(const GlUniform& u, const TypeInfo& info, std::vector<GLint>& ints,
                        std::vector<GLuint>& uints) {
  for (double v : u.values) {
    if (info.scalar == Scalar::kBool) {
      ints.push_back(v != 0 ? 1 : 0);
      continue;
    }
    const bool integral = std::isfinite(v) && std::floor(v) == v;
    if (info.scalar == Scalar::kInt) {
      if (!integral || v < -2147483648.0 || v > 2147483647.0) {
        return "uniform '" + u.name + "' is " + info.glsl + ": " + format_value(v) +
               " is not a 32-bit int";
      }
      ints.push_back(static_cast<GLint>(v));
    } else {
      if (!integral || v < 0 || v > 4294967295.0) {
        return "uniform '" + u.name + "' is uint: " + format_value(v) + " is not a 32-bit uint";
      }
      uints.push_back(static_cast<GLuint>(v));
    }
  }
  return {};
}

void upload_floats(GLint location, GLsizei count, const TypeInfo& info, const GLfloat* v) {
  if (info.columns == 1) {
    switch (info.rows) {
      case 1:
        glUniform1fv(location, count, v);
        return;
      case 2:
        glUniform2fv(location, count, v);
        return;
      case 3:
        glUniform3fv(location, count, v);
        return;
      default:
        glUniform4fv(location, count, v);
        return;
    }
  }
  // Values arrive column-major, GL's own order, so no transpose.
  switch (info.columns * 10 + info.rows) {
    case 22:
      glUniformMatrix2fv(location, count, GL_FALSE, v);
      return;
    case 33:
      glUniformMatrix3fv(location, count, GL_FALSE, v);
      return;
    case 44:
      glUniformMatrix4fv(location, count, GL_FALSE, v);
      return;
    case 23:
      glUniformMatrix2x3fv(location, count, GL_FALSE, v);
      return;
    case 24:
      glUniformMatrix2x4fv(location, count, GL_FALSE, v);
      return;
    case 32:
      glUniformMatrix3x2fv(location, count, GL_FALSE, v);
      return;
    case 34:
      glUniformMatrix3x4fv(location, count, GL_FALSE, v);
      return;
    case 42:
      glUniformMatrix4x2fv(location, count, GL_FALSE, v);
      return;
    default:
      glUniformMatrix4x3fv(location, count, GL_FALSE, v);
      return;
  }
}

void upload_ints(GLint location, GLsizei count, int rows, const GLint* v) {
  switch (rows) {
    case 1:
      glUniform1iv(location, count, v);
      return;
    case 2:
      glUniform2iv(location, count, v);
      return;
    case 3:
      glUniform3iv(location, count, v);
      return;
    default:
      glUniform4iv(location, count, v);
      return;
  }
}

void upload_uints(GLint location, GLsizei count, int rows, const GLuint* v) {
  switch (rows) {
    case 1:
      glUniform1uiv(location, count, v);
      return;
    case 2:
      glUniform2uiv(location, count, v);
      return;
    case 3:
      glUniform3uiv(location, count, v);
      return;
    default:
      glUniform4uiv(location, count, v);
      return;
  }
}

}  // namespace

std::string set_uniforms(GLuint program, const std::vector<GlUniform>& uniforms) {
  const std::map<std::string, ActiveUniform> active = active_uniforms(program);
  for (const GlUniform& u : uniforms) {
    const GLint location = glGetUniformLocation(program, u.name.c_str());
    if (location < 0) continue;
    const std::optional<Target> target = find_uniform(active, u.name);
    if (!target) return "uniform '" + u.name + "' has a location but is not an active uniform";
    const std::optional<TypeInfo> info = type_info(target->active.type);
    if (!info) {
      return "uniform '" + u.name + "' has GL type " + gl_enum_name(target->active.type) +
             ", which the Mesa oracle cannot set";
    }
    const size_t per_element = static_cast<size_t>(info->components());
    // GL gave the leaf a location, so its index is inside the array; the clamp is for safety.
    const size_t room =
        static_cast<size_t>(std::max(target->active.size - target->first_element, 0));
    const size_t elements = u.values.size() / per_element;
    if (u.values.size() % per_element != 0 || elements > room) {
      std::string shape = info->glsl;
      if (target->active.size > 1) {
        shape.append("[").append(std::to_string(target->active.size)).append("]");
      }
      return "uniform '" + u.name + "' is " + shape + ": " + std::to_string(u.values.size()) +
             " values do not fit (" + std::to_string(per_element) + " per element, room for " +
             std::to_string(room) + (room == 1 ? " element)" : " elements)");
    }
    const auto count = static_cast<GLsizei>(elements);
    if (info->scalar == Scalar::kFloat) {
      std::vector<GLfloat> floats(u.values.begin(), u.values.end());
      upload_floats(location, count, *info, floats.data());
      continue;
    }
    std::vector<GLint> ints;
    std::vector<GLuint> uints;
    if (std::string error = to_integers(u, *info, ints, uints); !error.empty()) return error;
    if (info->scalar == Scalar::kUint)
      upload_uints(location, count, info->rows, uints.data());
    else
      upload_ints(location, count, info->rows, ints.data());
  }
  return {};
}

}  // namespace fragcheck::reference::mesa
