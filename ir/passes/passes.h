// IR passes: free functions over a module, each validated before and after by run_passes().
#pragma once

#include "ir/module.h"
#include "ir/precision_policy.h"

namespace fragcheck::ir {

/// Replaces temporaries computed from constants by constants, and ifs on constant conditions
/// by the branch taken (const_fold.cpp).
void fold_constants(Module& m);
/// Removes computations that cannot reach an output, empty control statements, and marks
/// inputs, uniforms and outputs that are never read or written as unused (dce.cpp).
void eliminate_dead_code(Module& m);
/// Turns locals written once outside control flow into temporaries, propagating copies
/// (promote.cpp).
void promote_single_assignments(Module& m);
/// Removes writes to variables that the same block overwrites before any read (dead_stores.cpp).
void eliminate_dead_stores(Module& m);
/// Rounds every mediump and lowp value as the policy says (fp16, es-min), by inserting the
/// rounding ops of ir/semantics.h; nothing for fp32 and fp64 (lower_precision.cpp). In a
/// module evaluated in binary64 (Module::binary64 under fp32, fp16 or es-min) the other values
/// stay binary64, and fp32 rounds every float result to binary32 (FQuantSingle). The ops at
/// the locations in `exact`, and the reads of the uniforms and inputs named in
/// `exact_interface`, keep the evaluator's precision (the stability report's attribution).
void lower_precision(Module& m, PrecisionPolicy policy, const std::vector<SourceLoc>& exact = {},
                     const std::vector<std::string>& exact_interface = {});
/// With `enabled`, adds a check for each operation whose result GLSL ES leaves undefined
/// (pow of a negative base, division by zero, an index out of range, overflow, es-min's
/// ranges ...); without, removes the checks the frontend made (ub_checks.cpp).
void lower_ub_checks(Module& m, bool enabled, PrecisionPolicy policy);

/// What the pipeline lowers besides optimizing.
struct PassOptions {
  PrecisionPolicy precision = PrecisionPolicy::kFp32;
  bool ub_checks = false;  // --ub warn|error
  std::vector<SourceLoc> precision_exempt;            // lower_precision's `exact`
  std::vector<std::string> precision_exempt_interface;  // and its `exact_interface`
};
/// The standard pipeline: validate, lower the precision policy and the checks, promote, fold,
/// DCE, validate.
void run_passes(Module& m, const PassOptions& options = {});
/// The lowering passes alone (for unoptimized IR): precision, then checks.
void run_lowering(Module& m, const PassOptions& options);

}  // namespace fragcheck::ir
