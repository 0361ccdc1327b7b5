// Expected-failure lists (tests/conformance/expected/*.txt): one "case-name  # reason" a line.
// A listed case that fails is expected; one that passes must be removed from the list; a line
// without a reason is refused, so every entry says why it is there.
#pragma once

#include <map>
#include <string>

#include "base/diagnostic.h"

namespace fragcheck::conformance {

/// Case name -> reason. False with a diagnostic naming the file (and line) when it cannot be
/// read or an entry has no reason.
bool read_expected_failures(const std::string& path, std::map<std::string, std::string>* out, Diagnostic* error);

}  // namespace fragcheck::conformance
