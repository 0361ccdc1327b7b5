// IR -> C++ for one function module (function_emitter.h). Every register becomes a C++
// scalar: a literal (constants), a read of a parameter or uniform element (inputs, uniforms),
// or a local; registers that an op indexes dynamically live in a local std::array instead.
// Each op becomes one assignment, with fragcheck_glsl:: (runtime/glsl_scalar.h) wherever
// plain C++ would not give the interpreter's bits. Control flow maps to if/for and gotos:
// loop `continue` jumps to the continuing block, switches dispatch to case labels with
// fall-through, and `return` jumps to the end of its inlined scope.
#include "codegen/header/function_emitter.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "codegen/header/cpp_types.h"
#include "ir/op.h"
#include "ir/walk.h"

namespace fragcheck::codegen::header {

using ir::Op;
using ir::Reg;
using ir::ScalarType;

namespace {

constexpr const char* kRt = "fragcheck_glsl::";

/// Registers an op indexes at run time: [first, first + length) of one LoadIdx/StoreIdx.
struct Range {
  Reg first;
  uint32_t length;
};

void collect(const ir::Block& b, std::vector<bool>& referenced, std::vector<Range>& ranges, bool& loops) {
  auto ref = [&](Reg r) {
    if (r != ir::kNoReg && r < referenced.size()) referenced[r] = true;
  };
  ir::walk(b, ir::Overloaded{[&](const ir::Inst& n) {
                               ref(n.dst);
                               for (Reg r : n.src) ref(r);
                               if (n.op == Op::kLoadIdx || n.op == Op::kStoreIdx)
                                 ranges.push_back(Range{Reg(n.imm), uint32_t(n.imm2)});
                             },
                             [&](const ir::IfStmt& n) { ref(n.cond); },
                             [&](const ir::LoopStmt&) { loops = true; },
                             [&](const ir::SwitchStmt& n) { ref(n.selector); },
                             ir::Ignore<ir::ScopeStmt, ir::JumpStmt>{}});
}

class FunctionEmitter {
 public:
  FunctionEmitter(const ir::FunctionModule& f, const EmitContext& ctx)
      : f_(f), m_(f.module), ctx_(ctx), wide_(f.module.binary64) {}

  std::string run() {
    std::vector<bool> referenced(m_.regs.size(), false);
    std::vector<Range> ranges;
    collect(m_.body, referenced, ranges, has_loops_);
    for (const ir::InterfaceVar& o : m_.outputs)
      for (uint32_t k = 0; k < o.type.slot_count(); ++k) referenced[o.first + k] = true;
    reserve_names();
    place_groups(ranges);
    place_registers(referenced);

    std::string body;
    indent_ = 1;
    block(m_.body, body, false);
    std::string out = "inline " + function_signature(f_, ctx_) + " {\n";
    out += "#if defined(__clang__)\n#pragma clang fp contract(off)\n#endif\n";
    out += declarations_;
    if (has_loops_) out += "  [[maybe_unused]] uint64_t " + executed_ + " = 0;  // instructions run in loops\n";
    out += body;
    out += epilogue();
    out += "}\n";
    return out;
  }

 private:
  // ---------------------------------------------------------------- registers
  enum class Kind : uint8_t { kNone, kLiteral, kReadOnly, kLocal, kGroup };
  struct Place {
    Kind kind = Kind::kNone;
    std::string text;  // literal, read-only path or local name
    int group = -1;
    uint32_t offset = 0;
  };
  struct Group {
    Reg first;
    uint32_t length;
    std::string name;
    bool words = false;  // mixed types: uint32_t words
    ScalarType type = ScalarType::kFloat;
  };

  void reserve_names() {
    for (const ir::FunctionParam& p : f_.params) names_.reserve(identifier(p.name));
    names_.reserve("uniforms");
    std::vector<ir::Type> structs;
    for (const ir::FunctionParam& p : f_.params) collect_structs(p.type, structs);
    collect_structs(f_.return_type, structs);
    for (const ir::InterfaceVar& u : m_.uniforms) collect_structs(u.type, structs);
    for (const ir::Type& s : structs) names_.reserve(cpp_type(s));
    names_.reserve(ctx_.uniforms_type);
    names_.reserve(identifier(f_.name));
    executed_ = names_.unique("executed");
  }

