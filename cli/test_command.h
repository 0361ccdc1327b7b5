// `fragcheck test FILE...`: runs test files of every format conformance/formats.h knows (dEQP
// .test, piglit .shader_test, texture case .json), prints one line per unexpected failure and a
// summary, writes JUnit XML and the formats' own detail tables on request.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ir/precision_policy.h"
#include "ir/ub_policy.h"

namespace fragcheck::cli {

struct TestOptions {
  std::vector<std::string> files;
  std::string junit;           // JUnit XML output path, or empty
  std::string expected_fail;   // file listing expected failures (one "name  # reason" a line)
  bool verbose = false;        // also print passing and skipped cases
  int threads = 1;
  std::string results;         // texture cases: per-case agreement table (.md or .json), or empty
  double mesa_timeout_s = 60;  // texture cases: seconds before a Mesa render is killed
  std::string engine = "interp";  // the evaluator (engines/registry.h): interp or cpp
  bool list = false;           // print the cases' names instead of running them
  std::optional<ir::PrecisionPolicy> precision;  // the evaluator's precision (default fp32)
  ir::UbPolicy ub = ir::UbPolicy::kWarn;          // undefined operations in the cases' shaders
};

/// Returns the process exit code: 0 when nothing failed unexpectedly, 1 when something did,
/// 2 when the command could not run (unreadable list, unwritable report, unknown engine).
int run_test_command(const TestOptions& opts);

}  // namespace fragcheck::cli
