#include "cli/precision_option.h"

#include <CLI/CLI.hpp>

namespace fragcheck::cli {

namespace {

std::string check_policy(const std::string& name) {
  if (ir::parse_precision_policy(name)) return {};
  return "unknown precision '" + name + "' (known: " + ir::precision_policy_names() + ")";
}

}  // namespace

CLI::Option* add_precision_option(CLI::App* cmd, std::optional<ir::PrecisionPolicy>* policy) {
  return cmd
      ->add_option_function<std::string>(
          "--precision", [policy](const std::string& name) { *policy = ir::parse_precision_policy(name); },
          "evaluate at this precision: fp32 (default: binary32), fp16 (mediump and lowp in binary16, as "
          "mobile GPUs), es-min (the least GLSL ES allows), fp64 (binary64); overrides a scene's own")
      ->check(CLI::Validator(check_policy, "PRECISION"));
}

CLI::Option* add_precisions_option(CLI::App* cmd, std::vector<ir::PrecisionPolicy>* policies) {
  return cmd
      ->add_option_function<std::vector<std::string>>(
          "--precisions",
          [policies](const std::vector<std::string>& names) {
            policies->clear();
            for (const std::string& n : names) policies->push_back(*ir::parse_precision_policy(n));
          },
          "one row per precision for each evaluator engine: e.g. fp64,fp32,es-min")
      ->delimiter(',')
      ->check(CLI::Validator(check_policy, "PRECISION"));
}

CLI::Option* add_ub_option(CLI::App* cmd, ir::UbPolicy* policy) {
  return cmd
      ->add_option_function<std::string>(
          "--ub", [policy](const std::string& name) { *policy = *ir::parse_ub_policy(name); },
          "operations GLSL ES leaves undefined (pow of a negative base, division by zero, an index out of "
          "range, ...): off, warn (default: one warning per source place) or error (the run fails)")
      ->check(CLI::IsMember({"off", "warn", "error"}));
}

}  // namespace fragcheck::cli
