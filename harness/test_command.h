// `fragcheck test FILE...`: runs dEQP .test, piglit .shader_test and texture case .json files
// (chosen by extension; harness/texture_case.h), prints one line per failing case and a
// summary, writes JUnit XML and the texture cases' per-engine table on request.
#pragma once

#include <string>
#include <vector>

#include "conformance/case_result.h"

namespace fragcheck::interp {
class KernelProvider;  // interp/renderer.h
}

namespace fragcheck::harness {

struct TestOptions {
  std::vector<std::string> files;
  std::string junit;           // JUnit XML output path, or empty
  std::string expected_fail;   // file listing expected failures (one "name  # reason" a line)
  bool verbose = false;        // also print passing and skipped cases
  int threads = 1;
  std::string results;         // texture cases: per-case agreement table (.md or .json), or empty
  double mesa_timeout_s = 60;  // texture cases: seconds before a Mesa render is killed
  std::string engine = "interp";  // or "cpp": compiled C++ kernels (codegen/cpp_engine.h)
};

/// Returns the process exit code: 0 when nothing failed unexpectedly.
int run_test_command(const TestOptions& opts);

struct TextureCaseRow;  // harness/texture_case.h
/// `texture_rows` (optional) receives the texture cases' per-engine rows.
std::vector<conformance::CaseResult> run_test_files(const std::vector<std::string>& files, int threads,
                                                    std::vector<TextureCaseRow>* texture_rows = nullptr,
                                                    double mesa_timeout_s = 60,
                                                    const interp::KernelProvider* kernels = nullptr);
bool write_junit(const std::string& path, const std::vector<conformance::CaseResult>& results);

}  // namespace fragcheck::harness
