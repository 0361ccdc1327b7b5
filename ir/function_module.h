// One user function of a shader as its own module, with the GLSL signature that goes with it.
// The frontend produces these (frontend::lower_functions) and codegen/header prints them as
// C++; the type lives in ir/ so that codegen needs only the IR, not the frontend.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ir/module.h"
#include "ir/types.h"

namespace fragcheck::ir {

/// One user function of a shader lowered on its own, for calling it from C++ unit tests
/// (codegen/header). Its module's inputs are the `in`/`inout` parameters (in order, named
/// after them); its outputs are the return value (named "return", first, when not void)
/// and the `out`/`inout` parameters; its uniforms are the shader's, with `used` set for the
/// ones the function reads. The body is the shader's lowering (callees inlined), after the
/// global initializers. Derivatives are 0 in these modules: there is no quad.
struct FunctionParam {
  enum class Qualifier : uint8_t { kIn, kOut, kInOut };
  std::string name;
  Type type;
  Qualifier qualifier = Qualifier::kIn;
};
struct FunctionModule {
  std::string name;     // GLSL name ("phongdiffuse")
  std::string mangled;  // glslang's signature ("phongdiffuse(vf3;vf3;"), unique per overload
  Type return_type;
  std::vector<FunctionParam> params;
  int line = 0;         // of the definition
  /// Empty when the function can be generated; otherwise why not ("uses texture lookups").
  std::string cannot_generate;
  Module module;
};

}  // namespace fragcheck::ir
