// Running a dEQP shader-library file (RUNNER-NOTES.md): every case expanded (a "both" case into
// _vertex and _fragment), compiled, linked, drawn and checked as dEQP's ShaderLibrary does.
#pragma once

#include <string>
#include <vector>

#include "conformance/case_result.h"

namespace fragcheck::conformance {

std::vector<CaseResult> run_deqp_file(const std::string& path, const RunOptions& opts);

/// The names run_deqp_file would give the file's cases, without running them; false with the
/// parse error ("file:line: message") for a file that does not parse.
bool list_deqp_cases(const std::string& path, std::vector<std::string>* names, std::string* error);

}  // namespace fragcheck::conformance
