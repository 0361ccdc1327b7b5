// The --precision option every running command takes (docs/precision.md), in one place so
// its names, help and checking are the same everywhere.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ir/precision_policy.h"
#include "ir/ub_policy.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace fragcheck::cli {

/// --precision fp32|fp16|es-min|fp64 into *policy (left empty when not given, so a scene
/// file's own precision field can apply).
CLI::Option* add_precision_option(CLI::App* cmd, std::optional<ir::PrecisionPolicy>* policy);

/// --precisions P1,P2,...: several policies, in the order given.
CLI::Option* add_precisions_option(CLI::App* cmd, std::vector<ir::PrecisionPolicy>* policies);

/// --ub off|warn|error into *policy (warn when not given).
CLI::Option* add_ub_option(CLI::App* cmd, ir::UbPolicy* policy);

}  // namespace fragcheck::cli
