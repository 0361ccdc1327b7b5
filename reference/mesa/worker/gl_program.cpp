#include "reference/mesa/worker/gl_program.h"

#include <algorithm>
#include <string_view>

namespace fragcheck::reference::mesa {
namespace {

constexpr size_t kMaxLogBytes = 64 * 1024;  // a hostile shader can make Mesa's log huge

bool is_version_line(std::string_view line) {
  size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos || line[i] != '#') return false;
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string_view::npos || line.substr(i, 7) != "version") return false;
  return i + 7 == line.size() || line[i + 7] == ' ' || line[i + 7] == '\t' || line[i + 7] == '\r';
}

// "name: " in front of every line, the way compilers print diagnostics.
std::string prefix_lines(const std::string& name, std::string log) {
  if (log.size() > kMaxLogBytes) log = log.substr(0, kMaxLogBytes) + "\n[log truncated]";
  while (!log.empty() &&
         (log.back() == '\n' || log.back() == '\r' || log.back() == ' ' || log.back() == '\0')) {
    log.pop_back();
  }
  std::string out;
  size_t start = 0;
  while (start <= log.size()) {
    const size_t end = std::min(log.find('\n', start), log.size());
    if (!out.empty()) out += '\n';
    out += name + ": " + log.substr(start, end - start);
    start = end + 1;
  }
  return out;
}

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 0)), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log;
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 0)), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  return log;
}

std::string compile(GLenum stage, const std::string& source, const std::string& name,
                    GLuint& shader) {
  const std::string text = with_version_line(source);
  shader = glCreateShader(stage);
  const char* ptr = text.c_str();
  const GLint length = static_cast<GLint>(text.size());
  glShaderSource(shader, 1, &ptr, &length);
  glCompileShader(shader);
  GLint status = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &status);
  if (status == GL_TRUE) return {};
  const std::string log = shader_log(shader);
  const char* stage_name = stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
  if (log.find_first_not_of(" \n\r\t", 0) == std::string::npos) {
    return name + ": " + stage_name + " shader failed to compile (empty info log)";
  }
  return prefix_lines(name, log);
}

}  // namespace

std::string with_version_line(const std::string& source) {
  std::string_view rest(source);
  while (!rest.empty()) {
    const size_t end = rest.find('\n');
    if (is_version_line(rest.substr(0, end))) return source;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return "#version 100\n#line 1\n" + source;
}

std::string build_program(const GlRenderRequest& request, GLuint& program) {
  const std::string vs_name = request.vertex_name.empty() ? "<vertex shader>" : request.vertex_name;
  const std::string fs_name =
      request.fragment_name.empty() ? "<fragment shader>" : request.fragment_name;
  GLuint vs = 0, fs = 0;
  // The worker serves many requests in one context: the shaders go when this returns (once
  // attached, GL keeps them until the program is deleted; glDeleteShader(0) is ignored).
  struct DeleteShaders {
    GLuint& vs;
    GLuint& fs;
    ~DeleteShaders() {
      glDeleteShader(vs);
      glDeleteShader(fs);
    }
  } delete_shaders{vs, fs};
  // Both stages are compiled before reporting, so one message covers both broken files.
  std::string error = compile(GL_VERTEX_SHADER, request.vertex_source, vs_name, vs);
  const std::string fs_error = compile(GL_FRAGMENT_SHADER, request.fragment_source, fs_name, fs);
  if (!fs_error.empty()) error += (error.empty() ? "" : "\n") + fs_error;
  if (!error.empty()) return error;

  program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  GLint status = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &status);
  if (status == GL_TRUE) return {};
  const std::string log = program_log(program);
  const std::string names = vs_name + " + " + fs_name;
  if (log.find_first_not_of(" \n\r\t", 0) == std::string::npos) {
    return names + ": link failed (empty info log)";
  }
  return prefix_lines(names, log);
}

}  // namespace fragcheck::reference::mesa
