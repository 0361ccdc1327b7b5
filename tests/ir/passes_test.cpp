// IR passes and the validator on modules built by hand with ir::Builder, so each test states
// exactly the IR it starts from.
#include <gtest/gtest.h>

#include <bit>

#include "ir/builder.h"
#include "ir/passes/passes.h"
#include "ir/print.h"
#include "ir/validate.h"
#include "ir/walk.h"

namespace fragcheck::ir {
namespace {

using F = ScalarType;
constexpr Precision kP = Precision::kHigh;

InterfaceVar iface(const std::string& name, const Type& type, Reg first) {
  InterfaceVar v;
  v.name = name;
  v.type = type;
  v.precision = kP;
  v.first = first;
  return v;
}

/// A fragment module with one float output `out` and one float uniform `u`.
struct Fixture {
  Module m;
  Builder b{m};
  Reg out = kNoReg, u = kNoReg;

  Fixture() {
    out = b.new_variable("out", Type::scalar_of(F::kFloat), kP, RegClass::kOutput);
    m.outputs.push_back(iface("out", Type::scalar_of(F::kFloat), out));
    u = b.new_variable("u", Type::scalar_of(F::kFloat), kP, RegClass::kUniform);
    m.uniforms.push_back(iface("u", Type::scalar_of(F::kFloat), u));
  }
  std::string dump() const { return print_module(m); }
};

bool is_const(const Module& m, Reg r, float v) {
  return m.regs[r].cls == RegClass::kConstant && m.regs[r].type == F::kFloat &&
         m.regs[r].const_bits == std::bit_cast<uint32_t>(v);
}

const Inst& inst_at(const Block& b, size_t k) { return std::get<Inst>(b.at(k).node); }

size_t count_insts(const Block& b) {
  size_t n = 0;
  for_each_inst(b, [&](const Inst&) { ++n; });
  return n;
}

// ---- constant folding -----------------------------------------------------------------------

TEST(PassesFold, ReplacesATempComputedFromConstants) {
  Fixture f;
  Reg t1 = f.b.emit(Op::kFMul, F::kFloat, kP, f.b.const_float(2.0f), f.b.const_float(3.0f));
  Reg t2 = f.b.emit(Op::kFAdd, F::kFloat, kP, t1, f.b.const_float(0.5f));
  f.b.move(f.out, t2);
  ASSERT_TRUE(validate(f.m).empty());
  fold_constants(f.m);
  EXPECT_TRUE(validate(f.m).empty());
  const Inst& mov = inst_at(f.m.body, 2);
  ASSERT_EQ(mov.op, Op::kMov);
  EXPECT_TRUE(is_const(f.m, mov.src[0], 6.5f)) << f.dump();
  // The dead definitions are left for DCE.
  eliminate_dead_code(f.m);
  ASSERT_EQ(f.m.body.size(), 1u) << f.dump();
  EXPECT_TRUE(is_const(f.m, inst_at(f.m.body, 0).src[0], 6.5f));
}

TEST(PassesFold, FoldsIntegerOpsWithTheInterpreterSemantics) {
  Fixture f;
  Reg i = f.b.new_variable("i", Type::scalar_of(F::kInt), kP, RegClass::kOutput);
  f.m.outputs.push_back(iface("i", Type::scalar_of(F::kInt), i));
  // 7 / 0 is undefined in GLSL; fragcheck's total semantics give -1 (ir/semantics.h).
  Reg q = f.b.emit(Op::kSDiv, F::kInt, kP, f.b.const_int(7), f.b.const_int(0));
  f.b.move(i, q);
  fold_constants(f.m);
  Reg src = inst_at(f.m.body, 1).src[0];
  ASSERT_EQ(f.m.regs[src].cls, RegClass::kConstant) << f.dump();
  EXPECT_EQ(int32_t(f.m.regs[src].const_bits), -1);
}

TEST(PassesFold, FoldsIfOnAConstantCondition) {
  Fixture f;
  Reg cond = f.b.emit(Op::kFLt, F::kBool, kP, f.b.const_float(1.0f), f.b.const_float(2.0f));
  IfStmt s;
  s.cond = cond;
  f.b.push_block(&s.then_block);
  f.b.move(f.out, f.b.const_float(10.0f));
  f.b.pop_block();
  f.b.push_block(&s.else_block);
  f.b.move(f.out, f.b.const_float(20.0f));
  f.b.pop_block();
  f.b.append(Stmt{std::move(s)});
  fold_constants(f.m);
  ASSERT_TRUE(validate(f.m).empty());
  for (const Stmt& st : f.m.body) EXPECT_FALSE(std::holds_alternative<IfStmt>(st.node)) << f.dump();
  // The comparison (now dead) and the then branch's move remain.
  ASSERT_EQ(f.m.body.size(), 2u) << f.dump();
  EXPECT_TRUE(is_const(f.m, inst_at(f.m.body, 1).src[0], 10.0f)) << f.dump();
}

TEST(PassesFold, SelectOnAConstantConditionPicksAnOperand) {
  Fixture f;
  Reg sel = f.b.emit(Op::kSelect, F::kFloat, kP, f.b.const_bool(false), f.u, f.b.const_float(4.0f));
  f.b.move(f.out, sel);
  fold_constants(f.m);
  EXPECT_TRUE(is_const(f.m, inst_at(f.m.body, 1).src[0], 4.0f)) << f.dump();
}

TEST(PassesFold, LeavesVariablesAlone) {
  Fixture f;
  Reg v = f.b.new_variable("v", Type::scalar_of(F::kFloat), kP);
  f.b.move(v, f.b.const_float(2.0f));  // a masked write: v is not a constant
  Reg t = f.b.emit(Op::kFAdd, F::kFloat, kP, v, f.b.const_float(1.0f));
  f.b.move(f.out, t);
  std::string before = f.dump();
  fold_constants(f.m);
  EXPECT_EQ(f.dump(), before);
  EXPECT_EQ(inst_at(f.m.body, 0).dst, v);
  EXPECT_EQ(inst_at(f.m.body, 2).src[0], t);
}

TEST(PassesFold, LeavesUniformsAndInputsAlone) {
  Fixture f;
  Reg t = f.b.emit(Op::kFMul, F::kFloat, kP, f.u, f.b.const_float(1.0f));
  f.b.move(f.out, t);
  fold_constants(f.m);
  EXPECT_EQ(inst_at(f.m.body, 1).src[0], t) << f.dump();
}

// ---- dead code elimination ------------------------------------------------------------------

TEST(PassesDce, RemovesAnUnusedComputationChain) {
  Fixture f;
  Reg a = f.b.emit(Op::kFMul, F::kFloat, kP, f.u, f.b.const_float(2.0f));
  Reg c = f.b.emit(Op::kFAdd, F::kFloat, kP, a, f.b.const_float(1.0f));
  Reg d = f.b.emit(Op::kFSqrt, F::kFloat, kP, c);
  (void)d;  // never reaches an output
  Reg keep = f.b.emit(Op::kFNeg, F::kFloat, kP, f.u);
  f.b.move(f.out, keep);
  eliminate_dead_code(f.m);
  ASSERT_TRUE(validate(f.m).empty());
  ASSERT_EQ(f.m.body.size(), 2u) << f.dump();
  EXPECT_EQ(inst_at(f.m.body, 0).op, Op::kFNeg);
  EXPECT_EQ(inst_at(f.m.body, 1).dst, f.out);
}

TEST(PassesDce, RemovesAnIfThatComputesNothingNeeded) {
  Fixture f;
  Reg cond = f.b.emit(Op::kFGt, F::kBool, kP, f.u, f.b.const_float(0.0f));
  Reg v = f.b.new_variable("scratch", Type::scalar_of(F::kFloat), kP);
  IfStmt s;
  s.cond = cond;
  f.b.push_block(&s.then_block);
  f.b.move(v, f.b.emit(Op::kFMul, F::kFloat, kP, f.u, f.u));
  f.b.pop_block();
  f.b.append(Stmt{std::move(s)});
  f.b.move(f.out, f.u);
  eliminate_dead_code(f.m);
  ASSERT_EQ(f.m.body.size(), 1u) << f.dump();
  EXPECT_EQ(count_insts(f.m.body), 1u);
}

TEST(PassesDce, KeepsALoopsBreakCondition) {
  // i = 0; loop { if (!(i < 10)) break; acc = acc + u; } continuing { i = i + 1; }  out = acc
  // Nothing of i reaches the output, but without it the loop would never end.
  Fixture f;
  Reg i = f.b.new_variable("i", Type::scalar_of(F::kInt), kP);
  Reg acc = f.b.new_variable("acc", Type::scalar_of(F::kFloat), kP);
  f.b.move(i, f.b.const_int(0));
  f.b.move(acc, f.b.const_float(0.0f));
  LoopStmt loop;
  f.b.push_block(&loop.body);
  Reg lt = f.b.emit(Op::kSLt, F::kBool, kP, i, f.b.const_int(10));
  IfStmt exit;
  exit.cond = f.b.emit(Op::kBNot, F::kBool, kP, lt);
  exit.then_block.push_back(Stmt{JumpStmt{JumpKind::kBreak, {}}});
  f.b.append(Stmt{std::move(exit)});
  f.b.move(acc, f.b.emit(Op::kFAdd, F::kFloat, kP, acc, f.u));
  f.b.pop_block();
  f.b.push_block(&loop.continuing);
  f.b.move(i, f.b.emit(Op::kIAdd, F::kInt, kP, i, f.b.const_int(1)));
  f.b.pop_block();
  f.b.append(Stmt{std::move(loop)});
  f.b.move(f.out, acc);
  size_t before = count_insts(f.m.body);
  eliminate_dead_code(f.m);
  ASSERT_TRUE(validate(f.m).empty()) << f.dump();
  EXPECT_EQ(count_insts(f.m.body), before) << "nothing here is dead:\n" << f.dump();
  const LoopStmt* l = nullptr;
  for (const Stmt& s : f.m.body)
    if (const auto* x = std::get_if<LoopStmt>(&s.node)) l = x;
  ASSERT_NE(l, nullptr) << f.dump();
  bool has_break = false;
  for (const Stmt& s : l->body)
    if (const auto* x = std::get_if<IfStmt>(&s.node))
      for (const Stmt& t : x->then_block)
        if (const auto* j = std::get_if<JumpStmt>(&t.node)) has_break = has_break || j->kind == JumpKind::kBreak;
  EXPECT_TRUE(has_break) << f.dump();
  ASSERT_EQ(l->continuing.size(), 2u) << f.dump();
}

TEST(PassesDce, KeepsABreakConditionWhenTheLoopComputesNothing) {
  // loop { if (u > 0) break; } : an empty-looking loop still ends (or not) by its condition.
  Fixture f;
  LoopStmt loop;
  f.b.push_block(&loop.body);
  IfStmt exit;
  exit.cond = f.b.emit(Op::kFGt, F::kBool, kP, f.u, f.b.const_float(0.0f));
  exit.then_block.push_back(Stmt{JumpStmt{JumpKind::kBreak, {}}});
  f.b.append(Stmt{std::move(exit)});
  f.b.pop_block();
  f.b.append(Stmt{std::move(loop)});
  f.b.move(f.out, f.u);
  eliminate_dead_code(f.m);
  ASSERT_EQ(f.m.body.size(), 2u) << f.dump();
  const auto* l = std::get_if<LoopStmt>(&f.m.body[0].node);
  ASSERT_NE(l, nullptr);
  ASSERT_EQ(l->body.size(), 2u) << f.dump();
  EXPECT_EQ(inst_at(l->body, 0).op, Op::kFGt);
}

TEST(PassesDce, KeepsDiscard) {
  Fixture f;
  IfStmt s;
  s.cond = f.b.emit(Op::kFLt, F::kBool, kP, f.u, f.b.const_float(0.0f));
  s.then_block.push_back(Stmt{JumpStmt{JumpKind::kDiscard, {}}});
  f.b.append(Stmt{std::move(s)});
  f.b.move(f.out, f.b.const_float(1.0f));
  eliminate_dead_code(f.m);
  EXPECT_EQ(f.m.body.size(), 3u) << f.dump();
  EXPECT_TRUE(f.m.uniforms[0].used);
}

TEST(PassesDce, MarksInterfaceVariablesUnused) {
  Fixture f;
  Reg v = f.b.new_variable("v_in", Type::vector_of(F::kFloat, 2), kP, RegClass::kInput);
  f.m.inputs.push_back(iface("v_in", Type::vector_of(F::kFloat, 2), v));
  Reg w = f.b.new_variable("w_in", Type::scalar_of(F::kFloat), kP, RegClass::kInput);
  f.m.inputs.push_back(iface("w_in", Type::scalar_of(F::kFloat), w));
  Reg never = f.b.new_variable("never", Type::scalar_of(F::kFloat), kP, RegClass::kOutput);
  f.m.outputs.push_back(iface("never", Type::scalar_of(F::kFloat), never));
  // u feeds only dead code; v_in.y reaches the output; w_in is never read.
  Reg dead = f.b.emit(Op::kFMul, F::kFloat, kP, f.u, f.u);
  (void)dead;
  f.b.move(f.out, v + 1);
  eliminate_dead_code(f.m);
  EXPECT_FALSE(f.m.uniforms[0].used) << f.dump();
  EXPECT_TRUE(f.m.inputs[0].used);
  EXPECT_FALSE(f.m.inputs[1].used);
  EXPECT_TRUE(f.m.outputs[0].used);
  EXPECT_FALSE(f.m.outputs[1].used);
  EXPECT_NE(f.dump().find("u : highp float -> r1 (unused)"), std::string::npos) << f.dump();
}

TEST(PassesDce, KeepsAStoreIndexedIntoARangeThatIsRead) {
  Fixture f;
  Reg arr = f.b.new_variable("arr", Type::array_of(Type::scalar_of(F::kFloat), 4), kP);
  Reg idx = f.b.emit(Op::kF2S, F::kInt, kP, f.u);
  f.b.store_indexed(arr, 4, idx, f.b.const_float(1.0f), kNoReg);
  f.b.move(f.out, f.b.load_indexed(arr, 4, idx, kP));
  size_t before = count_insts(f.m.body);
  eliminate_dead_code(f.m);
  EXPECT_EQ(count_insts(f.m.body), before) << f.dump();
}

TEST(PassesPipeline, RunPassesFoldsThenRemovesTheDeadDefinitions) {
  Fixture f;
  Reg t = f.b.emit(Op::kFAdd, F::kFloat, kP, f.b.const_float(1.0f), f.b.const_float(2.0f));
  f.b.move(f.out, f.b.emit(Op::kFMul, F::kFloat, kP, t, f.u));
  run_passes(f.m);
  ASSERT_EQ(f.m.body.size(), 2u) << f.dump();
  EXPECT_TRUE(is_const(f.m, inst_at(f.m.body, 0).src[0], 3.0f)) << f.dump();
}

// ---- validator ------------------------------------------------------------------------------

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

TEST(PassesValidate, AcceptsAWellFormedModule) {
  Fixture f;
  f.b.move(f.out, f.b.emit(Op::kFAdd, F::kFloat, kP, f.u, f.b.const_float(1.0f)));
  EXPECT_TRUE(validate(f.m).empty()) << joined(validate(f.m));
}

TEST(PassesValidate, CatchesABadRegister) {
  Fixture f;
  f.b.move(f.out, Reg(9999));
  auto errors = validate(f.m);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(joined(errors).find("bad register 9999"), std::string::npos) << joined(errors);
}

TEST(PassesValidate, CatchesAnIfOnABadRegister) {
  Fixture f;
  IfStmt s;
  s.cond = Reg(12345);
  f.b.append(Stmt{std::move(s)});
  EXPECT_NE(joined(validate(f.m)).find("bad register"), std::string::npos) << joined(validate(f.m));
}

TEST(PassesValidate, CatchesATypeMismatch) {
  Fixture f;
  Reg t = f.b.emit(Op::kFAdd, F::kFloat, kP, f.u, f.b.const_int(1));  // float + int
  f.b.move(f.out, t);
  auto errors = validate(f.m);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(joined(errors).find("operand 1 has type int"), std::string::npos) << joined(errors);
}

TEST(PassesValidate, CatchesAWrongDestinationType) {
  Fixture f;
  Reg i = f.b.new_reg(F::kInt, kP);
  f.b.emit_to(Op::kFAdd, i, f.u, f.u);
  EXPECT_NE(joined(validate(f.m)).find("destination type does not match"), std::string::npos)
      << joined(validate(f.m));
}

TEST(PassesValidate, CatchesMixedTypesInAnAnyTypedOp) {
  Fixture f;
  Reg t = f.b.emit(Op::kSelect, F::kFloat, kP, f.b.const_bool(true), f.u, f.b.const_int(3));
  f.b.move(f.out, t);
  EXPECT_NE(joined(validate(f.m)).find("operand types differ"), std::string::npos) << joined(validate(f.m));
}

TEST(PassesValidate, CatchesABreakOutsideALoop) {
  Fixture f;
  f.b.jump(JumpKind::kBreak);
  EXPECT_NE(joined(validate(f.m)).find("break outside a loop or switch"), std::string::npos);
}

TEST(PassesValidate, CatchesABreakThatWouldCrossAFunctionScope) {
  // An inlined function's body cannot break out of the caller's loop.
  Fixture f;
  LoopStmt loop;
  ScopeStmt scope;
  scope.function = "helper";
  scope.body.push_back(Stmt{JumpStmt{JumpKind::kBreak, {}}});
  loop.body.push_back(Stmt{std::move(scope)});
  loop.body.push_back(Stmt{JumpStmt{JumpKind::kBreak, {}}});  // this one is fine
  f.b.append(Stmt{std::move(loop)});
  auto errors = validate(f.m);
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_NE(errors[0].find("break outside a loop"), std::string::npos);
}

TEST(PassesValidate, CatchesAContinueInASwitchOutsideALoop) {
  Fixture f;
  SwitchStmt sw;
  sw.selector = f.b.const_int(0);
  sw.cases.emplace_back();
  sw.cases[0].is_default = true;
  sw.cases[0].body.push_back(Stmt{JumpStmt{JumpKind::kBreak, {}}});     // fine in a switch
  sw.cases[0].body.push_back(Stmt{JumpStmt{JumpKind::kContinue, {}}});  // not without a loop
  f.b.append(Stmt{std::move(sw)});
  auto errors = validate(f.m);
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_NE(errors[0].find("continue outside a loop"), std::string::npos);
}

TEST(PassesValidate, CatchesAWriteToAUniform) {
  Fixture f;
  f.b.move(f.u, f.b.const_float(1.0f));
  EXPECT_NE(joined(validate(f.m)).find("writes a read-only register u"), std::string::npos)
      << joined(validate(f.m));
}

TEST(PassesValidate, CatchesAWriteToAConstant) {
  Fixture f;
  Reg c = f.b.const_float(2.0f);
  f.b.move(c, f.u);
  EXPECT_NE(joined(validate(f.m)).find("writes a read-only register"), std::string::npos);
}

TEST(PassesValidate, CatchesAnIndexedStoreIntoAUniform) {
  Fixture f;
  Reg arr = f.b.new_variable("ua", Type::array_of(Type::scalar_of(F::kFloat), 3), kP, RegClass::kUniform);
  f.b.store_indexed(arr, 3, f.b.const_int(1), f.b.const_float(0.0f), kNoReg);
  EXPECT_NE(joined(validate(f.m)).find("stores into a read-only range"), std::string::npos)
      << joined(validate(f.m));
}

TEST(PassesValidate, CatchesAnIndexedRangePastTheRegisterFile) {
  Fixture f;
  f.b.move(f.out, f.b.load_indexed(f.u, 1000, f.b.const_int(0), kP));
  EXPECT_NE(joined(validate(f.m)).find("register range out of bounds"), std::string::npos)
      << joined(validate(f.m));
}

TEST(PassesValidate, CatchesDiscardAndDerivativesInAVertexShader) {
  Fixture f;
  f.m.stage = Stage::kVertex;
  f.b.move(f.out, f.b.emit(Op::kDFdx, F::kFloat, kP, f.u));
  f.b.jump(JumpKind::kDiscard);
  std::string e = joined(validate(f.m));
  EXPECT_NE(e.find("derivative outside a fragment shader"), std::string::npos) << e;
  EXPECT_NE(e.find("discard outside a fragment shader"), std::string::npos) << e;
}

TEST(PassesValidate, CheckValidThrowsAnInternalError) {
  Fixture f;
  f.b.move(f.out, Reg(77777));
  EXPECT_THROW(check_valid(f.m, "a test"), std::runtime_error);
}

}  // namespace
}  // namespace fragcheck::ir
