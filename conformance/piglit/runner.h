// Running a piglit shader_runner file (RUNNER-NOTES.md): its requirements, shaders, uniforms,
// draws and probes, as one case.
#pragma once

#include <string>

#include "conformance/case_result.h"

namespace fragcheck::conformance {

CaseResult run_piglit_file(const std::string& path, const RunOptions& opts);

}  // namespace fragcheck::conformance
