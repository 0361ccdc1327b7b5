// Running a dEQP shader-library file (RUNNER-NOTES.md): every case expanded (a "both" case into
// _vertex and _fragment), compiled, linked, drawn and checked as dEQP's ShaderLibrary does.
#pragma once

#include <string>
#include <vector>

#include "conformance/case_result.h"

namespace fragcheck::conformance {

std::vector<CaseResult> run_deqp_file(const std::string& path, const RunOptions& opts);

}  // namespace fragcheck::conformance
