// What the batch emitter checks of a module itself, now that compile_stage validates every
// stage it prepares: a return outside every function scope passes ir::validate() but cannot
// be emitted, and an invalid module never reaches the emitter.
#include <gtest/gtest.h>

#include "base/check.h"
#include "codegen/emit_batch.h"
#include "interp/compiled_stage.h"
#include "ir/builder.h"
#include "ir/validate.h"

namespace fragcheck {
namespace {

constexpr ir::Precision kP = ir::Precision::kHigh;

/// A fragment module writing 1.0 to its output `o`, then `last` (a jump at line 3).
struct Module {
  ir::Module m;
  ir::Builder b{m};

  explicit Module(bool in_scope) {
    m.stage = ir::Stage::kFragment;
    ir::Type f = ir::Type::scalar_of(ir::ScalarType::kFloat);
    ir::Reg o = b.new_variable("o", f, kP, ir::RegClass::kOutput);
    ir::InterfaceVar out;
    out.name = "o";
    out.type = f;
    out.first = o;
    m.outputs.push_back(out);
    ir::ScopeStmt scope;
    scope.function = "main";
    b.push_block(in_scope ? &scope.body : &m.body);
    b.move(o, b.const_float(1.0f));
    ir::SourceLoc at;
    at.line = 3;
    b.set_loc(at);
    b.jump(ir::JumpKind::kReturn);
    b.pop_block();
    if (in_scope) m.body.push_back(ir::Stmt{std::move(scope)});
  }
};

TEST(CanGenerate, AcceptsAReturnInsideAFunctionScope) {
  Module x(true);
  ASSERT_TRUE(ir::validate(x.m).empty());
  std::string why;
  EXPECT_TRUE(codegen::can_generate(x.m, &why)) << why;
  EXPECT_NE(codegen::emit_batch_kernel(interp::compile_stage(x.m), "k").find("ret0 |= exec;"), std::string::npos);
}

TEST(CanGenerate, RefusesAReturnOutsideEveryFunctionScopeThatValidateAccepts) {
  Module x(false);
  ASSERT_TRUE(ir::validate(x.m).empty());
  std::string why;
  EXPECT_FALSE(codegen::can_generate(x.m, &why));
  EXPECT_EQ(why, "return outside a function scope at line 3");
  EXPECT_THROW(codegen::emit_batch_kernel(interp::compile_stage(x.m), "k"), InternalError);
}

TEST(CompileStage, RefusesAModuleThatFailsValidation) {
  Module x(true);
  ir::Inst bad;
  bad.op = ir::Op::kFAdd;
  bad.dst = x.b.new_reg(ir::ScalarType::kFloat, kP);
  bad.src = {bad.dst + 100, bad.dst, ir::kNoReg};  // a register past the file
  x.m.body.insert(x.m.body.begin(), ir::Stmt{bad});
  ASSERT_FALSE(ir::validate(x.m).empty());
  try {
    interp::compile_stage(x.m);
    ADD_FAILURE() << "compile_stage took an invalid module";
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("bad register"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fragcheck
