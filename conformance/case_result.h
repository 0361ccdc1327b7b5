// Outcome of one conformance case, shared by every runner and reporter.
#pragma once

#include <string>
#include <vector>

namespace fragcheck::interp {
class KernelProvider;  // interp/renderer.h
}

namespace fragcheck::conformance {

enum class Outcome { kPass, kFail, kSkip };
const char* outcome_name(Outcome o);

struct CaseResult {
  std::string suite;   // "deqp" or "piglit" or "cases"
  std::string file;    // the .test / .shader_test path
  std::string name;    // dEQP: group.sub.case_vertex; piglit: file path relative to tests/
  Outcome outcome = Outcome::kPass;
  std::string reason;  // why it failed or was skipped (first line is the summary)
  double ms = 0;
};

struct RunOptions {
  int threads = 1;  // renderer threads per draw
  const interp::KernelProvider* kernels = nullptr;  // set: the cpp engine (codegen/cpp_engine.h)
};

/// dEQP shader-library file: every case expanded (both -> _vertex and _fragment).
std::vector<CaseResult> run_deqp_file(const std::string& path, const RunOptions& opts);
/// piglit shader_runner file: one case.
CaseResult run_piglit_file(const std::string& path, const RunOptions& opts);

}  // namespace fragcheck::conformance