  /// The C++ type of a register: its GLSL scalar, except that under fp64 (Module::binary64)
  /// a float register is a double. The function's parameters, uniforms and results keep
  /// GLSL's binary32 types, as a stage's interface does (docs/precision.md, "fp64").
  std::string reg_type(ScalarType t) const { return wide_ && t == ScalarType::kFloat ? "double" : cpp_scalar(t); }
  /// A binary32 value (a literal, a parameter, a uniform) as a register of type t reads it.
  std::string widened(ScalarType t, const std::string& v) const {
    return wide_ && t == ScalarType::kFloat ? "double(" + v + ")" : v;
  }

  /// The C++ expression a read-only register stands for, or "" for ordinary registers.
  std::string fixed_value(Reg r) {
    const ir::RegInfo& info = m_.regs[r];
    if (info.cls == ir::RegClass::kConstant) return widened(info.type, literal(info.type, info.const_bits));
    if (info.cls == ir::RegClass::kInput || info.cls == ir::RegClass::kUniform) {
      auto it = fixed_paths_.find(r);
      if (it == fixed_paths_.end())
        throw std::logic_error("register " + std::to_string(r) + " is an input or uniform outside the interface");
      return widened(info.type, it->second);
    }
    return "";
  }

  std::string local_base(Reg r) {
    const ir::RegInfo& info = m_.regs[r];
    if (info.var >= 0 && size_t(info.var) < m_.vars.size()) {
      const ir::Variable& v = m_.vars[size_t(info.var)];
      std::string base = identifier(v.name);
      if (v.first != ir::kNoReg && r >= v.first && r < v.first + v.type.slot_count()) {
        std::string suffix = element_suffix(v.type, r - v.first);
        if (!suffix.empty()) base += "_" + suffix;
      }
      return base;
    }
    for (const ir::InterfaceVar& o : m_.outputs)
      if (r >= o.first && r < o.first + o.type.slot_count()) {
        std::string suffix = element_suffix(o.type, r - o.first);
        return "out_" + identifier(o.name) + (suffix.empty() ? "" : "_" + suffix);
      }
    return "t";
  }

  void place_groups(std::vector<Range> ranges) {
    std::sort(ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.first < b.first; });
    for (const Range& r : ranges) {
      if (!groups_.empty() && r.first < groups_.back().first + groups_.back().length) {
        Group& g = groups_.back();
        g.length = std::max(g.length, r.first + r.length - g.first);
      } else {
        groups_.push_back(Group{r.first, r.length, "", false, m_.regs[r.first].type});
      }
    }
    places_.assign(m_.regs.size(), Place{});
    for (const ir::InterfaceVar& in : m_.inputs) add_paths(in, identifier(in.name));
    for (const ir::InterfaceVar& u : m_.uniforms)
      if (!u.type.is_sampler()) add_paths(u, "uniforms." + identifier(u.name));
    for (size_t gi = 0; gi < groups_.size(); ++gi) {
      Group& g = groups_[gi];
      for (uint32_t k = 0; k < g.length; ++k) g.words = g.words || m_.regs[g.first + k].type != g.type;
      int var = m_.regs[g.first].var;
      g.name = names_.unique(var >= 0 && size_t(var) < m_.vars.size() ? identifier(m_.vars[size_t(var)].name) : "range");
      std::string type = g.words ? (wide_ ? "uint64_t" : "uint32_t") : reg_type(g.type);
      std::string init;
      for (uint32_t k = 0; k < g.length; ++k) {
        Reg r = g.first + k;
        places_[r] = Place{Kind::kGroup, "", int(gi), k};
        std::string v = fixed_value(r);
        if (v.empty()) v = widened(m_.regs[r].type, literal(m_.regs[r].type, 0));
        if (g.words) v = std::string(kRt) + "to_bits(" + v + ")";
        init += (k ? ", " : "") + v;
      }
      declarations_ += "  [[maybe_unused]] std::array<" + type + ", " + std::to_string(g.length) + "> " + g.name +
                       " = {" + init + "};\n";
    }
  }

  void add_paths(const ir::InterfaceVar& v, const std::string& base) {
    if (v.first == ir::kNoReg) return;
    for (uint32_t k = 0; k < v.type.slot_count(); ++k) fixed_paths_[v.first + k] = element_path(base, v.type, k);
  }

  void place_registers(const std::vector<bool>& referenced) {
    // Named registers first, so GLSL variables keep their plain names and temporaries
    // ("t", "t_2", ...) take what is left.
    for (int pass = 0; pass < 2; ++pass)
      for (Reg r = 0; r < m_.regs.size(); ++r) {
        bool named = m_.regs[r].var >= 0 || m_.regs[r].cls == ir::RegClass::kOutput;
        if (named == (pass == 0)) place_register(r, referenced);
      }
  }

