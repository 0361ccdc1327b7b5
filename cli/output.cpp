#include "cli/output.h"

#include <cstdio>

namespace fragcheck::cli {

void print_diagnostics(const Diagnostics& diagnostics) {
  std::fputs(format_diagnostics(diagnostics).c_str(), stderr);
}

}  // namespace fragcheck::cli
