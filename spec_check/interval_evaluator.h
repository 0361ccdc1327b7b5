// The interval evaluator: runs one invocation of an IR stage on intervals instead of numbers,
// so that every register ends holding every value a conforming implementation may compute
// there (the method of dEQP's precision tests, ../shared/SPEC-NOTES.md A3). Each float op goes
// to reference/spec_bounds' primitive at the precision of the register it writes; integers and
// booleans are intervals of exact values. A condition that may go either way runs both
// branches and joins their states by hull, so the result is sound, never exact.
//
// It is scalar (one invocation at a time) and slow by design: it is the judge of the fast
// evaluators, not one of them. Nothing here shares code with interp/ beyond the IR itself.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ir/module.h"
#include "reference/spec_bounds/interval.h"
#include "reference/spec_bounds/primitives.h"
#include "texture/sample.h"
#include "texture/texture.h"

namespace fragcheck::spec_check {

using reference::spec_bounds::Interval;

/// Why an invocation has no usable bounds, and where that happened.
struct Unbounded {
  std::string why;  // "the loop at ... did not end within 65536 iterations", "dFdx", ...
  ir::SourceLoc loc;
  bool known = false;  // false: the evaluation finished with bounds
};

/// Work limits per invocation (hostile loops end in an Unbounded, not a hang).
struct EvaluatorLimits {
  uint64_t max_loop_iterations = 1u << 16;  // per loop entry
  uint64_t max_instructions = 1u << 24;     // per invocation
};

class IntervalEvaluator {
 public:
  /// `module` must outlive the evaluator. `textures` are indexed by texture unit (nullptr: no
  /// texture bound there), sampled under `rules`.
  IntervalEvaluator(const ir::Module& module, std::array<const texture::Texture*, texture::kMaxTextureUnits> textures,
                    texture::TextureRules rules, EvaluatorLimits limits = {});

  /// Back to the initial state: constants hold their values and every other register any
  /// value of its type (GLSL leaves unwritten variables undefined), unless keep_as_initial()
  /// kept other values (the uniforms, which every invocation of a draw shares).
  void reset() { regs_ = initial_; }
  void keep_as_initial() { initial_ = regs_; }
  void set(ir::Reg r, const Interval& v) { regs_[r] = v; }
  const Interval& get(ir::Reg r) const { return regs_[r]; }
  /// The precision format a register's value is held in (ES: its GLSL precision; desktop GLSL
  /// and unqualified values: highp).
  reference::spec_bounds::Precision precision_of(ir::Reg r) const;

  /// Runs the stage body. False when the invocation's result cannot be bounded (see `why`): a
  /// discard or a jump that depends on an uncertain condition, a loop that does not end, a
  /// switch over too many possible selectors, a lookup kind without bounds.
  bool run(Unbounded* why);
  /// Where a value first became unbounded from bounded operands in the last run (a divisor
  /// that may be 0, a derivative, ...): the usual explanation of an unbounded output.
  const Unbounded& first_unbounded_value() const { return first_unbounded_; }

 private:
  struct Paths;
  void init_registers();
  Paths exec_block(const ir::Block& b, std::vector<Interval> state);
  void exec_inst(const ir::Inst& in, std::vector<Interval>& state);
  void sample(const ir::Inst& in, std::vector<Interval>& state);

  const ir::Module& m_;
  std::array<const texture::Texture*, texture::kMaxTextureUnits> textures_;
  texture::TextureRules rules_;
  EvaluatorLimits limits_;
  std::vector<Interval> regs_, initial_;
  std::vector<reference::spec_bounds::Precision> precision_;
  uint64_t instructions_ = 0;
  Unbounded first_unbounded_;
};

}  // namespace fragcheck::spec_check
