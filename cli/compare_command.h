// `fragcheck compare SCENE`: runs the scene on several engines (engines/registry.h), compares
// each with one reference and prints the error-against-run-time table, then the interpreter
// against every engine; writes images, report.json and an SVG plot on request; sweeps the
// tessellation against the ray-cast analytic surface.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ir/precision_policy.h"
#include "ir/ub_policy.h"

namespace fragcheck::cli {

struct CompareOptions {
  std::string scene;
  std::vector<std::string> engines;  // empty: every engine of the default set that applies
  std::string against;               // reference engine; empty: phong, else mesa-softpipe, else the first
  std::string out_dir;               // images, report.json, error_vs_time.svg; empty = none
  int threads = 0;                   // interpreter threads (0 = one per core)
  std::string sweep;                 // "tessellation=8,16,32"
  double mesa_timeout_s = 120;
  bool strict = false;               // exit 1 when an engine exceeds the tolerance
  std::optional<ir::PrecisionPolicy> precision;   // the evaluators' precision (else the scene's)
  std::vector<ir::PrecisionPolicy> precisions;    // one more row per evaluator and policy: "interp@fp16"
  ir::UbPolicy ub = ir::UbPolicy::kWarn;          // undefined operations in the shaders
  /// "scene" (the scene file's tolerance against --against) or "spec": judge every engine per
  /// pixel against the precision tables' bounds (spec_check/), as well.
  std::string tolerance = "scene";
};

/// Returns the exit code: 0 when every engine ran (and, with strict, stayed within tolerance
/// and, under --tolerance spec, was conformant),
/// 1 when the scene is bad or an engine failed (the others are still reported).
int run_compare_command(const CompareOptions& opts);

}  // namespace fragcheck::cli
