// The executor's word policy: how a register holds a value.
//
// - Fp32Policy keeps every register in a 32-bit word. The fp32, fp16 and es-min precisions all
//   run on it: the lower precisions are rounding ops that ir/passes/lower_precision.cpp
//   inserts into the IR, so the executor needs nothing of its own for them.
// - Fp64Policy (the fp64 precision) gives every register a 64-bit word: a float register holds
//   a binary64 value, any other type its 32-bit value in the low half. The stage's interface
//   (uniforms, inputs, outputs) keeps its binary32 layout for the pipeline, converted at the
//   run's entry and exit (docs/precision.md, "fp64").
// The fp32 path is a separate instantiation, so fp64 adds no work to it.
#pragma once

#include <cstdint>

namespace fragcheck::interp {

struct Fp32Policy {
  static constexpr const char* kName = "fp32";
  using Real = float;
  using Word = uint32_t;
  static constexpr bool kWide = false;
};

struct Fp64Policy {
  static constexpr const char* kName = "fp64";
  using Real = double;
  using Word = uint64_t;
  static constexpr bool kWide = true;
};

}  // namespace fragcheck::interp
