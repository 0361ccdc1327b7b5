// The order passes run in, with the validator around each.
#include "ir/passes/passes.h"
#include "ir/validate.h"

namespace fragcheck::ir {

void run_lowering(Module& m, const PassOptions& options) {
  check_valid(m, "lowering");
  lower_precision(m, options.precision, options.precision_exempt, options.precision_exempt_interface);
  check_valid(m, "precision lowering");
  lower_ub_checks(m, options.ub_checks, options.precision);
  check_valid(m, "undefined-operation checks");
}

void run_passes(Module& m, const PassOptions& options) {
  run_lowering(m, options);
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
