// How GLSL types, names and constants are spelled in an emitted header: GLM types for
// vectors and matrices, std::array for arrays, C++ structs for structs, identifiers that are
// valid C++ and unique within a function, and literals that denote exactly the IR's bits.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "ir/module.h"

namespace fragcheck::codegen::header {

/// The C++ type of a GLSL type: float, int32_t, uint32_t, bool, glm::vec3, glm::ivec2,
/// glm::bvec4, glm::mat3, glm::mat2x4, std::array<T, N>, or the struct's name.
std::string cpp_type(const ir::Type& t);
/// The C++ type of one register.
std::string cpp_scalar(ir::ScalarType t);

/// The C++ expression for register `k` of a value of type `t` held in `base`:
/// "n[1]", "m[2][0]", "lights[1].position[2]".
std::string element_path(const std::string& base, const ir::Type& t, uint32_t k);
/// A readable identifier suffix for register `k` of type `t`: "x", "c1r2", "3", "position_y".
std::string element_suffix(const ir::Type& t, uint32_t k);

/// A GLSL name made a valid C++ identifier ('.' -> '_', C++ keywords get a trailing '_').
std::string identifier(const std::string& glsl_name);

/// The literal for a constant register's bits: "0.5f", "-3", "7u", "true",
/// "std::numeric_limits<float>::infinity()".
std::string literal(ir::ScalarType t, uint32_t bits);

/// Every struct type reachable from `t`, dependencies first, appended once each to `out`.
void collect_structs(const ir::Type& t, std::vector<ir::Type>& out);
/// `struct Name { T field; ... };`
std::string struct_definition(const ir::Type& t);

/// Identifiers in use in one function; unique() hands out "base", then "base_2", ...
class NameTable {
 public:
  void reserve(const std::string& name) { used_.insert(name); }
  std::string unique(const std::string& base);

 private:
  std::set<std::string> used_;
};

}  // namespace fragcheck::codegen::header
