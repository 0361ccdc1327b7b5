// The texture case format (conformance/cases/texture/*.json) behind conformance/test_format.h.
#pragma once

#include <memory>

#include "conformance/test_format.h"

namespace fragcheck::conformance::texture_cases {

std::unique_ptr<TestFormat> make_format();

}  // namespace fragcheck::conformance::texture_cases
