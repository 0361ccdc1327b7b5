// The order passes run in, with the validator around each.
#include "ir/passes/passes.h"
#include "ir/validate.h"

namespace fragcheck::ir {

void run_passes(Module& m, PrecisionPolicy policy) {
  check_valid(m, "lowering");
  lower_precision(m, policy);
  check_valid(m, "precision lowering");
  promote_single_assignments(m);
  check_valid(m, "promotion");
  fold_constants(m);
  check_valid(m, "constant folding");
  eliminate_dead_stores(m);
  check_valid(m, "dead store elimination");
  eliminate_dead_code(m);
  check_valid(m, "dead code elimination");
}

}  // namespace fragcheck::ir
