// How commands talk to the user: diagnostics on stderr, one per line, in the one format
// ("file:line:col: error: message", base/diagnostic.h).
#pragma once

#include "base/diagnostic.h"

namespace fragcheck::cli {

void print_diagnostics(const Diagnostics& diagnostics);

}  // namespace fragcheck::cli
