// Precision policies: at what precision a run evaluates each GLSL precision qualifier
// (docs/precision.md). fp32 is binary32 for everything; fp16 and es-min are IR rewrites
// (ir/passes/lower_precision.cpp) that round mediump and lowp values after every op.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fragcheck::ir {

enum class PrecisionPolicy : uint8_t {
  kFp32,   // every float op in binary32, ints 32-bit: desktop GPUs, softpipe; today's results
  kFp16,   // mediump and lowp floats in binary16, their ints 16-bit: mobile GPUs, llvmpipe
  kEsMin,  // the least GLSL ES allows: mediump binary16, lowp fixed point, ints at minimum widths
  kFp64,   // every float op in binary64: the reference the stability report measures against
};

const char* precision_policy_name(PrecisionPolicy p);
/// "fp32", "fp16", "es-min" or "fp64"; nullopt for anything else.
std::optional<PrecisionPolicy> parse_precision_policy(std::string_view name);
/// The accepted names, for help texts and diagnostics: "fp32, fp16, es-min, fp64".
std::string precision_policy_names();

}  // namespace fragcheck::ir
