// Running several engines on one prepared scene, as `compare` does: the oracles that recompute
// pixels from the interpreter's fragment inputs get them from one untimed interpreter draw,
// made before the first of them runs, that records everything they ask for.
#pragma once

#include <vector>

#include "engines/engine.h"

namespace fragcheck::engines {

/// Runs each engine in order on `in` (whose `capture` is filled here when an engine needs one).
/// An engine that does not apply to the scene gives a failed run saying why.
std::vector<EngineRun> run_engines(const std::vector<Engine*>& engines, const EngineInput& in);

}  // namespace fragcheck::engines
