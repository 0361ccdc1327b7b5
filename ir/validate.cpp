#include "ir/validate.h"

#include "base/check.h"
#include "ir/print.h"
#include "ir/walk.h"

namespace fragcheck::ir {

namespace {

class Validator {
 public:
  explicit Validator(const Module& m) : m_(m) {}

  std::vector<std::string> run() {
    for (const TexOp& t : m_.tex_ops) {
      reg_ok(t.sampler, "tex sampler");
      for (int k = 0; k < t.coord_count; ++k) reg_ok(t.coord[k], "tex coord");
    }
    for (const auto* list : {&m_.inputs, &m_.outputs, &m_.uniforms})
      for (const InterfaceVar& v : *list)
        if (v.first != kNoReg && v.first + v.type.slot_count() > m_.regs.size())
          error("interface variable " + v.name + " runs past the register file");
    block(m_.body);
    return errors_;
  }

 private:
  void error(const std::string& s) { errors_.push_back(s); }

  bool reg_ok(Reg r, const char* what) {
    if (r == kNoReg || r >= m_.regs.size()) {
      error(std::string(what) + ": bad register " + std::to_string(r));
      return false;
    }
    return true;
  }

  static bool letter_matches(char letter, ScalarType t) {
    switch (letter) {
      case 'f': return t == ScalarType::kFloat;
      case 'i': return t == ScalarType::kInt;
      case 'u': return t == ScalarType::kUint;
      case 'b': return t == ScalarType::kBool;
      case 'n': return t == ScalarType::kInt || t == ScalarType::kUint;
      default: return true;
    }
  }

  void inst(const Inst& i) {
    const OpInfo& info = op_info(i.op);
    std::string where = std::string(info.mnemonic) + " at line " + std::to_string(i.loc.line);
    std::string sig = info.signature;
    char result = sig[0];
    std::string operands = sig.substr(2);
    if (result == '-') {
      if (i.dst != kNoReg) error(where + ": has a destination");
    } else {
      if (!reg_ok(i.dst, where.c_str())) return;
      const RegInfo& d = m_.regs[i.dst];
      if (d.cls == RegClass::kConstant || d.cls == RegClass::kUniform)
        error(where + ": writes a read-only register " + reg_name(m_, i.dst));
      if (!letter_matches(result, d.type)) error(where + ": destination type does not match");
    }
    int count = info.operand_count;
    ScalarType x_type = i.dst != kNoReg ? m_.regs[i.dst].type : ScalarType::kFloat;
    bool have_x = i.dst != kNoReg && result == 'x';
    for (int k = 0; k < 3; ++k) {
      if (k >= count) {
        if (i.src[k] != kNoReg) error(where + ": too many operands");
        continue;
      }
      if (i.op == Op::kStoreIdx && k == 2 && i.src[k] == kNoReg) continue;  // valid is optional
      if (!reg_ok(i.src[k], where.c_str())) continue;
      ScalarType t = m_.regs[i.src[k]].type;
      char letter = operands[k];
      if (letter == 'x') {
        if (!have_x) {
          x_type = t;
          have_x = true;
        } else if (t != x_type) {
          error(where + ": operand types differ");
        }
      } else if (!letter_matches(letter, t)) {
        error(where + ": operand " + std::to_string(k) + " has type " + scalar_name(t));
      }
    }
    if (i.op == Op::kLoadIdx || i.op == Op::kStoreIdx) {
      if (i.imm < 0 || i.imm2 <= 0 || size_t(i.imm) + size_t(i.imm2) > m_.regs.size())
        error(where + ": register range out of bounds");
      if (i.op == Op::kStoreIdx && i.imm >= 0 && size_t(i.imm) < m_.regs.size()) {
        RegClass c = m_.regs[i.imm].cls;
        if (c == RegClass::kConstant || c == RegClass::kUniform)
          error(where + ": stores into a read-only range");
      }
    }
    if ((i.op == Op::kCheck || i.op == Op::kCheckNewInf) && (i.imm < 0 || size_t(i.imm) >= m_.checks.size())) error(where + ": bad check index");
    if (i.op == Op::kSample) {
      if (i.imm < 0 || size_t(i.imm) >= m_.tex_ops.size()) error(where + ": bad tex op index");
      if (i.dst != kNoReg && i.dst + 4 > m_.regs.size()) error(where + ": result runs past registers");
    }
    if ((i.op == Op::kDFdx || i.op == Op::kDFdy) && m_.stage != Stage::kFragment)
      error(where + ": derivative outside a fragment shader");
  }

  void block(const Block& b) {
    walk(b, Overloaded{[&](const Inst& i) { inst(i); },
                       [&](const IfStmt& f) {
                         if (reg_ok(f.cond, "if") && m_.regs[f.cond].type != ScalarType::kBool)
                           error("if condition is not bool");
                       },
                       [&](const SwitchStmt& sw) {
                         if (reg_ok(sw.selector, "switch") && m_.regs[sw.selector].type != ScalarType::kInt &&
                             m_.regs[sw.selector].type != ScalarType::kUint)
                           error("switch selector is not an integer");
                       },
                       [&](const JumpStmt& j, const Nesting& n) { jump(j, n); },
                       Ignore<LoopStmt, ScopeStmt>{}});
  }

  void jump(const JumpStmt& j, const Nesting& n) {
    // A scope hides enclosing loops and switches from break/continue inside it: Nesting counts
    // only those inside the innermost scope.
    if (j.kind == JumpKind::kBreak && n.loops_in_scope == 0 && n.switches_in_scope == 0)
      error("break outside a loop or switch");
    if (j.kind == JumpKind::kContinue && n.loops_in_scope == 0) error("continue outside a loop");
    if (j.kind == JumpKind::kDiscard && m_.stage != Stage::kFragment) error("discard outside a fragment shader");
  }

  const Module& m_;
  std::vector<std::string> errors_;
};

}  // namespace

std::vector<std::string> validate(const Module& m) { return Validator(m).run(); }

void check_valid(const Module& m, const char* when) {
  auto errors = validate(m);
  if (errors.empty()) return;
  std::string msg = std::string("invalid IR after ") + when + ":";
  for (const auto& e : errors) msg += "\n  " + e;
  FC_CHECK_FAIL(msg);
}

}  // namespace fragcheck::ir
