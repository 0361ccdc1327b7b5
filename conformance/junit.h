// JUnit XML of case results, the format CI systems and course platforms read: one testsuite,
// one testcase per case (classname = the format), failures and skips with their reasons.
#pragma once

#include <string>
#include <vector>

#include "conformance/case_result.h"

namespace fragcheck::conformance {

std::string junit_xml(const std::vector<CaseResult>& results);

}  // namespace fragcheck::conformance
