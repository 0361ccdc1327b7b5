// IR passes: free functions over a module, each validated before and after by run_passes().
#pragma once

#include "ir/module.h"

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
/// The standard pipeline: validate, fold, DCE, validate.
void run_passes(Module& m);

}  // namespace fragcheck::ir
