// piglit [require] evaluation; see piglit_require.h.
#include "conformance/piglit/require.h"

#include <algorithm>

namespace fragcheck::conformance::piglit {

namespace {

std::string gl_version_name(bool es, int v) {
  return std::string(es ? "GL ES " : "GL ") + std::to_string(v / 10) + "." + std::to_string(v % 10);
}

std::string glsl_version_name(bool es, int v) {
  std::string minor = std::to_string(v % 100);
  if (minor.size() < 2) minor = "0" + minor;
  return std::string(es ? "GLSL ES " : "GLSL ") + std::to_string(v / 100) + "." + minor;
}

/// Limits shared by both flavours. The values are Mesa llvmpipe's (the reference renderer in
/// MESA-NOTES.md), so that a test skips here exactly when it skips there; the engine itself
/// has no such hard limits. GL_MAX_VERTEX_OUTPUT_COMPONENTS stays 0 as shader_runner only
/// queries it on GL >= 3.2 (and never on GLES builds).
std::vector<std::pair<std::string, int64_t>> common_integers() {
  return {
      {"GL_MAX_VERTEX_OUTPUT_COMPONENTS", 0},
      {"GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", 4096},
      {"GL_MAX_VERTEX_UNIFORM_COMPONENTS", 4096},
      {"GL_MAX_VERTEX_ATTRIBS", 16},
      {"GL_MAX_VARYING_COMPONENTS", 128},
      {"GL_NUM_PROGRAM_BINARY_FORMATS", 0},
      {"GL_SUBGROUP_SIZE_KHR", 0},
      {"GL_MAX_TEXTURE_IMAGE_UNITS", kEmulatedTextureUnits},
      {"GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS", kEmulatedTextureUnits},
      {"GL_MAX_DRAW_BUFFERS", kEmulatedDrawBuffers},
      {"GL_MAX_COLOR_ATTACHMENTS", kEmulatedDrawBuffers},
      {"GL_MAX_FRAGMENT_UNIFORM_VECTORS", 1024},
      {"GL_MAX_VERTEX_UNIFORM_VECTORS", 1024},
      {"GL_MAX_VARYING_VECTORS", 32},
  };
}

}  // namespace

bool ContextCaps::has_extension(const std::string& name) const {
  return std::find(extensions.begin(), extensions.end(), name) != extensions.end();
}

const int64_t* ContextCaps::integer(const std::string& name) const {
  for (const auto& [n, v] : integers)
    if (n == name) return &v;
  return nullptr;
}

ContextCaps desktop_caps() {
  ContextCaps c;
  c.es = false;
  c.gl_version = 30;
  c.glsl_version = 130;
  // Only what the engine really implements. gl_FragData[] is core GLSL 1.10, and the engine
  // writes several draw buffers, so ARB_draw_buffers holds.
  c.extensions = {"GL_ARB_draw_buffers"};
  c.integers = common_integers();
  c.integers.push_back({"GL_MAX_VARYING_FLOATS", 128});
  return c;
}

ContextCaps es_caps() {
  ContextCaps c;
  c.es = true;
  c.gl_version = 30;
  c.glsl_version = 300;
  // dFdx/dFdy/fwidth in ES 1.00 need this extension; the engine shades 2x2 quads.
  c.extensions = {"GL_OES_standard_derivatives"};
  c.integers = common_integers();
  return c;
}

RequireResult check_requirements(const ShaderTest& test, TestConfig* config) {
  using Kind = Requirement::Kind;
  using Status = RequireResult::Status;
  RequireResult result;
  auto finish = [&](Status s, int line, std::string reason) {
    result.status = s;
    result.line = line;
    result.reason = std::move(reason);
    return result;
  };

  // parse_required_config / get_required_config: the context flavour comes from the GL line,
  // and an ES GLSL requirement without any GL line is a FAIL.
  bool any_gl = false, es = false, glsl_es_line = false;
  int glsl_es_line_no = 0;
  for (const auto& r : test.requirements) {
    if (r.kind == Kind::kGlVersion) {
      any_gl = true;
      es = es || r.es;
    } else if (r.kind == Kind::kGlslVersion && r.es && r.op == Compare::kGreaterEqual) {
      glsl_es_line = true;
      glsl_es_line_no = r.line;
    }
  }
  if (glsl_es_line && !any_gl)
    return finish(Status::kFail, glsl_es_line_no,
                  "the test requires GLSL ES but specifies no GL requirement");
  config->es = es;
  if (const Requirement* g = test.glsl_requirement()) {
    config->glsl_version = g->version;
    config->glsl_es = g->es;
  }
  for (const auto& r : test.requirements) {
    if (r.kind == Kind::kSize) {
      config->width = r.width;
      config->height = r.height;
    } else if (r.kind == Kind::kDepthBuffer) {
      config->depth_buffer = true;
    }
  }

  // process_requirement, line by line.
  const ContextCaps caps = es ? es_caps() : desktop_caps();
  for (const auto& r : test.requirements) {
    switch (r.kind) {
      case Kind::kGlVersion:
        if (r.es != caps.es || !compare_values(r.version, caps.gl_version, r.op))
          return finish(Status::kSkip, r.line,
                        std::string("requires GL") + (r.es ? " ES " : " ") + compare_name(r.op) +
                            " " + std::to_string(r.version / 10) + "." +
                            std::to_string(r.version % 10) + "; the emulated context is " +
                            gl_version_name(caps.es, caps.gl_version));
        break;
      case Kind::kGlslVersion:
        if (r.op != Compare::kGreaterEqual)
          return finish(Status::kFail, r.line, "unsupported GLSL version comparison (only >=)");
        if (r.es != caps.es || !compare_values(r.version, caps.glsl_version, r.op))
          return finish(Status::kSkip, r.line,
                        "requires " + glsl_version_name(r.es, r.version) +
                            "; the emulated context has " +
                            glsl_version_name(caps.es, caps.glsl_version));
        break;
      case Kind::kExtension:
        if (caps.has_extension(r.name) == r.negated)
          return finish(Status::kSkip, r.line,
                        r.negated ? "requires " + r.name + " to be absent"
                                  : "requires unsupported extension " + r.name);
        break;
      case Kind::kLimit:
      case Kind::kIntQuery: {
        const int64_t* v = caps.integer(r.name);
        if (!v) return finish(Status::kSkip, r.line, "INT query of " + r.name + " is not emulated");
        if (!compare_values(static_cast<double>(r.value), static_cast<double>(*v), r.op))
          return finish(Status::kSkip, r.line,
                        "requires " + r.name + " " + compare_name(r.op) + " " +
                            std::to_string(r.value) + "; the emulated value is " +
                            std::to_string(*v));
        break;
      }
      case Kind::kSso:
      case Kind::kSeparableProgram:
        return finish(Status::kSkip, r.line, "separate shader objects are not supported");
      case Kind::kSpirv:
        // SPIRV YES runs the GLSL sections (as `shader_runner -glsl`); ONLY has no GLSL.
        if (r.name == "ONLY")
          return finish(Status::kSkip, r.line, "SPIR-V only test (no GLSL to compile)");
        break;
      case Kind::kIgnoreMissingUniforms:
        config->ignore_missing_uniforms = true;
        break;
      case Kind::kSize:
      case Kind::kDepthBuffer:
      case Kind::kRlimit:
        break;
      case Kind::kMalformed:
        return finish(Status::kFail, r.line, r.message);
    }
  }
  return result;
}

}  // namespace fragcheck::conformance::piglit