  void place_register(Reg r, const std::vector<bool>& referenced) {
    if (!referenced[r] || places_[r].kind != Kind::kNone) return;
    std::string v = fixed_value(r);
    if (!v.empty()) {
      places_[r] = Place{m_.regs[r].cls == ir::RegClass::kConstant ? Kind::kLiteral : Kind::kReadOnly, v, -1, 0};
      return;
    }
    std::string name = names_.unique(local_base(r));
    places_[r] = Place{Kind::kLocal, name, -1, 0};
    ScalarType t = m_.regs[r].type;
    declarations_ += "  [[maybe_unused]] " + reg_type(t) + " " + name + " = " + widened(t, literal(t, 0)) + ";\n";
  }

  std::string read(Reg r) {
    if (r == ir::kNoReg || r >= places_.size()) throw std::logic_error("read of a missing register");
    const Place& p = places_[r];
    switch (p.kind) {
      case Kind::kLiteral:
      case Kind::kReadOnly:
      case Kind::kLocal: return p.text;
      case Kind::kGroup: {
        const Group& g = groups_[size_t(p.group)];
        std::string e = g.name + "[" + std::to_string(p.offset) + "]";
        return g.words ? std::string(kRt) + "from_bits<" + reg_type(m_.regs[r].type) + ">(" + e + ")" : e;
      }
      case Kind::kNone: break;
    }
    throw std::logic_error("read of an unplaced register " + std::to_string(r));
  }

  void write(Reg r, const std::string& value, std::string& out) {
    const Place& p = places_.at(r);
    std::string t = reg_type(m_.regs[r].type);
    if (p.kind == Kind::kLocal) {
      line(out, p.text + " = " + value + ";");
    } else if (p.kind == Kind::kGroup) {
      const Group& g = groups_[size_t(p.group)];
      std::string e = g.name + "[" + std::to_string(p.offset) + "]";
      line(out, e + " = " + (g.words ? std::string(kRt) + "to_bits(static_cast<" + t + ">(" + value + "))" : value) + ";");
    } else {
      throw std::logic_error("write to a read-only register " + std::to_string(r));
    }
  }

  // ---------------------------------------------------------------- statements
  void line(std::string& out, const std::string& text) { out += std::string(size_t(indent_) * 2, ' ') + text + "\n"; }

  void source_comment(const ir::SourceLoc& loc, std::string& out) {
    if (loc.line == 0 || loc.line == last_line_) return;
    last_line_ = loc.line;
    std::string text;
    if (loc.line <= ctx_.source_lines.size()) {
      text = ctx_.source_lines[loc.line - 1];
      size_t a = text.find_first_not_of(" \t");
      text = a == std::string::npos ? "" : text.substr(a);
      while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
      // A comment must not end in a backslash (it would continue onto the next line).
      while (!text.empty() && text.back() == '\\') text.pop_back();
    }
    line(out, "// " + ctx_.file_name + ":" + std::to_string(loc.line) + (text.empty() ? "" : ": " + text));
  }

  std::string where(const ir::SourceLoc& loc) const { return "\"" + ctx_.file_name + ":" + std::to_string(loc.line) + "\""; }

  /// A block; inside loops it charges the interpreter's instruction budget as the
  /// interpreter does (the block's statement count on entry).
  void block(const ir::Block& b, std::string& out, bool charged, bool skip_last = false) {
    if (charged && !b.empty()) {
      ir::SourceLoc loc = ir::loc_of(b.front());
      line(out, std::string(kRt) + "charge(" + executed_ + ", " + std::to_string(b.size()) + ", " + where(loc) + ", " +
                    std::to_string(loc.line) + ");");
    }
    for (size_t k = 0; k + (skip_last ? 1 : 0) < b.size(); ++k) stmt(b[k], out);
  }

  struct Breakable {
    bool is_loop;
    int id;
    bool in_continuing = false;
    bool break_used = false, continue_used = false;
  };

  void stmt(const ir::Stmt& s, std::string& out) {
    bool charged = loop_depth_ > 0;
    ir::visit(s, ir::Overloaded{[&](const ir::Inst& i) {
                                  source_comment(i.loc, out);
                                  inst(i, out);
                                },
                                [&](const ir::IfStmt& f) {
                                  source_comment(f.loc, out);
                                  if_stmt(f, out, charged);
                                },
                                [&](const ir::LoopStmt& l) {
                                  source_comment(l.loc, out);
                                  loop_stmt(l, out);
                                },
                                [&](const ir::SwitchStmt& sw) {
                                  source_comment(sw.loc, out);
                                  switch_stmt(sw, out, charged);
                                },
                                [&](const ir::ScopeStmt& sc) { scope_stmt(sc, out, charged); },
                                [&](const ir::JumpStmt& j) { jump(j, out); }});
  }

