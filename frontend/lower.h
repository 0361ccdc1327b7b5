// Lowering of one glslang AST (one stage) into ir::Module. The Lowerer walks the tree by
// recursive descent (as GlslangToSpv does, taking loops and selections over itself): values
// are flattened into scalar registers, l-values are lists of scalar slots (a register, or a
// dynamically indexed register range), and every user function call is inlined.
// The implementation is split by node kind: lower_decls.cpp (symbols and interfaces),
// lower_expr.cpp (operators, constructors, access chains), lower_builtins.cpp (built-in
// functions, one per family of the spec's chapter 8), lower_texture.cpp (lookups),
// lower_control.cpp (statements and calls).
#pragma once

#include <glslang/Include/intermediate.h>

#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "ir/builder.h"
#include "base/diagnostic.h"
#include "ir/function_module.h"
#include "ir/module.h"

namespace fragcheck::frontend {

/// Thrown inside lowering for input the frontend cannot handle; becomes a diagnostic.
struct LowerError : std::runtime_error {
  LowerError(const std::string& msg, const glslang::TSourceLoc& l, bool link = false)
      : std::runtime_error(msg), loc(l), link_error(link) {}
  glslang::TSourceLoc loc;
  bool link_error;  // a program-level error (a called function with no body)
};

/// A flattened r-value: slot_count(type) registers.
struct Value {
  ir::Type type;
  std::vector<ir::Reg> regs;
  ir::Precision precision = ir::Precision::kNone;
};

/// One scalar of an l-value: a fixed register, or element `index` of a register range.
struct Slot {
  ir::Reg reg = ir::kNoReg;        // static slot
  ir::Reg range_first = ir::kNoReg;  // dynamic slot: range and flat index into it
  uint32_t range_len = 0;
  ir::Reg index = ir::kNoReg;
  ir::Reg valid = ir::kNoReg;      // bool: inner indices in range (kNoReg = always)
  /// Dynamic index over registers that are not one range (v.zyx[i]): element k is choices[k].
  std::vector<ir::Reg> choices;
  bool dynamic() const { return index != ir::kNoReg; }
};

struct LValue {
  ir::Type type;
  std::vector<Slot> slots;
  ir::Precision precision = ir::Precision::kNone;
};

/// A built-in function call with its arguments lowered (lower_builtins.cpp): what each family
/// of built-ins reads, and the value it builds.
struct BuiltinCall {
  glslang::TOperator op = glslang::EOpNull;
  glslang::TSourceLoc loc;  // glslang's place for the call
  int32_t origin = -1;      // Module::origins entry of the call, -1 when not recorded
  std::vector<Value> args;
  /// The call's precision widened to its arguments'; the float ops of the expansion use it.
  ir::Precision precision = ir::Precision::kNone;
  /// Of the first argument (float without arguments): picks the float, int or uint op.
  ir::ScalarType scalar = ir::ScalarType::kFloat;
  /// Of the call's type and precision, empty; the family appends the result's registers.
  Value result;
};

struct VarInfo {
  ir::Type type;
  ir::Reg first = ir::kNoReg;
  ir::Precision precision = ir::Precision::kNone;
  ir::RegClass cls = ir::RegClass::kVariable;
  int interface_index = -1;  // index into inputs/outputs/uniforms when it is one
};

class Lowerer {
 public:
  /// `source` is the stage's (main) source text: it locates global declarations, which
  /// glslang gives no line.
  Lowerer(ir::Module& module, glslang::TIntermediate& intermediate, const std::string& file_name,
          const std::string& source, uint32_t max_registers, uint32_t max_statements);

  /// Lower the whole stage. Errors are appended to `diags`; returns false on any error.
  bool run(Diagnostics& diags);
  /// Lower one function definition (`mangled`, glslang's name) as its own module
  /// (lower_function.cpp, ir/function_module.h). Returns false on a lowering error,
  /// appended to `diags`.
  bool run_function(const std::string& mangled, ir::FunctionModule& out, Diagnostics& diags);
  /// After a failed run(): the error belongs to linking, not compiling.
  bool failed_at_link() const { return failed_at_link_; }

  // ---- lower_decls.cpp
  ir::Type convert_type(const glslang::TType& t, const glslang::TSourceLoc& loc);
  ir::Precision convert_precision(const glslang::TQualifier& q) const;
  ir::Precision precision_of(const glslang::TIntermTyped* n) const;
  VarInfo& symbol(const glslang::TIntermSymbol* s);
  void declare_linker_objects(glslang::TIntermAggregate* objects);
  Value constant_value(const glslang::TType& type, const glslang::TConstUnionArray& c,
                       const glslang::TSourceLoc& loc, bool contiguous);

