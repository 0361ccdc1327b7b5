#include "conformance/case_result.h"

namespace fragcheck::conformance {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kPass: return "pass";
    case Outcome::kFail: return "fail";
    case Outcome::kSkip: return "skip";
  }
  return "?";
}

}  // namespace fragcheck::conformance
