// Text dump of a module, the form `fragcheck ir` prints and the IR goldens compare.
#pragma once

#include <string>

#include "ir/module.h"

namespace fragcheck::ir {

std::string print_module(const Module& m);
/// How one register reads in a dump: a constant's value, a variable's name.component, or %N.
std::string reg_name(const Module& m, Reg r);

}  // namespace fragcheck::ir
