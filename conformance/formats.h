// The test formats `fragcheck test` knows, and running a list of test files through them: each
// file goes to the first format that accepts it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "conformance/test_format.h"

namespace fragcheck::conformance {

/// A fresh instance of every format, in the order `fragcheck test --help` lists them.
std::vector<std::unique_ptr<TestFormat>> make_formats();

/// The first of `formats` that accepts `path`, or nullptr.
TestFormat* format_for(const std::string& path, const std::vector<std::unique_ptr<TestFormat>>& formats);
/// "(expected dEQP shader-library .test files, ...)": what a file of no known format is told.
std::string unknown_format_reason(const std::vector<std::unique_ptr<TestFormat>>& formats);

/// Runs `files` through `formats` (each file by the first format that accepts it; files no
/// format accepts are failed cases naming the known formats). Results come in the order of the
/// files given.
std::vector<CaseResult> run_test_files(const std::vector<std::string>& files, const RunOptions& options,
                                       const std::vector<std::unique_ptr<TestFormat>>& formats);

}  // namespace fragcheck::conformance
