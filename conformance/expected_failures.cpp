#include "conformance/expected_failures.h"

#include <cctype>
#include <fstream>

namespace fragcheck::conformance {

bool read_expected_failures(const std::string& path, std::map<std::string, std::string>* out, Diagnostic* error) {
  std::ifstream in(path);
  if (!in) {
    *error = Diagnostic{Severity::kError, path, 0, 0, "cannot read expected-failure list"};
    return false;
  }
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    size_t hash = line.find('#');
    std::string name = line.substr(0, hash);
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) name.erase(name.begin());
    if (name.empty()) continue;
    std::string reason = hash == std::string::npos ? "" : line.substr(hash + 1);
    if (reason.find_first_not_of(" \t") == std::string::npos) {
      *error = Diagnostic{Severity::kError, path, n, 0, "expected failure '" + name + "' has no reason"};
      return false;
    }
    (*out)[name] = reason;
  }
  return true;
}

}  // namespace fragcheck::conformance