  void if_stmt(const ir::IfStmt& f, std::string& out, bool charged) {
    line(out, "if (" + read(f.cond) + ") {");
    ++indent_;
    block(f.then_block, out, charged);
    --indent_;
    if (!f.else_block.empty()) {
      line(out, "} else {");
      ++indent_;
      block(f.else_block, out, charged);
      --indent_;
    }
    line(out, "}");
  }

  void loop_stmt(const ir::LoopStmt& l, std::string& out) {
    int id = next_label_++;
    std::string it = names_.unique("iterations");
    line(out, "for (uint64_t " + it + " = 0;;) {");
    ++indent_;
    const std::string at = where(l.loc) + ", " + std::to_string(l.loc.line);
    line(out, std::string(kRt) + "count_iteration(" + it + ", " + at + ");");
    line(out, std::string(kRt) + "charge(" + executed_ + ", 1, " + at + ");");
    breakables_.push_back(Breakable{true, id});
    ++loop_depth_;
    block(l.body, out, true);
    if (breakables_.back().continue_used) line(out, "continue_" + std::to_string(id) + ":;");
    breakables_.back().in_continuing = true;
    block(l.continuing, out, true);
    --loop_depth_;
    breakables_.pop_back();
    --indent_;
    line(out, "}");
  }

  void scope_stmt(const ir::ScopeStmt& sc, std::string& out, bool charged) {
    int id = next_label_++;
    line(out, "{  // " + sc.function);
    ++indent_;
    std::vector<Breakable> saved;
    saved.swap(breakables_);  // break/continue never cross a function boundary
    returns_.push_back(ReturnTarget{id, false});
    // A `return` that ends the scope needs no jump (the usual last statement).
    const ir::Block& body = sc.body;
    const auto* last = body.empty() ? nullptr : std::get_if<ir::JumpStmt>(&body.back().node);
    bool trailing_return = last && last->kind == ir::JumpKind::kReturn;
    block(body, out, charged, trailing_return);
    bool used = returns_.back().used;
    returns_.pop_back();
    saved.swap(breakables_);
    --indent_;
    line(out, "}");
    if (used) line(out, "return_" + std::to_string(id) + ":;");
  }

  void switch_stmt(const ir::SwitchStmt& sw, std::string& out, bool charged) {
    int id = next_label_++;
    std::string sel = read(sw.selector);
    bool is_uint = m_.regs[sw.selector].type == ScalarType::kUint;
    line(out, "{  // switch");
    ++indent_;
    int default_case = -1;
    for (size_t c = 0; c < sw.cases.size(); ++c) {
      if (sw.cases[c].is_default) default_case = int(c);
      if (sw.cases[c].values.empty()) continue;
      std::string cond;
      for (int32_t v : sw.cases[c].values) {
        std::string lit = is_uint ? literal(ScalarType::kUint, uint32_t(v)) : literal(ScalarType::kInt, uint32_t(v));
        cond += (cond.empty() ? "" : " || ") + sel + " == " + lit;
      }
      line(out, "if (" + cond + ") goto case_" + std::to_string(id) + "_" + std::to_string(c) + ";");
    }
    std::string end = "switch_end_" + std::to_string(id);
    line(out, default_case >= 0 ? "goto case_" + std::to_string(id) + "_" + std::to_string(default_case) + ";"
                                : "goto " + end + ";");
    breakables_.push_back(Breakable{false, id});
    for (size_t c = 0; c < sw.cases.size(); ++c) {
      line(out, "case_" + std::to_string(id) + "_" + std::to_string(c) + ":;");  // falls through
      block(sw.cases[c].body, out, charged);
    }
    breakables_.pop_back();
    --indent_;
    line(out, "}");
    line(out, end + ":;");
  }

