#include "ir/precision_policy.h"

namespace fragcheck::ir {

namespace {
constexpr PrecisionPolicy kAll[] = {PrecisionPolicy::kFp32, PrecisionPolicy::kFp16, PrecisionPolicy::kEsMin,
                                    PrecisionPolicy::kFp64};
}

const char* precision_policy_name(PrecisionPolicy p) {
  switch (p) {
    case PrecisionPolicy::kFp32: return "fp32";
    case PrecisionPolicy::kFp16: return "fp16";
    case PrecisionPolicy::kEsMin: return "es-min";
    case PrecisionPolicy::kFp64: return "fp64";
  }
  return "?";
}

std::optional<PrecisionPolicy> parse_precision_policy(std::string_view name) {
  for (PrecisionPolicy p : kAll)
    if (name == precision_policy_name(p)) return p;
  return std::nullopt;
}

std::string precision_policy_names() {
  std::string s;
  for (PrecisionPolicy p : kAll) s += std::string(s.empty() ? "" : ", ") + precision_policy_name(p);
  return s;
}

}  // namespace fragcheck::ir

#include "ir/ub_policy.h"

namespace fragcheck::ir {

const char* ub_policy_name(UbPolicy p) {
  switch (p) {
    case UbPolicy::kOff: return "off";
    case UbPolicy::kWarn: return "warn";
    case UbPolicy::kError: return "error";
  }
  return "?";
}

std::optional<UbPolicy> parse_ub_policy(std::string_view name) {
  for (UbPolicy p : {UbPolicy::kOff, UbPolicy::kWarn, UbPolicy::kError})
    if (name == ub_policy_name(p)) return p;
  return std::nullopt;
}

}  // namespace fragcheck::ir
