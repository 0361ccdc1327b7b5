// Builder: appends statements to the module's entry point, allocates registers and interns
// constants. The frontend is its main user; tests use it to build IR by hand.
#pragma once

#include <unordered_map>
#include <vector>

#include "ir/module.h"

namespace fragcheck::ir {

class Builder {
 public:
  explicit Builder(Module& m);

  Module& module() { return m_; }

  /// One register; named registers carry the index of their Variable.
  Reg new_reg(ScalarType t, Precision p, RegClass cls = RegClass::kTemp, int var = -1);
  /// slot_count(type) consecutive registers, typed per slot.
  Reg new_regs(const Type& type, Precision p, RegClass cls, int var = -1);
  /// A named variable with its own register range.
  Reg new_variable(const std::string& name, const Type& type, Precision p,
                   RegClass cls = RegClass::kVariable);

  Reg const_bits(ScalarType t, uint32_t bits);
  Reg const_float(float v);
  Reg const_int(int32_t v);
  Reg const_uint(uint32_t v);
  Reg const_bool(bool v);

  /// Emit `op` into a fresh temporary of type `t` and return it.
  Reg emit(Op op, ScalarType t, Precision p, Reg a = kNoReg, Reg b = kNoReg, Reg c = kNoReg);
  /// Emit `op` writing an existing register (a masked write when dst is a variable).
  void emit_to(Op op, Reg dst, Reg a = kNoReg, Reg b = kNoReg, Reg c = kNoReg);
  void move(Reg dst, Reg src) { emit_to(Op::kMov, dst, src); }
  Reg load_indexed(Reg range_first, uint32_t range_len, Reg index, Precision p);
  void store_indexed(Reg range_first, uint32_t range_len, Reg index, Reg value, Reg valid);
  /// A Sample of tex op `tex`: returns the first of 4 consecutive result registers.
  Reg sample(uint32_t tex, ScalarType t, Precision p);

  /// A Check op reporting the lanes where `violated` holds, as "what" at `at`
  /// (ir/passes/ub_checks.cpp).
  void check(Reg violated, const std::string& what, SourceLoc at);

  void append(Stmt s);
  void jump(JumpKind k);

  /// Statements are appended to the innermost pushed block.
  void push_block(Block* b) { blocks_.push_back(b); }
  void pop_block() { blocks_.pop_back(); }
  Block& current() { return *blocks_.back(); }

  /// Statements appended since construction: lowering checks it against a size limit, since
  /// inlining can multiply code without allocating registers (void f() { g(); g(); }).
  size_t appended() const { return appended_; }

  /// Where the next instructions come from; set_loc clears the origin (Module::origins).
  void set_loc(SourceLoc loc) {
    loc_ = loc;
    origin_ = -1;
  }
  void set_origin(int32_t origin) { origin_ = origin; }
  SourceLoc loc() const { return loc_; }

 private:
  Module& m_;
  std::vector<Block*> blocks_;
  SourceLoc loc_;
  int32_t origin_ = -1;
  size_t appended_ = 0;
  std::unordered_map<uint64_t, Reg> constants_;
};

}  // namespace fragcheck::ir
