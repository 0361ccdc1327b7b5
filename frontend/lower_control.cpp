// Statements and calls: structured control flow maps 1:1 onto the IR's if/loop/switch/jump
// statements; user functions are inlined at each call with copy-in/copy-out parameters, and
// `return` leaves the inlined body's scope.
#include <glslang/MachineIndependent/localintermediate.h>

#include "frontend/lower.h"
#include "frontend/source_locate.h"
#include "base/check.h"

namespace fragcheck::frontend {

using ir::Op;
using ir::Reg;
using ir::ScalarType;

Lowerer::Lowerer(ir::Module& module, glslang::TIntermediate& intermediate,
                 const std::string& file_name, const std::string& source, uint32_t max_registers,
                 uint32_t max_statements)
    : m_(module), intermediate_(intermediate), builder_(module), file_name_(file_name),
      source_(source), max_registers_(max_registers), max_statements_(max_statements) {}

void Lowerer::set_loc(const glslang::TSourceLoc& loc) {
  if (loc.line <= 0) return;  // linker objects and some compound statements have no line
  ir::SourceLoc l;
  l.file = 0;
  l.line = uint32_t(loc.line);
  l.column = uint32_t(std::max(0, loc.column));
  builder_.set_loc(l);
}

int32_t Lowerer::record_origin(const glslang::TSourceLoc& loc, bool is_call, const char* known_name) {
  if (loc.line <= 0) return -1;
  if (line_starts_.empty()) line_starts_ = line_starts(source_);
  ir::SourceLoc l;
  l.line = uint32_t(loc.line);
  l.column = uint32_t(std::max(0, loc.column));
  ir::Origin o;
  o.at = l;
  if (is_call && known_name) {
    TextPos at = find_name_before(source_, known_name, loc.line, loc.column);
    if (!at.found()) return -1;
    o.name = known_name;
    o.at.line = uint32_t(at.line);
    o.at.column = uint32_t(at.column);
  } else if (is_call) {
    TextPos at;
    if (!call_name_at(source_, line_starts_, loc.line, loc.column, &o.name, &at)) return -1;
    o.at.line = uint32_t(at.line);
    o.at.column = uint32_t(at.column);
  } else {
    o.name = operator_at(source_, line_starts_, loc.line, loc.column);
    if (o.name.empty()) return -1;
  }
  m_.origins.push_back(std::move(o));
  return int32_t(m_.origins.size() - 1);
}

void Lowerer::check_call(ir::Reg violated, const std::string& what, int32_t origin, const glslang::TSourceLoc& loc) {
  ir::SourceLoc at;
  at.line = uint32_t(std::max(0, loc.line));
  at.column = uint32_t(std::max(0, loc.column));
  if (origin >= 0 && size_t(origin) < m_.origins.size()) at = m_.origins[size_t(origin)].at;
  builder_.check(violated, what, at);
}

void Lowerer::unsupported(const std::string& what, const glslang::TSourceLoc& loc) {
  throw LowerError("unsupported: " + what, loc);
}

void Lowerer::fail(const std::string& what, const glslang::TSourceLoc& loc) {
  throw LowerError(what, loc);
}

void Lowerer::check_limits(const glslang::TSourceLoc& loc) {
  bool regs = m_.regs.size() > max_registers_;
  if (!regs && builder_.appended() <= max_statements_) return;
  std::string what = regs ? std::to_string(max_registers_) + " scalar registers"
                          : std::to_string(max_statements_) + " IR statements";
  // Name the inlining chain: with exponential inlining the place the limit is hit says
  // little, the outermost call says where the growth starts.
  std::string chain;
  if (call_stack_.size() > 1) {
    auto plain = [&](size_t k) { return call_stack_[k].substr(0, call_stack_[k].find('(')); };
    chain = " (inlining " + plain(0);
    for (size_t k = 1; k < call_stack_.size(); ++k) {
      if (call_stack_.size() > 7 && k == 4) {
        chain += " -> ...";
        k = call_stack_.size() - 3;
      }
      chain += " -> " + plain(k);
      if (k == 1 && call_lines_[k] > 0) chain += " (line " + std::to_string(call_lines_[k]) + ")";
    }
    chain += ")";
  }
  fail("shader is too large: it needs more than " + what + " after inlining" + chain, loc);
}

Diagnostic Lowerer::diagnostic_at(const std::string& msg, const glslang::TSourceLoc& loc) const {
  Diagnostic d;
  d.file = file_name_;
  d.line = loc.line > 0 ? loc.line : int(builder_.loc().line);
  d.column = loc.line > 0 ? loc.column : int(builder_.loc().column);
  d.message = msg;
  return d;
}

bool Lowerer::run(Diagnostics& diags) {
  auto report = [&](const std::string& msg, const glslang::TSourceLoc& loc) { diags.push_back(diagnostic_at(msg, loc)); };
  try {
    m_.files.push_back(file_name_);
    TIntermNode* root = intermediate_.getTreeRoot();
    glslang::TIntermAggregate* seq = root ? root->getAsAggregate() : nullptr;
    if (!seq) fail("empty shader", glslang::TSourceLoc{});
    glslang::TIntermAggregate* main_fn = nullptr;
    for (TIntermNode* c : seq->getSequence()) {
      glslang::TIntermAggregate* a = c->getAsAggregate();
      if (a && a->getOp() == glslang::EOpFunction) {
        functions_[a->getName().c_str()] = a;
        if (a->getName() == "main(") main_fn = a;
      } else if (a && a->getOp() == glslang::EOpLinkerObjects) {
        declare_linker_objects(a);
      }
    }
    if (!main_fn) fail("Missing entry point: the shader has no main() function", glslang::TSourceLoc{});
    ir::ScopeStmt scope;
    scope.function = "main";
    builder_.push_block(&scope.body);
    frames_.push_back(Frame{});
    frames_.back().function = "main";
    call_stack_.push_back("main(");
    call_lines_.push_back(0);
    // Global initializers run first, in source order, as GlslangToSpv does.
    for (TIntermNode* c : seq->getSequence()) {
      glslang::TIntermAggregate* a = c->getAsAggregate();
      if (a && (a->getOp() == glslang::EOpFunction || a->getOp() == glslang::EOpLinkerObjects)) continue;
      statement(c);
    }
    if (main_fn->getSequence().size() > 1) statement(main_fn->getSequence()[1]);
    builder_.pop_block();
    builder_.append(ir::Stmt{std::move(scope)});
    frames_.clear();
    return true;
  } catch (const LowerError& e) {
    failed_at_link_ = e.link_error;
    report(e.what(), e.loc);
  } catch (const InternalError& e) {
    report(e.what(), glslang::TSourceLoc{});
  }
  return false;
}

void Lowerer::statement(TIntermNode* n) {
  if (!n) return;
  NestingGuard nesting(*this, n->getLoc());
  set_loc(n->getLoc());
  check_limits(n->getLoc());
  if (auto* a = n->getAsAggregate()) {
    if (a->getOp() == glslang::EOpSequence) {
      for (TIntermNode* c : a->getSequence()) statement(c);
      return;
    }
    rvalue(a);
    return;
  }
  if (auto* sel = n->getAsSelectionNode()) {
    if (sel->getType().getBasicType() == glslang::EbtVoid) if_statement(sel);
    else rvalue(sel);
    return;
  }
  if (auto* l = n->getAsLoopNode()) return loop_statement(l);
  if (auto* s = n->getAsSwitchNode()) return switch_statement(s);
  if (auto* b = n->getAsBranchNode()) return branch_statement(b);
  if (auto* t = n->getAsTyped()) {
    rvalue(t);
    return;
  }
  unsupported("statement", n->getLoc());
}

void Lowerer::if_statement(glslang::TIntermSelection* n) {
  // A branch that glslang folded to a constant condition is never lowered, so code that can
  // never run (calls to functions without bodies, say) is left out, as compilers do.
  if (auto* c = n->getCondition()->getAsConstantUnion()) {
    statement(c->getConstArray()[0].getBConst() ? n->getTrueBlock() : n->getFalseBlock());
    return;
  }
  Value cond = rvalue(n->getCondition());
  set_loc(n->getLoc());
  ir::IfStmt s;
  s.loc = builder_.loc();
  s.cond = cond.regs.at(0);
  builder_.push_block(&s.then_block);
  statement(n->getTrueBlock());
  builder_.pop_block();
  builder_.push_block(&s.else_block);
  statement(n->getFalseBlock());
  builder_.pop_block();
  builder_.append(ir::Stmt{std::move(s)});
}

namespace {

// `if (!cond) break;`
void break_unless(Lowerer& L, Reg cond) {
  ir::IfStmt s;
  s.loc = L.b().loc();
  s.cond = L.emit(Op::kBNot, ScalarType::kBool, ir::Precision::kNone, cond);
  ir::JumpStmt j;
  j.kind = ir::JumpKind::kBreak;
  j.loc = s.loc;
  s.then_block.push_back(ir::Stmt{j});
  L.b().append(ir::Stmt{std::move(s)});
}

}  // namespace

void Lowerer::loop_statement(glslang::TIntermLoop* n) {
  set_loc(n->getLoc());
  ir::LoopStmt l;
  l.loc = builder_.loc();
  ++loop_depth_;
  builder_.push_block(&l.body);
  if (n->testFirst() && n->getTest()) break_unless(*this, rvalue(n->getTest()).regs.at(0));
  statement(n->getBody());
  builder_.pop_block();
  builder_.push_block(&l.continuing);
  if (n->getTerminal()) statement(n->getTerminal());
  if (!n->testFirst() && n->getTest()) break_unless(*this, rvalue(n->getTest()).regs.at(0));
  builder_.pop_block();
  --loop_depth_;
  builder_.append(ir::Stmt{std::move(l)});
}

void Lowerer::switch_statement(glslang::TIntermSwitch* n) {
  Value sel = rvalue(n->getCondition()->getAsTyped());
  set_loc(n->getLoc());
  ir::SwitchStmt s;
  s.loc = builder_.loc();
  s.selector = sel.regs.at(0);
  glslang::TIntermAggregate* body = n->getBody() ? n->getBody()->getAsAggregate() : nullptr;
  bool open_labels = false;  // the current case has labels but no statements yet
  if (body) {
    for (TIntermNode* c : body->getSequence()) {
      glslang::TIntermBranch* br = c->getAsBranchNode();
      if (br && (br->getFlowOp() == glslang::EOpCase || br->getFlowOp() == glslang::EOpDefault)) {
        if (!open_labels) s.cases.emplace_back();
        open_labels = true;
        if (br->getFlowOp() == glslang::EOpDefault) {
          s.cases.back().is_default = true;
        } else {
          glslang::TIntermConstantUnion* cu = br->getExpression()->getAsConstantUnion();
          if (!cu) fail("case label is not a constant", br->getLoc());
          const glslang::TConstUnion& v = cu->getConstArray()[0];
          s.cases.back().values.push_back(v.getType() == glslang::EbtUint ? int32_t(v.getUConst()) : v.getIConst());
        }
        continue;
      }
      if (s.cases.empty()) {  // statements before the first label never run
        continue;
      }
      open_labels = false;
      builder_.push_block(&s.cases.back().body);
      statement(c);
      builder_.pop_block();
    }
  }
  builder_.append(ir::Stmt{std::move(s)});
}

void Lowerer::branch_statement(glslang::TIntermBranch* n) {
  set_loc(n->getLoc());
  switch (n->getFlowOp()) {
    case glslang::EOpKill: builder_.jump(ir::JumpKind::kDiscard); return;
    case glslang::EOpBreak: builder_.jump(ir::JumpKind::kBreak); return;
    case glslang::EOpContinue: builder_.jump(ir::JumpKind::kContinue); return;
    case glslang::EOpReturn: {
      if (n->getExpression()) {
        Value v = rvalue(n->getExpression());
        set_loc(n->getLoc());
        VarInfo& rv = frames_.back().return_var;
        if (rv.first == ir::kNoReg && rv.type.slot_count() > 0) fail("return value in a void function", n->getLoc());
        if (v.type != rv.type && v.type.is_numeric()) v = convert(v, rv.type);
        LValue lv;
        lv.type = rv.type;
        for (uint32_t k = 0; k < rv.type.slot_count(); ++k) {
          Slot s;
          s.reg = rv.first + k;
          lv.slots.push_back(s);
        }
        store(lv, v);
      }
      builder_.jump(ir::JumpKind::kReturn);
      return;
    }
    default: unsupported("branch", n->getLoc());
  }
}

Value Lowerer::call(glslang::TIntermAggregate* n) {
  const glslang::TSourceLoc& loc = n->getLoc();
  std::string name = n->getName().c_str();
  auto it = functions_.find(name);
  std::string plain = name.substr(0, name.find('('));
  // glslang places a call at its closing parenthesis: errors point at the function's name.
  auto at_name = [&] {
    glslang::TSourceLoc l = loc;
    TextPos p = find_name_before(source_, plain, loc.line, loc.column);
    if (p.found()) {
      l.line = p.line;
      l.column = p.column;
    }
    return l;
  };
  if (it == functions_.end())
    throw LowerError("function " + plain + " is called but has no definition", at_name(), true);
  for (const std::string& s : call_stack_)
    if (s == name) fail("recursive call of " + plain, at_name());
  if (call_stack_.size() > 64) fail("function calls nested too deeply", loc);
  check_limits(loc);
  glslang::TIntermAggregate* def = it->second;
  const auto& params = def->getSequence()[0]->getAsAggregate()->getSequence();
  const auto& args = n->getSequence();
  if (params.size() != args.size()) fail("argument count mismatch calling " + plain, loc);

  Frame frame;
  frame.function = plain;
  struct OutParam {
    LValue target;
    VarInfo param;
  };
  std::vector<OutParam> outs;
  for (size_t i = 0; i < args.size(); ++i) {
    glslang::TIntermSymbol* ps = params[i]->getAsSymbolNode();
    auto q = ps->getType().getQualifier().storage;
    VarInfo v;
    v.type = convert_type(ps->getType(), ps->getLoc());
    v.precision = convert_precision(ps->getType().getQualifier());
    v.cls = ir::RegClass::kVariable;
    v.first = builder_.new_variable(std::string(ps->getName().c_str()), v.type, v.precision);
    check_limits(loc);
    glslang::TIntermTyped* arg = args[i]->getAsTyped();
    if (q == glslang::EvqOut || q == glslang::EvqInOut) {
      LValue target = lvalue(arg);
      if (q == glslang::EvqInOut) {
        Value cur = load(target);
        for (uint32_t k = 0; k < cur.regs.size(); ++k) builder_.move(v.first + k, cur.regs[k]);
      }
      outs.push_back(OutParam{std::move(target), v});
    } else if (v.type.slot_count() > 0) {
      Value val = rvalue(arg);
      set_loc(loc);
      if (val.type != v.type && val.type.is_numeric()) val = convert(val, v.type);
      for (uint32_t k = 0; k < val.regs.size(); ++k) builder_.move(v.first + k, val.regs[k]);
    }
    frame.locals[ps->getId()] = v;
  }
  set_loc(loc);
  ir::Type rt = convert_type(n->getType(), loc);
  if (rt.slot_count() > 0) {
    frame.return_var.type = rt;
    frame.return_var.precision = convert_precision(n->getType().getQualifier());
    frame.return_var.first = builder_.new_variable(plain + ".return", rt, frame.return_var.precision);
    check_limits(loc);
  }
  VarInfo return_var = frame.return_var;
  frames_.push_back(std::move(frame));
  call_stack_.push_back(name);
  call_lines_.push_back(loc.line);
  ir::ScopeStmt scope;
  scope.function = plain;
  scope.loc = builder_.loc();
  builder_.push_block(&scope.body);
  int saved_loops = loop_depth_;
  loop_depth_ = 0;
  if (def->getSequence().size() > 1) statement(def->getSequence()[1]);
  loop_depth_ = saved_loops;
  builder_.pop_block();
  call_stack_.pop_back();
  call_lines_.pop_back();
  frames_.pop_back();
  set_loc(loc);
  builder_.append(ir::Stmt{std::move(scope)});
  for (OutParam& o : outs) {  // copy-out in parameter order
    Value v;
    v.type = o.param.type;
    v.precision = o.param.precision;
    for (uint32_t k = 0; k < o.param.type.slot_count(); ++k) v.regs.push_back(o.param.first + k);
    store(o.target, v);
  }
  Value out;
  out.type = rt;
  out.precision = return_var.precision;
  for (uint32_t k = 0; k < rt.slot_count(); ++k) out.regs.push_back(return_var.first + k);
  return out;
}

}  // namespace fragcheck::frontend