  void jump(const ir::JumpStmt& j, std::string& out) {
    switch (j.kind) {
      case ir::JumpKind::kBreak: {
        if (breakables_.empty()) throw std::logic_error("break outside a loop or switch");
        Breakable& b = breakables_.back();
        line(out, b.is_loop ? "break;" : "goto switch_end_" + std::to_string(b.id) + ";");
        return;
      }
      case ir::JumpKind::kContinue: {
        // Switches forward `continue` to their loop; C++ `continue` from the continuing
        // block starts the next iteration, as the interpreter's continue mask does.
        for (auto it = breakables_.rbegin(); it != breakables_.rend(); ++it) {
          if (!it->is_loop) continue;
          if (it->in_continuing) {
            line(out, "continue;");
          } else {
            it->continue_used = true;
            line(out, "goto continue_" + std::to_string(it->id) + ";");
          }
          return;
        }
        throw std::logic_error("continue outside a loop");
      }
      case ir::JumpKind::kReturn:
        if (returns_.empty()) throw std::logic_error("return outside a function scope");
        returns_.back().used = true;
        line(out, "goto return_" + std::to_string(returns_.back().id) + ";");
        return;
      case ir::JumpKind::kDiscard: throw std::logic_error("discard in a generated function");
    }
  }

  // ---------------------------------------------------------------- ops
  // C++'s own operators where ir/semantics.h defines the op as exactly that operator, so the
  // header reads as the shader did ("" for the other ops); tests/codegen/header_runtime_test.cpp
  // holds each to its semantics.h function.
  static std::string operator_expression(Op op, const std::string& a, const std::string& b, const std::string& c,
                                         const std::string& dtype) {
    std::string e;
    switch (op) {
      case Op::kMov: e = a; break;
      case Op::kSelect: e = "(" + a + " ? " + b + " : " + c + ")"; break;
      case Op::kBitcast: e = std::string(kRt) + "bitcast<" + dtype + ">(" + a + ")"; break;
      case Op::kFAdd: e = a + " + " + b; break;
      case Op::kFSub: e = a + " - " + b; break;
      case Op::kFMul: e = a + " * " + b; break;
      case Op::kFDiv: e = a + " / " + b; break;
      case Op::kFNeg: e = "-" + a; break;
      case Op::kFLt:
      case Op::kSLt:
      case Op::kULt: e = "(" + a + " < " + b + ")"; break;
      case Op::kFLe:
      case Op::kSLe:
      case Op::kULe: e = "(" + a + " <= " + b + ")"; break;
      case Op::kFGt:
      case Op::kSGt:
      case Op::kUGt: e = "(" + a + " > " + b + ")"; break;
      case Op::kFGe:
      case Op::kSGe:
      case Op::kUGe: e = "(" + a + " >= " + b + ")"; break;
      case Op::kFEq: e = "(" + a + " == " + b + ")"; break;
      case Op::kFNe: e = "(" + a + " != " + b + ")"; break;
      case Op::kBAnd: e = "(" + a + " && " + b + ")"; break;
      case Op::kBOr: e = "(" + a + " || " + b + ")"; break;
      case Op::kBNot: e = "!" + a; break;
      default: break;
    }
    return e;
  }

  /// The op's semantics.h function: at double under fp64, else at its default (float).
  std::string sem_call(const char* op, std::initializer_list<std::string> args, int count) const {
    std::string s = std::string(kRt) + "sem::" + op + (wide_ ? "<double>(" : "(");
    int k = 0;
    for (const std::string& x : args) {
      if (k == count) break;
      s += (k++ ? ", " : "") + x;
    }
    return s + ")";
  }