  // ---- lower_expr.cpp
  Value rvalue(glslang::TIntermTyped* n);
  LValue lvalue(glslang::TIntermTyped* n);
  Value load(const LValue& lv);
  void store(const LValue& lv, const Value& v);
  Value binary(glslang::TIntermBinary* n);
  Value unary(glslang::TIntermUnary* n);
  Value aggregate(glslang::TIntermAggregate* n);
  Value construct(glslang::TIntermAggregate* n);
  Value selection_value(glslang::TIntermSelection* n);
  Value arith(glslang::TOperator op, const ir::Type& result, const Value& a, const Value& b,
              const glslang::TSourceLoc& loc);
  Value compare_all(bool equal, const Value& a, const Value& b);
  ir::Reg convert_scalar(ir::Reg r, ir::ScalarType to, ir::Precision p);
  Value convert(const Value& v, const ir::Type& to);
  Value index_value(const Value& base, ir::Reg index, const glslang::TSourceLoc& loc);
  Value make_value(const ir::Type& t, ir::Precision p);
  bool has_side_effects(TIntermNode* n);

  // ---- lower_builtins.cpp: one function per family of GLSL ES 3.00 chapter 8 (section
  // numbers; ES 1.00 has no §8.4 packing, so its later sections are one lower). Each takes
  // the call with its arguments lowered and returns false, having emitted nothing, for an
  // op that is not of its family.
  /// Built-in function ops; returns false when `op` is not a built-in function. Lookups go
  /// to texture(), modf and ftransform to their own functions, the rest to the families.
  bool builtin(glslang::TOperator op, glslang::TIntermTyped* node,
               const std::vector<glslang::TIntermTyped*>& args, Value* out);
  /// §8.1 angle and trigonometry: radians, degrees, sin ... atanh.
  bool builtin_angle(BuiltinCall& call);
  /// §8.2 exponential: pow, exp, log, exp2, log2, sqrt, inversesqrt.
  bool builtin_exponential(BuiltinCall& call);
  /// §8.3 common: abs ... smoothstep, isnan, isinf and the bit casts, float, int and uint.
  bool builtin_common(BuiltinCall& call);
  /// §8.3 modf, on its own because it writes its second argument, an l-value.
  Value builtin_modf(const std::vector<glslang::TIntermTyped*>& args, const glslang::TSourceLoc& loc);
  /// §8.4 floating-point pack and unpack: snorm, unorm and half 2x16.
  bool builtin_packing(BuiltinCall& call);
  /// §8.5 geometric: length, distance, dot, cross, normalize, faceforward, reflect, refract.
  bool builtin_geometric(BuiltinCall& call);
  /// Desktop GLSL's ftransform() (1.20 §8.4), on its own because it reads built-in variables,
  /// not arguments.
  Value builtin_ftransform(const glslang::TSourceLoc& loc);
  /// §8.6 matrix: transpose, determinant, inverse, outerProduct (matrixCompMult is a
  /// component-wise multiply, lower_expr.cpp's).
  bool builtin_matrix(BuiltinCall& call);
  /// §8.7 vector relational: any, all (the comparisons and not() are lower_expr.cpp's).
  bool builtin_vector_relational(BuiltinCall& call);
  /// §8.9 fragment processing: dFdx, dFdy, fwidth (GLSL ES 1.00 only with
  /// OES_standard_derivatives).
  bool builtin_derivative(BuiltinCall& call);
  /// Desktop GLSL's noise1..noise4 (1.20 §8.9), lowered to the constant 0.
  bool builtin_noise(BuiltinCall& call);

  // ---- lower_texture.cpp
  Value texture(glslang::TOperator op, glslang::TIntermTyped* node,
                const std::vector<glslang::TIntermTyped*>& args);

  // ---- lower_control.cpp
  void statement(TIntermNode* n);
  void if_statement(glslang::TIntermSelection* n);
  void loop_statement(glslang::TIntermLoop* n);
  void switch_statement(glslang::TIntermSwitch* n);
  void branch_statement(glslang::TIntermBranch* n);
  Value call(glslang::TIntermAggregate* n);

