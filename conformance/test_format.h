// One interface for the test file formats `fragcheck test` runs: a format recognizes its files,
// parses them into cases (list_cases), runs the cases on an evaluator and returns one result
// per case. The
// formats are listed once (formats.h); a new format is a folder of its own here and one line
// there.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "conformance/case_result.h"

namespace fragcheck::conformance {

class TestFormat {
 public:
  virtual ~TestFormat() = default;
  /// Short name, also CaseResult::suite ("deqp").
  virtual std::string_view name() const = 0;
  /// What its files are, for messages ("dEQP shader-library .test files").
  virtual std::string_view description() const = 0;
  /// Whether `path` is a file of this format (by its name; the file is not opened).
  virtual bool accepts(const std::string& path) const = 0;
  /// The names of the cases in `file`, in the order run() gives them, without running them.
  /// False with `error` (naming the file and line) when the file cannot be read or parsed.
  virtual bool list_cases(const std::string& file, std::vector<std::string>* names, std::string* error) const = 0;
  /// Every case of `files` (all accepted), in file order. A file that cannot be read or parsed
  /// is a failed case naming it, never an exception.
  virtual std::vector<CaseResult> run(const std::vector<std::string>& files, const RunOptions& options) = 0;
  /// Formats with a per-case detail table of their own (`fragcheck test --results`): writes the
  /// last run's table to `path` (.md Markdown, else JSON). The default has none and writes
  /// nothing.
  virtual bool has_details() const { return false; }
  virtual bool write_details(const std::string& path, std::string* error) const { return true; }
};

}  // namespace fragcheck::conformance
