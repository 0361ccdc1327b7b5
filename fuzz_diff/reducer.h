// Automatic reduction of a shader that shows a disagreement: statements are deleted and
// expressions replaced by a literal of their type or by one of their operands, one edit at a
// time, each kept only while the disagreement stays the same kind (Outcome::kind). Greedy, in
// a fixed order, so the same input reduces the same way.
#pragma once

#include <functional>

#include "fuzz_diff/shader_ast.h"

namespace fragcheck::fuzz_diff {

struct ReduceStats {
  int attempts = 0, kept = 0;
};

/// Reduces `p` while `still_fails` holds, trying at most `max_attempts` edits.
ShaderProgram reduce(ShaderProgram p, const std::function<bool(const ShaderProgram&)>& still_fails,
                     int max_attempts, ReduceStats* stats = nullptr);

}  // namespace fragcheck::fuzz_diff
