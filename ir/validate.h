// Structural checks of a module, run after lowering and after every pass: a failure is a
// fragcheck bug, reported with the offending statement.
#pragma once

#include <string>
#include <vector>

#include "ir/module.h"

namespace fragcheck::ir {

/// Empty when the module is well formed; otherwise one message per problem.
std::vector<std::string> validate(const Module& m);
/// validate() and FC_CHECK on the result: `when` names the pass that just ran.
void check_valid(const Module& m, const char* when);

}  // namespace fragcheck::ir
