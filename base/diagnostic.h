// User-facing diagnostics: {severity, file:line:col, message}. Every layer reports bad input
// through these; internal bugs go through FC_CHECK instead.
#pragma once

#include <string>
#include <vector>

namespace fragcheck {

enum class Severity { kError, kWarning, kNote };

struct Diagnostic {
  Severity severity = Severity::kError;
  std::string file;  // may be empty
  int line = 0;      // 0 when unknown
  int column = 0;    // 0 when unknown
  std::string message;

  /// "file:line:col: error: message", leaving out the parts that are unknown.
  std::string str() const;
};

using Diagnostics = std::vector<Diagnostic>;

inline bool has_errors(const Diagnostics& d) {
  for (const auto& x : d)
    if (x.severity == Severity::kError) return true;
  return false;
}

std::string format_diagnostics(const Diagnostics& d);

}  // namespace fragcheck
