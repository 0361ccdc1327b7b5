// Lowering of ONE user function as its own module (ir/function_module.h), for the C++
// header generator's unit-test entry points. It reuses the call machinery of
// lower_control.cpp: the function's body is lowered as an inlined call would be (callees
// inlined, `return` leaving a ScopeStmt), with its parameters copied in from input registers
// and its results copied out to output registers, as a call site copies them.
#include <glslang/MachineIndependent/localintermediate.h>

#include "frontend/lower.h"
#include "ir/walk.h"
#include "base/check.h"

namespace fragcheck::frontend {

using ir::Reg;

namespace {

bool writes_range(const ir::Block& b, Reg first, uint32_t count) {
  auto inside = [&](Reg r) { return r != ir::kNoReg && r >= first && r < first + count; };
  bool hit = false;
  ir::for_each_inst(b, [&](const ir::Inst& n) {
    if (n.op == ir::Op::kStoreIdx)
      hit = hit || (Reg(n.imm) < first + count && Reg(n.imm + n.imm2) > first);
    else if (n.op == ir::Op::kSample)
      hit = hit || (n.dst != ir::kNoReg && n.dst < first + count && n.dst + 4 > first);
    else
      hit = hit || inside(n.dst);
  });
  return hit;
}

/// Derivatives have no quad to difference over when a function is called on its own: they
/// become 0 (documented in docs/codegen-header.md). Also reports whether the body discards.
void zero_derivatives(ir::Block& b, ir::Builder& builder, bool& discards) {
  ir::walk(b, ir::Overloaded{[&](ir::Inst& n) {
                               if (n.op == ir::Op::kDFdx || n.op == ir::Op::kDFdy) {
                                 n.op = ir::Op::kMov;
                                 n.src[0] = builder.const_float(0.0f);
                               }
                             },
                             [&](const ir::JumpStmt& n) { discards = discards || n.kind == ir::JumpKind::kDiscard; },
                             ir::Ignore<ir::IfStmt, ir::LoopStmt, ir::SwitchStmt, ir::ScopeStmt>{}});
}

}  // namespace

bool Lowerer::run_function(const std::string& mangled, ir::FunctionModule& out, Diagnostics& diags) {
  auto report = [&](const std::string& msg, const glslang::TSourceLoc& loc) {
    diags.push_back(diagnostic_at(msg, loc));
    out.cannot_generate = msg;
  };
  try {
    m_.files.push_back(file_name_);
    TIntermNode* root = intermediate_.getTreeRoot();
    glslang::TIntermAggregate* seq = root ? root->getAsAggregate() : nullptr;
    if (!seq) fail("empty shader", glslang::TSourceLoc{});
    for (TIntermNode* c : seq->getSequence()) {
      glslang::TIntermAggregate* a = c->getAsAggregate();
      if (a && a->getOp() == glslang::EOpFunction) functions_[a->getName().c_str()] = a;
      else if (a && a->getOp() == glslang::EOpLinkerObjects) declare_linker_objects(a);
    }
    auto found = functions_.find(mangled);
    FC_CHECK(found != functions_.end());
    glslang::TIntermAggregate* def = found->second;

    frames_.push_back(Frame{});
    frames_.back().function = out.name;
    call_stack_.push_back(mangled);
    call_lines_.push_back(0);
    // Global initializers first, as for main: the function sees the globals' initial values.
    for (TIntermNode* c : seq->getSequence()) {
      glslang::TIntermAggregate* a = c->getAsAggregate();
      if (a && (a->getOp() == glslang::EOpFunction || a->getOp() == glslang::EOpLinkerObjects)) continue;
      statement(c);
    }
    set_loc(def->getLoc());
    // Parameters: in/inout ones copied in from input registers (the call site's copy-in).
    std::vector<std::pair<size_t, VarInfo>> copy_out;  // (index into params, variable)
    const auto& params = def->getSequence()[0]->getAsAggregate()->getSequence();
    std::vector<ir::InterfaceVar> param_inputs;
    for (size_t i = 0; i < params.size(); ++i) {
      glslang::TIntermSymbol* ps = params[i]->getAsSymbolNode();
      auto q = ps->getType().getQualifier().storage;
      ir::FunctionParam p;
      p.name = ps->getName().c_str();
      p.type = convert_type(ps->getType(), ps->getLoc());
      p.qualifier = q == glslang::EvqOut     ? ir::FunctionParam::Qualifier::kOut
                    : q == glslang::EvqInOut ? ir::FunctionParam::Qualifier::kInOut
                                             : ir::FunctionParam::Qualifier::kIn;
      if (p.type.is_sampler()) fail("cannot generate: takes a sampler parameter ('" + p.name + "')", ps->getLoc());
      VarInfo v;
      v.type = p.type;
      v.precision = convert_precision(ps->getType().getQualifier());
      v.first = builder_.new_variable(p.name, v.type, v.precision);
      if (p.qualifier != ir::FunctionParam::Qualifier::kOut && v.type.slot_count() > 0) {
        ir::InterfaceVar in;
        in.name = p.name;
        in.type = p.type;
        in.precision = v.precision;
        in.first = builder_.new_regs(p.type, v.precision, ir::RegClass::kInput);
        for (uint32_t k = 0; k < p.type.slot_count(); ++k) builder_.move(v.first + k, in.first + k);
        param_inputs.push_back(in);
      }
      if (p.qualifier != ir::FunctionParam::Qualifier::kIn) copy_out.emplace_back(i, v);
      check_limits(ps->getLoc());
      frames_.back().locals[ps->getId()] = v;
      out.params.push_back(std::move(p));
    }
    out.return_type = convert_type(def->getType(), def->getLoc());
    // A copy: lowering the body pushes frames, which may move frames_'s elements.
    VarInfo rv;
    if (out.return_type.slot_count() > 0) {
      rv.type = out.return_type;
      rv.precision = convert_precision(def->getType().getQualifier());
      rv.first = builder_.new_variable(out.name + ".return", rv.type, rv.precision);
    }
    frames_.back().return_var = rv;
    ir::ScopeStmt scope;
    scope.function = out.name;
    scope.loc = builder_.loc();
    builder_.push_block(&scope.body);
    if (def->getSequence().size() > 1) statement(def->getSequence()[1]);
    builder_.pop_block();
    set_loc(def->getLoc());
    builder_.append(ir::Stmt{std::move(scope)});

    // Results: the return value, then out/inout parameters, into output registers.
    std::vector<ir::InterfaceVar> results;
    auto add_output = [&](const std::string& name, const VarInfo& v) {
      ir::InterfaceVar o;
      o.name = name;
      o.type = v.type;
      o.precision = v.precision;
      o.first = builder_.new_regs(v.type, v.precision, ir::RegClass::kOutput);
      for (uint32_t k = 0; k < v.type.slot_count(); ++k) builder_.move(o.first + k, v.first + k);
      results.push_back(o);
    };
    if (rv.first != ir::kNoReg) add_output("return", rv);
    for (auto& [index, v] : copy_out)
      if (v.type.slot_count() > 0) add_output(out.params[index].name, v);
    check_limits(def->getLoc());
    frames_.clear();
    call_stack_.clear();
    call_lines_.clear();

    // The stage's own outputs are ordinary variables here; a function that writes one has
    // an effect its C++ form could not return.
    for (const ir::InterfaceVar& o : m_.outputs) {
      if (o.first == ir::kNoReg) continue;
      if (out.cannot_generate.empty() && writes_range(m_.body, o.first, o.type.slot_count()))
        out.cannot_generate = "cannot generate: writes the stage output '" + o.name + "'";
      for (uint32_t s = 0; s < o.type.slot_count(); ++s) m_.regs[o.first + s].cls = ir::RegClass::kVariable;
    }
    m_.outputs = std::move(results);
    bool discards = false;
    zero_derivatives(m_.body, builder_, discards);
    if (out.cannot_generate.empty() && discards) out.cannot_generate = "cannot generate: uses discard";
    if (out.cannot_generate.empty() && !m_.tex_ops.empty())
      out.cannot_generate = "cannot generate: uses texture lookups";
    // Parameters first; the stage's inputs stay after them until DCE says whether the
    // function reads any (lower_functions checks, then drops them).
    param_inputs.insert(param_inputs.end(), m_.inputs.begin(), m_.inputs.end());
    m_.inputs = std::move(param_inputs);
    return true;
  } catch (const LowerError& e) {
    report(e.what(), e.loc);
  } catch (const InternalError& e) {
    report(e.what(), glslang::TSourceLoc{});
  }
  return false;
}

}  // namespace fragcheck::frontend
