// Undefined-operation findings of a draw (docs/precision.md): the stage's Check sites counted
// by each thread's executor are summed, then reported once per source place and wording, as
// "FILE:LINE:COL: warning: undefined: pow(x, y) with x < 0 (1,234 pixels, first at (17, 80))"
// (an error with RenderState::findings_fail).
#pragma once

#include <vector>

#include "interp/executor.h"
#include "interp/renderer.h"
#include "ir/module.h"

namespace fragcheck::interp::pipeline {

/// Adds `from` (one executor's counts) into `into`; the first finding is the smaller key's.
void merge_check_counts(const std::vector<CheckCount>& from, std::vector<CheckCount>* into);

/// One diagnostic per place and wording of the stage `m`'s checks that held.
void report_findings(const ir::Module& m, const std::vector<CheckCount>& counts, const RenderState& state,
                     DrawResult* result);

}  // namespace fragcheck::interp::pipeline
