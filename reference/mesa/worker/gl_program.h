// Compiling, linking and feeding uniforms to the request's program.
#pragma once

#include <string>
#include <vector>

#include "reference/gl_renderer.h"
#include "reference/mesa/worker/gl_api.h"

namespace fragcheck::reference::mesa {

/// The text handed to glShaderSource: `source` unchanged when it has a #version line, else
/// with "#version 100\n#line 1\n" in front. dEQP's gles2 texts carry no #version and a desktop
/// context would take them as GLSL 1.10 (MESA-NOTES C.3); fragcheck's frontend defaults to ES
/// 1.00 too, and the #line keeps Mesa's line numbers equal to the user's.
std::string with_version_line(const std::string& source);

/// Compiles both stages and links them into `program` (set whenever a program was created, also
/// when linking failed: the caller deletes it). The shader objects are deleted before returning.
/// On failure returns the message: Mesa's info log with each line prefixed by the file name.
std::string build_program(const GlRenderRequest& request, GLuint& program);

/// Sets each request uniform on the current program, converted to the type GL reports for it.
/// Names without a location are skipped: the compiler removed them. A leaf may start a run of
/// array elements ("a" or "a[1]" with values for several). Returns the first problem, naming
/// the uniform.
std::string set_uniforms(GLuint program, const std::vector<GlUniform>& uniforms);

}  // namespace fragcheck::reference::mesa
