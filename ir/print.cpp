#include "ir/print.h"

#include <bit>
#include <cstdio>
#include <sstream>

#include "ir/walk.h"

namespace fragcheck::ir {

namespace {

std::string float_text(float f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", double(f));
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

char type_letter(ScalarType t) {
  switch (t) {
    case ScalarType::kFloat: return 'f';
    case ScalarType::kInt: return 'i';
    case ScalarType::kUint: return 'u';
    case ScalarType::kBool: return 'b';
  }
  return '?';
}

class Printer {
 public:
  explicit Printer(const Module& m) : m_(m) {}

  std::string run() {
    out_ << stage_name(m_.stage) << " shader, GLSL " << (m_.es ? "ES " : "") << m_.version
         << (m_.binary64 ? ", float registers in binary64 (fp64)" : "") << "\n";
    interface("inputs", m_.inputs);
    interface("outputs", m_.outputs);
    interface("uniforms", m_.uniforms);
    for (size_t i = 0; i < m_.tex_ops.size(); ++i) tex_op(i);
    out_ << "body {\n";
    block(m_.body, 1);
    out_ << "}\n";
    return out_.str();
  }

 private:
  void interface(const char* title, const std::vector<InterfaceVar>& vars) {
    if (vars.empty()) return;
    out_ << title << ":\n";
    for (const auto& v : vars) {
      out_ << "  " << v.name << " : ";
      if (v.precision != Precision::kNone) out_ << precision_name(v.precision) << " ";
      out_ << v.type.str();
      if (v.interpolation == Interpolation::kFlat) out_ << " flat";
      if (v.location >= 0) out_ << " location=" << v.location;
      if (v.first != kNoReg) {
        out_ << " -> r" << v.first;
        if (v.type.slot_count() > 1) out_ << "..r" << (v.first + v.type.slot_count() - 1);
      }
      if (!v.used) out_ << " (unused)";
      out_ << "\n";
    }
  }

  void tex_op(size_t i) {
    const TexOp& t = m_.tex_ops[i];
    static const char* kinds[] = {"implicit", "bias", "lod", "grad", "fetch", "size"};
    out_ << "tex" << i << ": " << kinds[int(t.kind)] << " sampler=" << reg_name(m_, t.sampler)
         << " coord=(";
    for (int k = 0; k < t.coord_count; ++k) out_ << (k ? ", " : "") << reg_name(m_, t.coord[k]);
    out_ << ")";
    if (t.lod_or_bias != kNoReg) out_ << " lod/bias=" << reg_name(m_, t.lod_or_bias);
    if (t.projective) out_ << " proj";
    if (t.shadow) out_ << " shadow";
    out_ << "\n";
  }

  void indent(int d) {
    for (int i = 0; i < d; ++i) out_ << "  ";
  }

  void block(const Block& b, int d) {
    for (const Stmt& s : b) stmt(s, d);
  }

  void stmt(const Stmt& s, int d) {
    visit(s, [&](const auto& n) { node(n, d); });
  }

  void loc(SourceLoc l) {
    if (l.line) out_ << "  ; " << l.line << ":" << l.column;
  }

  void node(const Inst& i, int d) {
    indent(d);
    const OpInfo& info = op_info(i.op);
    if (i.dst != kNoReg) {
      out_ << reg_name(m_, i.dst) << ":" << type_letter(m_.regs[i.dst].type);
      if (i.op == Op::kSample) out_ << "x4";
      out_ << " = ";
    }
    out_ << info.mnemonic;
    bool first = true;
    auto arg = [&](const std::string& s) {
      out_ << (first ? " " : ", ") << s;
      first = false;
    };
    for (int k = 0; k < 3; ++k)
      if (i.src[k] != kNoReg) arg(reg_name(m_, i.src[k]));
    if (i.op == Op::kLoadIdx || i.op == Op::kStoreIdx)
      arg("[" + reg_name(m_, Reg(i.imm)) + " +" + std::to_string(i.imm2) + "]");
    if (i.op == Op::kSample) arg("tex" + std::to_string(i.imm));
    if ((i.op == Op::kCheck || i.op == Op::kCheckNewInf) && i.imm >= 0 && size_t(i.imm) < m_.checks.size()) arg("\"" + m_.checks[i.imm].what + "\"");
    loc(i.loc);
    out_ << "\n";
  }

  void node(const IfStmt& s, int d) {
    indent(d);
    out_ << "if " << reg_name(m_, s.cond) << " {";
    loc(s.loc);
    out_ << "\n";
    block(s.then_block, d + 1);
    if (!s.else_block.empty()) {
      indent(d);
      out_ << "} else {\n";
      block(s.else_block, d + 1);
    }
    indent(d);
    out_ << "}\n";
  }

  void node(const LoopStmt& s, int d) {
    indent(d);
    out_ << "loop {";
    loc(s.loc);
    out_ << "\n";
    block(s.body, d + 1);
    if (!s.continuing.empty()) {
      indent(d);
      out_ << "} continuing {\n";
      block(s.continuing, d + 1);
    }
    indent(d);
    out_ << "}\n";
  }

  void node(const SwitchStmt& s, int d) {
    indent(d);
    out_ << "switch " << reg_name(m_, s.selector) << " {";
    loc(s.loc);
    out_ << "\n";
    for (const SwitchCase& c : s.cases) {
      indent(d);
      if (c.is_default) {
        out_ << "default";
        if (!c.values.empty()) out_ << ", ";
      }
      for (size_t k = 0; k < c.values.size(); ++k)
        out_ << (k ? ", " : "case ") << c.values[k];
      out_ << ":\n";
      block(c.body, d + 1);
    }
    indent(d);
    out_ << "}\n";
  }

  void node(const ScopeStmt& s, int d) {
    indent(d);
    out_ << "scope " << s.function << " {";
    loc(s.loc);
    out_ << "\n";
    block(s.body, d + 1);
    indent(d);
    out_ << "}\n";
  }

  void node(const JumpStmt& s, int d) {
    static const char* names[] = {"break", "continue", "return", "discard"};
    indent(d);
    out_ << names[int(s.kind)];
    loc(s.loc);
    out_ << "\n";
  }

  const Module& m_;
  std::ostringstream out_;
};

}  // namespace

std::string reg_name(const Module& m, Reg r) {
  if (r == kNoReg) return "-";
  if (r >= m.regs.size()) return "r?" + std::to_string(r);
  const RegInfo& info = m.regs[r];
  if (info.cls == RegClass::kConstant) {
    switch (info.type) {
      case ScalarType::kFloat: return float_text(std::bit_cast<float>(info.const_bits));
      case ScalarType::kInt: return std::to_string(int32_t(info.const_bits)) + "i";
      case ScalarType::kUint: return std::to_string(info.const_bits) + "u";
      case ScalarType::kBool: return info.const_bits ? "true" : "false";
    }
  }
  if (info.var >= 0 && size_t(info.var) < m.vars.size()) {
    const Variable& v = m.vars[info.var];
    std::string s = v.name;
    if (v.type.slot_count() > 1) s += "." + std::to_string(r - v.first);
    return s;
  }
  return "%" + std::to_string(r);
}

std::string print_module(const Module& m) { return Printer(m).run(); }

}  // namespace fragcheck::ir
