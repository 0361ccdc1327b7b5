// Precision policies: how float ops round. The executor is a template over the policy, so a
// policy costs nothing per op. fp32 (all float ops in binary32, as desktop GPUs and Mesa's
// softpipe do) is the one implemented; es-min (mediump rounded to binary16) and fp64 follow
// the same shape (docs/interpreter.md).
#pragma once

namespace fragcheck::interp {

struct Fp32Policy {
  static constexpr const char* kName = "fp32";
  /// Rounds a result computed at `precision` into the storage precision. Identity for fp32.
  static float round(float v) { return v; }
};

}  // namespace fragcheck::interp
