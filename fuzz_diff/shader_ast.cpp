// The printer (shader_ast.h): every expression fully parenthesized, so precedence never
// depends on the tree's shape.
#include "fuzz_diff/shader_ast.h"

#include <sstream>

namespace fragcheck::fuzz_diff {

const char* ty_name(Ty t) {
  switch (t) {
    case Ty::kFloat: return "float";
    case Ty::kVec2: return "vec2";
    case Ty::kVec3: return "vec3";
    case Ty::kVec4: return "vec4";
    case Ty::kInt: return "int";
    case Ty::kBool: return "bool";
  }
  return "float";
}

int ty_components(Ty t) {
  switch (t) {
    case Ty::kVec2: return 2;
    case Ty::kVec3: return 3;
    case Ty::kVec4: return 4;
    default: return 1;
  }
}

Ty vec_of(int n) { return n == 2 ? Ty::kVec2 : n == 3 ? Ty::kVec3 : n == 4 ? Ty::kVec4 : Ty::kFloat; }

namespace {

void print_expr(std::ostream& o, const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::kLiteral:
    case Expr::Kind::kName: o << e.text; return;
    case Expr::Kind::kCall:
      o << e.text << "(";
      for (size_t k = 0; k < e.args.size(); ++k) {
        if (k) o << ", ";
        print_expr(o, e.args[k]);
      }
      o << ")";
      return;
    case Expr::Kind::kUnary:
      // -(x), not -x: a negative literal operand would print as the decrement --1.0.
      o << e.text << "(";
      print_expr(o, e.args[0]);
      o << ")";
      return;
    case Expr::Kind::kBinary:
      o << "(";
      print_expr(o, e.args[0]);
      o << " " << e.text << " ";
      print_expr(o, e.args[1]);
      o << ")";
      return;
    case Expr::Kind::kTernary:
      o << "(";
      print_expr(o, e.args[0]);
      o << " ? ";
      print_expr(o, e.args[1]);
      o << " : ";
      print_expr(o, e.args[2]);
      o << ")";
      return;
    case Expr::Kind::kMember:
      print_expr(o, e.args[0]);
      o << "." << e.text;
      return;
    case Expr::Kind::kIndex:
      print_expr(o, e.args[0]);
      o << "[";
      print_expr(o, e.args[1]);
      o << "]";
      return;
  }
}

void print_block(std::ostream& o, const std::vector<Stmt>& body, int indent);

void print_stmt(std::ostream& o, const Stmt& s, int indent) {
  const std::string pad(size_t(indent) * 2, ' ');
  switch (s.kind) {
    case Stmt::Kind::kDecl:
      if (s.array_size > 0) {
        o << pad << ty_name(s.type) << " " << s.name << "[" << s.array_size << "];\n";
        for (int k = 0; k < s.array_size; ++k) {
          o << pad << s.name << "[" << k << "] = ";
          print_expr(o, s.exprs[size_t(k) % s.exprs.size()]);
          o << ";\n";
        }
        return;
      }
      o << pad << (s.struct_value ? "S" : ty_name(s.type)) << " " << s.name << " = ";
      print_expr(o, s.exprs[0]);
      o << ";\n";
      return;
    case Stmt::Kind::kAssign:
      o << pad;
      print_expr(o, s.exprs[0]);
      o << " " << s.op << " ";
      print_expr(o, s.exprs[1]);
      o << ";\n";
      return;
    case Stmt::Kind::kIf:
      o << pad << "if (";
      print_expr(o, s.exprs[0]);
      o << ") {\n";
      print_block(o, s.body, indent + 1);
      if (!s.else_body.empty()) {
        o << pad << "} else {\n";
        print_block(o, s.else_body, indent + 1);
      }
      o << pad << "}\n";
      return;
    case Stmt::Kind::kFor:
      o << pad << "for (int " << s.name << " = 0; " << s.name << " < " << s.trip << "; " << s.name << "++) {\n";
      print_block(o, s.body, indent + 1);
      o << pad << "}\n";
      return;
    case Stmt::Kind::kBreak: o << pad << "break;\n"; return;
    case Stmt::Kind::kContinue: o << pad << "continue;\n"; return;
    case Stmt::Kind::kDiscard: o << pad << "discard;\n"; return;
    case Stmt::Kind::kReturn:
      o << pad << "return";
      if (!s.exprs.empty()) {
        o << " ";
        print_expr(o, s.exprs[0]);
      }
      o << ";\n";
      return;
    case Stmt::Kind::kExpr:
      o << pad;
      print_expr(o, s.exprs[0]);
      o << ";\n";
      return;
  }
}

void print_block(std::ostream& o, const std::vector<Stmt>& body, int indent) {
  for (const Stmt& s : body) print_stmt(o, s, indent);
}

}  // namespace

std::string print_fragment(const ShaderProgram& p) {
  std::ostringstream o;
  const bool es3 = p.version == 300;
  if (es3) o << "#version 300 es\n";
  o << "precision highp float;\nprecision highp int;\n";
  o << (es3 ? "in" : "varying") << " vec2 v_texcoord;\n";
  if (es3) o << "out vec4 fc_color;\n";
  for (const Uniform& u : p.uniforms) o << "uniform " << ty_name(u.type) << " " << u.name << ";\n";
  if (p.has_struct) o << "struct S { float f; vec3 v; };\n";
  for (const Function& f : p.functions) {
    o << ty_name(f.result) << " " << f.name << "(";
    for (size_t k = 0; k < f.params.size(); ++k) {
      if (k) o << ", ";
      o << f.params[k].qualifier << " " << ty_name(f.params[k].type) << " " << f.params[k].name;
    }
    o << ") {\n";
    print_block(o, f.body, 1);
    o << "}\n";
  }
  o << "void main() {\n";
  print_block(o, p.main_body, 1);
  o << "}\n";
  return o.str();
}

std::string print_vertex(int version) {
  if (version == 300)
    return "#version 300 es\nin vec4 position;\nin vec2 texcoord;\nout vec2 v_texcoord;\n"
           "void main() { v_texcoord = texcoord; gl_Position = position; }\n";
  return "attribute vec4 position;\nattribute vec2 texcoord;\nvarying vec2 v_texcoord;\n"
         "void main() { v_texcoord = texcoord; gl_Position = position; }\n";
}

}  // namespace fragcheck::fuzz_diff
