// piglit [require] evaluation against the GL implementation this runner emulates
// (RUNNER-NOTES A.2). shader_runner picks a context from the GL/GLSL lines, then checks every
// requirement line in order; the first unmet one SKIPs the test and a malformed one FAILs it.
// Engine-free, like the parser.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "conformance/piglit/parser.h"

namespace fragcheck::conformance::piglit {

/// Texture units the emulated implementation reports; the runner checks it against
/// texture::kMaxTextureUnits.
constexpr int kEmulatedTextureUnits = 32;
/// gl_MaxDrawBuffers as frontend::CompileOptions sets it by default.
constexpr int kEmulatedDrawBuffers = 4;

/// What one flavour of the emulated implementation offers. Versions use shader_runner's
/// numbering: GL major*10+minor, GLSL major*100+minor.
struct ContextCaps {
  bool es = false;
  int gl_version = 0;
  int glsl_version = 0;
  std::vector<std::string> extensions;
  /// getint_limits values and `INT GL_...` queries this runner can answer.
  std::vector<std::pair<std::string, int64_t>> integers;

  bool has_extension(const std::string& name) const;
  /// nullptr when the name is unknown.
  const int64_t* integer(const std::string& name) const;
};

/// Desktop: a GL 3.0 compatibility context with GLSL 1.30 (1.10/1.20/1.30 shaders).
ContextCaps desktop_caps();
/// GLES: an ES 3.0 context with GLSL ES 3.00 (ES 1.00 and 3.00 shaders).
ContextCaps es_caps();

/// The configuration shader_runner derives from [require] before any GL call.
struct TestConfig {
  bool es = false;  // GLES context (shader_runner_gles2/3) rather than desktop
  int width = 250, height = 250;
  bool depth_buffer = false;
  /// The GLSL requirement used for #version injection; 0 when the file has none.
  int glsl_version = 0;
  bool glsl_es = false;
  bool ignore_missing_uniforms = false;
};

struct RequireResult {
  enum class Status : uint8_t { kOk, kSkip, kFail };
  Status status = Status::kOk;
  int line = 0;        // the deciding [require] line
  std::string reason;  // empty when kOk
};

/// Decide the configuration (context flavour from the GL/GLSL lines, SIZE, depthbuffer) and
/// evaluate every requirement in file order against desktop_caps() or es_caps().
RequireResult check_requirements(const ShaderTest& test, TestConfig* config);

}  // namespace fragcheck::conformance::piglit