  // helpers shared by all files
  ir::Builder& b() { return builder_; }
  ir::Module& module() { return m_; }
  void set_loc(const glslang::TSourceLoc& loc);
  /// Records what the user wrote at `loc` in Module::origins, so findings on the instructions
  /// lowered from it name it (ir/passes/ub_checks.cpp): for a call, `known_name` found at or
  /// before `loc` (glslang places a call at or inside its closing parenthesis), else the name
  /// before the parenthesis matching the one at `loc`; for an operator, the operator there.
  /// Returns its index (-1 when nothing is found there), for set_loc's second argument.
  int32_t record_origin(const glslang::TSourceLoc& loc, bool is_call, const char* known_name = nullptr);
  /// set_loc, and the instructions emitted next come from origin `origin` (record_origin).
  void set_loc(const glslang::TSourceLoc& loc, int32_t origin) {
    set_loc(loc);
    builder_.set_origin(origin);
  }
  /// A Check op for the lanes where `violated` holds, reported as `what` at origin `origin`'s
  /// place (lower_builtins.cpp's argument checks: smoothstep, clamp).
  void check_call(ir::Reg violated, const std::string& what, int32_t origin, const glslang::TSourceLoc& loc);
  [[noreturn]] void unsupported(const std::string& what, const glslang::TSourceLoc& loc);
  [[noreturn]] void fail(const std::string& what, const glslang::TSourceLoc& loc);
  /// A diagnostic in this shader at `loc`, or at the statement being lowered when glslang
  /// gave no location.
  Diagnostic diagnostic_at(const std::string& msg, const glslang::TSourceLoc& loc) const;
  ir::Reg emit(ir::Op op, ir::ScalarType t, ir::Precision p, ir::Reg a, ir::Reg c2 = ir::kNoReg,
               ir::Reg c3 = ir::kNoReg) {
    ir::Reg r = builder_.emit(op, t, p, a, c2, c3);
    if (r >= max_registers_ || builder_.appended() > max_statements_) check_limits(glslang::TSourceLoc{});
    return r;
  }
  ir::Reg fconst(float v) { return builder_.const_float(v); }
  /// Replace v's registers by copies, so later writes to the variables it reads (side effects
  /// further right in the expression, or the store it feeds) cannot change it.
  void snapshot(Value& v);
  /// A register range that holds a copy of v: v's own registers when they already are one.
  ir::Reg contiguous(const Value& v);
  /// Check the module's register and statement counts against the limits.
  void check_limits(const glslang::TSourceLoc& loc);
  /// The place of a global symbol's declaration (glslang's linker objects have no line).
  glslang::TSourceLoc declaration_loc(const glslang::TIntermSymbol* s) const;

  /// Lowering recurses over the tree: a hostile `u + u + ... + u` with ten thousand terms
  /// would overflow the stack. Nesting deeper than this is an error instead.
  static constexpr int kMaxNesting = 4096;
  struct NestingGuard {
    NestingGuard(Lowerer& l, const glslang::TSourceLoc& loc) : l_(l) {
      if (++l_.nesting_ > kMaxNesting) {
        --l_.nesting_;
        l_.fail("expression or statement nested too deeply (more than " + std::to_string(kMaxNesting) + " levels)", loc);
      }
    }
    ~NestingGuard() { --l_.nesting_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;

   private:
    Lowerer& l_;
  };

 private:
  struct Frame {
    std::unordered_map<long long, VarInfo> locals;
    VarInfo return_var;
    std::string function;
  };
  friend struct ControlAccess;

  VarInfo* find_symbol(long long id);
  VarInfo& create_symbol(const glslang::TIntermSymbol* s);

  ir::Module& m_;
  glslang::TIntermediate& intermediate_;
  ir::Builder builder_;
  std::string file_name_;
  const std::string& source_;
  std::vector<size_t> line_starts_;  // of source_, made on first use (record_origin)
  uint32_t max_registers_;
  uint32_t max_statements_;
  std::unordered_map<long long, VarInfo> globals_;
  std::vector<Frame> frames_;
  std::map<std::string, glslang::TIntermAggregate*> functions_;
  std::vector<std::string> call_stack_;
  std::vector<int> call_lines_;  // line of each call_stack_ entry's call site (0 for main)
  int loop_depth_ = 0;
  int nesting_ = 0;
  bool failed_at_link_ = false;

 public:
  // control-flow helpers used by lower_control.cpp
  std::vector<Frame>& frames() { return frames_; }
  std::map<std::string, glslang::TIntermAggregate*>& functions() { return functions_; }
  std::vector<std::string>& call_stack() { return call_stack_; }
  std::unordered_map<long long, VarInfo>& globals() { return globals_; }
};

ir::ScalarType scalar_of(glslang::TBasicType bt);

}  // namespace fragcheck::frontend
