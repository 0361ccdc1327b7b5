// Compiles every header the codegen tests emit with -Wall -Wextra -Wpedantic -Werror
// (generated_headers.cmake): emitted code must be warning-free for its users.
#include "codegen_generated/control.hpp"
#include "codegen_generated/data.hpp"
#include "codegen_generated/float_ops.hpp"
#include "codegen_generated/int_ops.hpp"
#include "codegen_generated/control_fp64.hpp"
#include "codegen_generated/data_fp64.hpp"
#include "codegen_generated/float_ops_fp64.hpp"
#include "codegen_generated/int_ops_fp64.hpp"
