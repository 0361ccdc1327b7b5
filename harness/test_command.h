// `fragcheck test FILE...`: runs dEQP .test and piglit .shader_test files (chosen by
// extension), prints one line per failing case and a summary, writes JUnit XML on request.
#pragma once

#include <string>
#include <vector>

#include "conformance/case_result.h"

namespace fragcheck::harness {

struct TestOptions {
  std::vector<std::string> files;
  std::string junit;           // JUnit XML output path, or empty
  std::string expected_fail;   // file listing expected failures (one "name  # reason" a line)
  bool verbose = false;        // also print passing and skipped cases
  int threads = 1;
};

/// Returns the process exit code: 0 when nothing failed unexpectedly.
int run_test_command(const TestOptions& opts);

std::vector<conformance::CaseResult> run_test_files(const std::vector<std::string>& files, int threads);
bool write_junit(const std::string& path, const std::vector<conformance::CaseResult>& results);

}  // namespace fragcheck::harness
