// Running a piglit shader_runner file (RUNNER-NOTES.md): its requirements, shaders, uniforms,
// draws and probes, as one case.
#pragma once

#include <string>

#include "conformance/case_result.h"

namespace fragcheck::conformance {

CaseResult run_piglit_file(const std::string& path, const RunOptions& opts);

/// The case's name: the path below piglit's tests/ ("spec/glsl-1.10/execution/foo.shader_test"
/// for ".../piglit/tests/spec/..."), else the path as given.
std::string piglit_case_name(const std::string& path);

}  // namespace fragcheck::conformance
