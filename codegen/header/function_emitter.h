// One lowered GLSL function (ir::FunctionModule) as a C++ function over GLM values:
// its scalar IR written as straight C++ on locals named after the GLSL variables, with
// native if/loop statements (one lane, so execution masks reduce to control flow).
#pragma once

#include <string>
#include <vector>

#include "ir/function_module.h"

namespace fragcheck::codegen::header {

struct EmitContext {
  std::string file_name;                  // for comments and budget messages
  std::vector<std::string> source_lines;  // the shader, for one comment per source line
  std::string uniforms_type = "Uniforms";
};

/// The `inline` C++ definition of `f`, which must have an empty cannot_generate. Throws
/// std::logic_error on IR the emitter cannot express (an internal error).
std::string emit_function(const ir::FunctionModule& f, const EmitContext& ctx);

/// The C++ declaration line of `f` ("glm::vec3 phongdiffuse(glm::vec3 n, glm::vec3 l)"),
/// with the uniforms parameter when the function reads any uniform.
std::string function_signature(const ir::FunctionModule& f, const EmitContext& ctx);

/// Whether the function reads at least one uniform (so it takes `const Uniforms&`).
bool reads_uniforms(const ir::FunctionModule& f);

}  // namespace fragcheck::codegen::header
