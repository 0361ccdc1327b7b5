// The IR module: one fully inlined entry point per shader stage, as a tree of structured
// statements over scalar registers. Read-only once passes have run; per-run state lives in
// interp/.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "ir/op.h"
#include "ir/types.h"

namespace fragcheck::ir {

using Reg = uint32_t;
constexpr Reg kNoReg = UINT32_MAX;

enum class Stage : uint8_t { kVertex, kFragment };
const char* stage_name(Stage s);

/// What a register holds for the run. Temporaries are written unmasked by every op; variables
/// are the only registers whose writes look at the execution mask.
enum class RegClass : uint8_t {
  kTemp,      // expression result
  kVariable,  // local or global GLSL variable, function parameter
  kConstant,  // value fixed at compile time (const_bits)
  kUniform,   // set per draw
  kInput,     // attribute or varying, set per lane before the stage runs
  kOutput,    // stage output, read after the stage ran
  kBuiltin,   // gl_FragCoord, gl_FrontFacing, ... filled by the rasterizer
};

struct RegInfo {
  ScalarType type = ScalarType::kFloat;
  Precision precision = Precision::kNone;
  RegClass cls = RegClass::kTemp;
  uint32_t const_bits = 0;  // for kConstant: the 32-bit value
  int32_t var = -1;         // index into Module::vars for named registers (dump only)
};

/// One scalar operation on every lane.
struct Inst {
  Op op = Op::kMov;
  Reg dst = kNoReg;
  std::array<Reg, 3> src{kNoReg, kNoReg, kNoReg};
  int32_t imm = 0;   // LoadIdx/StoreIdx: range start; Sample: tex op index
  int32_t imm2 = 0;  // LoadIdx/StoreIdx: range length
  SourceLoc loc;
  int32_t origin = -1;  // index into Module::origins: the user's call or operator (-1: none)
};

struct Stmt;
using Block = std::vector<Stmt>;

struct IfStmt {
  Reg cond = kNoReg;
  Block then_block, else_block;
  SourceLoc loc;
};

/// One loop form for for/while/do-while: `body` runs, then `continuing` (the for-increment,
/// or a do-while test); `break`/`continue` work from either. Loop tests are explicit
/// `if (!c) break;` inside body or continuing.
struct LoopStmt {
  Block body, continuing;
  SourceLoc loc;
};

struct SwitchCase {
  std::vector<int32_t> values;  // case labels (bit patterns for uint selectors)
  bool is_default = false;
  Block body;                   // falls through into the next case
};

struct SwitchStmt {
  Reg selector = kNoReg;
  std::vector<SwitchCase> cases;
  SourceLoc loc;
};

/// An inlined function body: `return` inside it leaves this scope (the lane rejoins after it).
struct ScopeStmt {
  Block body;
  std::string function;  // name, for dumps
  SourceLoc loc;
};

enum class JumpKind : uint8_t { kBreak, kContinue, kReturn, kDiscard };
struct JumpStmt {
  JumpKind kind = JumpKind::kBreak;
  SourceLoc loc;
};

struct Stmt {
  std::variant<Inst, IfStmt, LoopStmt, SwitchStmt, ScopeStmt, JumpStmt> node;
};

/// A named GLSL variable's register range, for dumps, interfaces and diagnostics.
struct Variable {
  std::string name;
  Type type;
  Reg first = kNoReg;
  RegClass cls = RegClass::kVariable;
  bool global = false;  // a global variable: lives across inlined function scopes
};

enum class Interpolation : uint8_t { kSmooth, kFlat, kNoPerspective };

enum class Builtin : uint8_t {
  kNone,
  kPosition,
  kPointSize,
  kVertexId,
  kInstanceId,
  kFragCoord,
  kFrontFacing,
  kPointCoord,
  kFragColor,  // ES 1.00 gl_FragColor: broadcast to every draw buffer
  kFragData,   // gl_FragData[n]
  kFragDepth,
};

/// A stage input, output or uniform: its GLSL name and type and where its registers are.
struct InterfaceVar {
  std::string name;
  Type type;
  Precision precision = Precision::kNone;
  Reg first = kNoReg;
  Interpolation interpolation = Interpolation::kSmooth;
  int location = -1;  // layout(location), -1 when not given
  Builtin builtin = Builtin::kNone;
  bool used = true;   // false once DCE found no reads (inputs/uniforms) or writes (outputs)
  bool static_use = false;  // referenced anywhere in the source (GLSL's "statically used")
  std::vector<uint32_t> initializer;  // desktop uniform initializer, one word per register
};

enum class TexKind : uint8_t { kImplicit, kBias, kLod, kGrad, kFetch, kSize };

/// Operands of one texture lookup; an Inst with op Sample refers to it by index.
struct TexOp {
  TexKind kind = TexKind::kImplicit;
  SamplerDim dim = SamplerDim::k2D;
  ScalarType result = ScalarType::kFloat;  // float, int or uint texels
  bool shadow = false;
  bool projective = false;
  Reg sampler = kNoReg;             // register holding the texture unit
  std::array<Reg, 4> coord{kNoReg, kNoReg, kNoReg, kNoReg};
  uint8_t coord_count = 0;
  Reg lod_or_bias = kNoReg;         // bias (kBias), lod (kLod, kFetch, kSize)
  std::array<Reg, 3> ddx{kNoReg, kNoReg, kNoReg}, ddy{kNoReg, kNoReg, kNoReg};
  std::array<int32_t, 3> offset{0, 0, 0};
  SourceLoc loc;
};

/// Calls f on every register operand of a tex op (absent ones are kNoReg and skipped). The
/// const and mutable forms serve analyses and rewrites alike.
template <class T, class F>
void for_each_tex_operand(T& t, F&& f) {
  auto visit = [&](auto& r) {
    if (r != kNoReg) f(r);
  };
  visit(t.sampler);
  for (auto& r : t.coord) visit(r);
  visit(t.lod_or_bias);
  for (auto& r : t.ddx) visit(r);
  for (auto& r : t.ddy) visit(r);
}

/// The name under which a vertex output reaches the fragment stage: its own, except for the
/// desktop colours (gl_FrontColor is read as gl_Color). The linker and the renderer both match
/// varyings by it.
inline std::string varying_link_name(const std::string& vertex_output) {
  if (vertex_output == "gl_FrontColor") return "gl_Color";
  if (vertex_output == "gl_FrontSecondaryColor") return "gl_SecondaryColor";
  return vertex_output;
}

/// Where a Check op reports: the source location and what went undefined there, worded after
/// the user's construct ("pow(x, y) with x < 0"), not after the lowered op.
struct CheckSite {
  SourceLoc loc;
  std::string what;
};

/// What the user wrote where an instruction came from: "pow", "normalize", "/", "int", and
/// where that name is (a call's instructions carry the closing parenthesis' place).
struct Origin {
  std::string name;
  SourceLoc at;
};

/// A key for a source location (file, line, column), for tables indexed by it.
inline uint64_t loc_key(const SourceLoc& l) {
  return (uint64_t(l.file) << 48) | (uint64_t(l.line & 0xffffffu) << 24) | uint64_t(l.column & 0xffffffu);
}

struct Module {
  Stage stage = Stage::kFragment;
  int version = 100;       // GLSL version (100, 300, 110, 120, 130)
  bool es = true;
  /// Lowered at the fp64 precision: every float register holds a binary64 value when the
  /// stage runs (Executor<Fp64Policy>, fp64 kernels and headers); the interface stays binary32
  /// (docs/precision.md, "fp64").
  bool binary64 = false;
  std::vector<std::string> files;  // source names, indexed by SourceLoc::file
  std::vector<RegInfo> regs;
  std::vector<Variable> vars;
  std::vector<TexOp> tex_ops;
  std::vector<InterfaceVar> inputs, outputs, uniforms;
  /// Check ops' sites (Inst::imm indexes it).
  std::vector<CheckSite> checks;
  /// The GLSL built-ins and operators instructions were lowered from (Inst::origin): findings
  /// name them and point at them.
  std::vector<Origin> origins;
  Block body;
};

}  // namespace fragcheck::ir
