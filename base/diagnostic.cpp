#include "base/diagnostic.h"

namespace fragcheck {

std::string Diagnostic::str() const {
  std::string s;
  if (!file.empty()) {
    s += file;
    if (line > 0) {
      s += ":" + std::to_string(line);
      if (column > 0) s += ":" + std::to_string(column);
    }
    s += ": ";
  }
  switch (severity) {
    case Severity::kError: s += "error: "; break;
    case Severity::kWarning: s += "warning: "; break;
    case Severity::kNote: s += "note: "; break;
  }
  return s + message;
}

std::string format_diagnostics(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d) s += x.str() + "\n";
  return s;
}

}  // namespace fragcheck
