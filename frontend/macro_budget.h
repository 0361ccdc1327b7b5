// A bound on how far the preprocessor will expand a source, computed before glslang sees it.
// Nested macros expand exponentially (#define A1 A0 A0 ... A0, A2 of A1, ...): nine lines ask
// glslang for billions of tokens, and it allocates until the machine gives out. This pass reads
// the #define lines, bounds each macro's expansion as a linear function of its arguments'
// sizes (a function-like macro's parameters are counted once per occurrence in its body, and
// a macro used in a body by its bound), and sums the bound over the text outside directives.
// A source over the limit is refused with the place of the first use that crosses it.
//
// The bound is an over-estimate of the C preprocessor's result: conditional blocks count as
// if taken, and a redefined macro counts at its largest. Token pasting (##) can make a macro
// name the estimate does not see; the compile's memory ceiling (frontend.cpp) catches what
// this misses.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace fragcheck::frontend {

struct MacroBudgetResult {
  bool ok = true;
  double expanded_tokens = 0;  // the bound for the whole text
  // When !ok: where the first use that crosses the limit is, and which macro it uses.
  uint32_t line = 0, column = 0;
  std::string macro;
  double macro_tokens = 0;  // that use's own bound
};

/// Bounds the expansion of `source` (a whole GLSL text); !ok when it exceeds `max_tokens`.
MacroBudgetResult check_macro_budget(const std::string& source, double max_tokens);

}  // namespace fragcheck::frontend
