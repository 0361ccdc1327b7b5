// The dEQP shader-library format (.test files) behind conformance/test_format.h.
#pragma once

#include <memory>

#include "conformance/test_format.h"

namespace fragcheck::conformance::deqp {

std::unique_ptr<TestFormat> make_format();

}  // namespace fragcheck::conformance::deqp
