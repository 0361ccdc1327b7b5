// `fragcheck emit-cpp SHADER [-o FILE.hpp] [--namespace NAME] [--stage vertex|fragment]
// [--entry-table]`:
// writes the C++/GLM header of a shader's functions (codegen/header, docs/codegen-header.md).
#pragma once

#include <optional>
#include <string>

#include "ir/precision_policy.h"

namespace fragcheck::cli {

struct EmitCppOptions {
  std::string shader;
  std::string output;          // empty: standard output
  std::string namespace_name;  // empty: from the file name
  std::string stage;           // empty: from the extension (.vert = vertex, else fragment)
  bool entry_table = false;    // also emit word-level entry points (for differential tests)
  std::optional<ir::PrecisionPolicy> precision;  // the policy (docs/precision.md), default fp32
};

/// 0 on success; 1 when the shader does not compile or no function can be generated (with
/// file:line diagnostics on stderr); 2 when a file cannot be read or written.
int run_emit_cpp_command(const EmitCppOptions& opts);

}  // namespace fragcheck::cli
