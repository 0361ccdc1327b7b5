// Random, well-defined GLSL ES fragment shaders (in the spirit of Csmith and GraphicsFuzz):
// expressions over uniforms, the varying and locals of float, vector, int and bool type,
// swizzles (read and written), a struct and arrays, nested and divergent control flow with
// constant-trip loops, break, continue, return and discard, user functions with in, out and
// inout parameters, and built-ins called only inside their domains (a divisor is abs(x) + 0.5,
// a logarithm's argument abs(x) + 0.5, an index is clamped into its array), so every result is
// specified by the precision tables. Magnitudes are tracked and clamped so that nothing
// overflows; integers stay small.
#pragma once

#include <cstdint>

#include "fuzz_diff/shader_ast.h"

namespace fragcheck::fuzz_diff {

struct GeneratorOptions {
  int version = 100;         // 100 or 300
  int max_statements = 24;   // in main, roughly
  int max_depth = 4;         // of expressions
  int functions = 2;         // user functions, at most
};

/// The same seed and options give the same shader.
ShaderProgram generate_shader(uint64_t seed, const GeneratorOptions& opts);

}  // namespace fragcheck::fuzz_diff
