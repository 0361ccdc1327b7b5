// What a run does about operations whose result GLSL ES leaves undefined (docs/precision.md):
// nothing (off), a warning per source place (warn, the commands' default), or a failed run
// (error). Checks are compiled in only when not off (ir/passes/ub_checks.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace fragcheck::ir {

enum class UbPolicy : uint8_t { kOff, kWarn, kError };

const char* ub_policy_name(UbPolicy p);
/// "off", "warn" or "error"; nullopt for anything else.
std::optional<UbPolicy> parse_ub_policy(std::string_view name);

}  // namespace fragcheck::ir
