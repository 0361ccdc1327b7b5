// The piglit shader_runner format (.shader_test files) behind conformance/test_format.h.
#pragma once

#include <memory>

#include "conformance/test_format.h"

namespace fragcheck::conformance::piglit {

std::unique_ptr<TestFormat> make_format();

}  // namespace fragcheck::conformance::piglit
