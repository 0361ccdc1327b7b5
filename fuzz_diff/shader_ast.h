// The random shaders of `fragcheck fuzz-diff` as a small syntax tree of their own, printed to
// GLSL ES 1.00 or 3.00 text. The generator builds it, the reducer edits it (a statement
// removed, an expression replaced by a literal or by one of its operands), and the printer is
// the only place that knows the two versions' spellings.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fragcheck::fuzz_diff {

enum class Ty : uint8_t { kFloat, kVec2, kVec3, kVec4, kInt, kBool };
const char* ty_name(Ty t);
int ty_components(Ty t);  // 1 for scalars
Ty vec_of(int n);         // kFloat for 1

struct Expr {
  enum class Kind : uint8_t {
    kLiteral,  // text is the spelling
    kName,     // a variable, uniform or input: text is its name
    kCall,     // text(args...): built-ins, constructors, user functions
    kUnary,    // text args[0]  (-, !)
    kBinary,   // args[0] text args[1]
    kTernary,  // args[0] ? args[1] : args[2]
    kMember,   // args[0].text (a swizzle or a struct field)
    kIndex,    // args[0][args[1]]
  };
  Kind kind = Kind::kLiteral;
  Ty type = Ty::kFloat;
  std::string text;
  std::vector<Expr> args;
};

struct Stmt {
  enum class Kind : uint8_t {
    kDecl,      // type name = exprs[0];  (array_size > 0: type name[array_size]; then each element set)
    kAssign,    // target op exprs[0];  (target is an l-value expression, op "=", "+=", ...)
    kIf,        // if (exprs[0]) body else else_body
    kFor,       // for (int name = 0; name < trip; name++) body
    kBreak,
    kContinue,
    kDiscard,
    kReturn,    // return exprs[0] (none in void functions)
    kExpr,      // exprs[0];  (a call for its side effects)
  };
  Kind kind = Kind::kExpr;
  Ty type = Ty::kFloat;
  std::string name, op = "=";
  int array_size = 0, trip = 0;
  bool struct_value = false;  // kDecl of a struct S (exprs[0] is its constructor)
  std::vector<Expr> exprs;  // kAssign: exprs[0] the target, exprs[1] the value
  std::vector<Stmt> body, else_body;
};

struct Param {
  std::string qualifier;  // "in", "out", "inout"
  Ty type = Ty::kFloat;
  std::string name;
};

struct Function {
  std::string name;
  Ty result = Ty::kFloat;
  std::vector<Param> params;
  std::vector<Stmt> body;
};

struct Uniform {
  Ty type = Ty::kFloat;
  std::string name;
  std::vector<double> values;  // one per component
};

struct ShaderProgram {
  int version = 100;  // 100 or 300 (ES)
  std::vector<Uniform> uniforms;
  bool has_struct = false;  // struct S { float f; vec3 v; } is declared
  std::vector<Function> functions;
  std::vector<Stmt> main_body;  // ends by writing the colour output
};

/// The fragment shader's text. The inputs are `v_texcoord` (vec2 in [0, 1]) and the uniforms;
/// the colour output is gl_FragColor (1.00) or `fc_color` (3.00).
std::string print_fragment(const ShaderProgram& p);
/// The vertex shader every generated fragment shader is drawn with (a full-screen quad).
std::string print_vertex(int version);

}  // namespace fragcheck::fuzz_diff
