// The outcome of one conformance case, shared by every test format and reporter, and the
// options every runner takes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "ir/precision_policy.h"
#include "ir/ub_policy.h"

namespace fragcheck::interp {
class KernelProvider;  // interp/renderer.h
}

namespace fragcheck::conformance {

enum class Outcome { kPass, kFail, kSkip };
const char* outcome_name(Outcome o);

struct CaseResult {
  std::string suite;   // the format: "deqp", "piglit", "texture"
  std::string file;    // the test file the case comes from
  std::string name;    // dEQP: group.sub.case_vertex; piglit: file path relative to tests/
  Outcome outcome = Outcome::kPass;
  std::string reason;  // why it failed or was skipped (first line is the summary)
  double ms = 0;
  std::vector<std::string> warnings;  // undefined operations found (--ub warn), one a line
};

struct RunOptions {
  int threads = 1;  // renderer threads per draw
  /// The evaluator the cases run on: nullptr the interpreter, else compiled kernels (the cpp
  /// engine, engines/registry.h evaluator_kernels).
  const interp::KernelProvider* kernels = nullptr;
  /// The precision fragcheck's evaluators run the cases at (docs/precision.md). Mesa renders
  /// at its own.
  ir::PrecisionPolicy precision = ir::PrecisionPolicy::kFp32;
  /// Undefined operations in the cases' shaders: warnings on the case (warn) or its failure.
  ir::UbPolicy ub = ir::UbPolicy::kOff;
  double mesa_timeout_s = 60;  // formats that also render on Mesa: seconds before a render is killed
  /// Called after the cases of each file ran, with the file (progress reports); may be empty.
  std::function<void(const std::string& file)> file_done;
};

}  // namespace fragcheck::conformance