  void inst(const ir::Inst& i, std::string& out) {
    if (i.op == Op::kStoreIdx) {
      const Place& p = places_.at(Reg(i.imm));
      if (p.kind != Kind::kGroup) throw std::logic_error("indexed store outside a register range");
      const Group& g = groups_[size_t(p.group)];
      std::string idx = "uint32_t(" + read(i.src[1]) + ")";
      std::string cond = idx + " < " + std::to_string(i.imm2) + "u";
      if (i.src[2] != ir::kNoReg) cond += " && " + read(i.src[2]);
      std::string v = read(i.src[0]);
      if (g.words) v = std::string(kRt) + "to_bits(static_cast<" + reg_type(m_.regs[i.src[0]].type) + ">(" + v + "))";
      line(out, "if (" + cond + ") " + g.name + "[" + std::to_string(p.offset) + "u + " + idx + "] = " + v + ";");
      return;
    }
    if (i.op == Op::kSample) throw std::logic_error("texture lookup in a generated function");
    if (i.op == Op::kCheck || i.op == Op::kCheckNewInf) return;  // undefined-operation findings are the evaluators' (docs/precision.md)
    const ScalarType dt = m_.regs[i.dst].type;
    const std::string dtype = reg_type(dt);
    std::string a = i.src[0] != ir::kNoReg ? read(i.src[0]) : "";
    std::string b = i.src[1] != ir::kNoReg ? read(i.src[1]) : "";
    std::string c = i.src[2] != ir::kNoReg ? read(i.src[2]) : "";
    std::string e = operator_expression(i.op, a, b, c, dtype);
    if (e.empty()) switch (i.op) {
      // Every other scalar op: its ir/semantics.h function, by the op's name. Integer ops of
      // either signedness ("n") return the word; the cast gives it the register's type.
#define OP(name, mnemonic, nsrc, sig)                                         \
  case Op::k##name:                                                           \
    e = sem_call(#name, {a, b, c}, nsrc);                                     \
    if (sig[0] == 'n') e = dtype + "(" + e + ")";                             \
    break;
#define OP_NONSCALAR(name, mnemonic, nsrc, sig)
#include "ir/ops.def"
#undef OP_NONSCALAR
#undef OP
      // A function called on its own has no quad to difference over (docs/codegen-header.md).
      case Op::kDFdx:
      case Op::kDFdy: e = "0.0f"; break;
      case Op::kLoadIdx: {
        const Place& p = places_.at(Reg(i.imm));
        if (p.kind != Kind::kGroup) throw std::logic_error("indexed load outside a register range");
        const Group& g = groups_[size_t(p.group)];
        e = std::string(kRt) + "load_index(" + g.name + ", " + std::to_string(p.offset) + "u, " +
            std::to_string(i.imm2) + "u, uint32_t(" + a + "))";
        if (g.words) e = std::string(kRt) + "from_bits<" + dtype + ">(" + e + ")";
        break;
      }
      case Op::kStoreIdx:
      case Op::kSample:
      case Op::kCheck:
      case Op::kCheckNewInf: break;  // handled above
    }
    write(i.dst, e, out);
  }

  // ---------------------------------------------------------------- results
  std::string epilogue() {
    std::string out;
    indent_ = 1;
    std::string result;
    for (const ir::InterfaceVar& o : m_.outputs) {
      std::string target;
      if (o.name == "return") {
        result = names_.unique("result");
        line(out, cpp_type(o.type) + " " + result + "{};");
        target = result;
      } else {
        target = identifier(o.name);
      }
      for (uint32_t k = 0; k < o.type.slot_count(); ++k) {
        // Under fp64 a float result is rounded once, here, to its binary32 type.
        const bool narrow = wide_ && m_.regs[o.first + k].type == ScalarType::kFloat;
        line(out, element_path(target, o.type, k) + " = " + (narrow ? "float(" + read(o.first + k) + ")" : read(o.first + k)) + ";");
      }
    }
    if (!result.empty()) line(out, "return " + result + ";");
    return out;
  }

  struct ReturnTarget {
    int id;
    bool used;
  };

  const ir::FunctionModule& f_;
  const ir::Module& m_;
  const EmitContext& ctx_;
  const bool wide_;  // fp64: float registers are doubles
  NameTable names_;
  std::map<Reg, std::string> fixed_paths_;
  std::vector<Group> groups_;
  std::vector<Place> places_;
  std::string declarations_;
  std::string executed_;
  bool has_loops_ = false;
  int indent_ = 1;
  int loop_depth_ = 0;
  int next_label_ = 0;
  uint32_t last_line_ = 0;
  std::vector<Breakable> breakables_;
  std::vector<ReturnTarget> returns_;
};

}  // namespace

bool reads_uniforms(const ir::FunctionModule& f) {
  for (const ir::InterfaceVar& u : f.module.uniforms)
    if (u.used && !u.type.is_sampler()) return true;
  return false;
}

std::string function_signature(const ir::FunctionModule& f, const EmitContext& ctx) {
  std::string s = cpp_type(f.return_type) + " " + identifier(f.name) + "(";
  bool first = true;
  for (const ir::FunctionParam& p : f.params) {
    s += first ? "" : ", ";
    first = false;
    bool by_ref = p.qualifier != ir::FunctionParam::Qualifier::kIn;
    s += "[[maybe_unused]] " + cpp_type(p.type) + (by_ref ? "& " : " ") + identifier(p.name);
  }
  if (reads_uniforms(f)) s += std::string(first ? "" : ", ") + "const " + ctx.uniforms_type + "& uniforms";
  return s + ")";
}

std::string emit_function(const ir::FunctionModule& f, const EmitContext& ctx) {
  return FunctionEmitter(f, ctx).run();
}

}  // namespace fragcheck::codegen::header
