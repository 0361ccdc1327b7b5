// Uniform values for a draw, addressed the way glGetUniformLocation names them:
// "u", "arr[2]", "s.field", "lights[1].dir". An array name alone means element 0.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "interp/program.h"

namespace fragcheck::interp {

class UniformStore {
 public:
  explicit UniformStore(const Program& program);

  enum class SetStatus { kOk, kNotFound, kTooFewValues, kTooManyValues, kBadPath };

  /// Set the leaf named by `path` from numbers, converted per register type (float, int,
  /// uint, bool = non-zero; samplers take the texture unit). When `values` covers several
  /// consecutive leaves (a whole array or struct), they are filled in order.
  SetStatus set(const std::string& path, const std::vector<double>& values);
  /// Same with raw 32-bit register contents.
  SetStatus set_bits(const std::string& path, const std::vector<uint32_t>& bits);
  /// Type of the leaf a path names, or nullptr.
  const ir::Type* leaf_type(const std::string& path) const;

  /// All register contents of a top-level uniform (zeros until set).
  const std::vector<uint32_t>* values(const std::string& name) const;

 private:
  struct Entry {
    ir::Type type;
    std::vector<uint32_t> bits;
  };
  bool resolve(const std::string& path, Entry** entry, uint32_t* offset, ir::Type* leaf);
  std::map<std::string, Entry> entries_;
};

}  // namespace fragcheck::interp
