// `fragcheck --version`: fragcheck's version and what it was built with and runs on — the
// glslang front end, the Mesa the oracle worker loads (asked of the worker itself, so a missing
// or broken worker shows here), the host C++ compiler and runtime headers of the cpp engine.
#pragma once

#include <string>

namespace fragcheck::cli {

std::string version_text();

}  // namespace fragcheck::cli
