// `fragcheck emit-cpp`: a self-contained C++ header with one inline function per generated
// GLSL function (function_emitter.h), the structs and the Uniforms struct they use, and the
// scalar runtime (runtime/glsl_scalar.h) pasted in, so including it needs only GLM.
#pragma once

#include <string>
#include <vector>

#include "ir/function_module.h"

namespace fragcheck::codegen::header {

struct HeaderOptions {
  std::string namespace_name;  // C++ namespace of the functions ("lighting")
  std::string source_name;     // the shader's file name, for comments
  std::string source_text;     // the shader, for one comment per source line
  bool entry_table = false;    // also emit word-level entry points (entry_table.h)
  std::string precision = "fp32";  // the policy the functions were lowered under, for comments
};

struct HeaderResult {
  std::string text;
  int generated = 0;
  /// Functions left out, one line each: "texlookup (line 12): cannot generate: uses texture lookups".
  std::vector<std::string> skipped;
};

HeaderResult emit_header(const std::vector<ir::FunctionModule>& functions, const HeaderOptions& opts);

/// runtime/glsl_scalar.h as text (embedded at build time).
const std::string& runtime_source();

/// A namespace name from a file name: "examples/lighting.glsl" -> "lighting".
std::string namespace_from_path(const std::string& path);

}  // namespace fragcheck::codegen::header
