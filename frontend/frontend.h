// GLSL source -> ir::Module through glslang. One call compiles and links a vertex+fragment
// pair; diagnostics carry file:line:col, and anything the lowering cannot handle is an
// "unsupported: <what>" error, never an abort.
#pragma once

#include <string>
#include <vector>

#include "base/diagnostic.h"
#include "ir/function_module.h"
#include "ir/module.h"
#include "ir/precision_policy.h"
#include "ir/ub_policy.h"

namespace fragcheck::frontend {

struct ShaderSource {
  std::string text;
  std::string name;  // used in diagnostics ("shader.frag")
};

struct CompileOptions {
  /// Version assumed when the source has no #version line (100 = GLSL ES 1.00; 110/120 desktop).
  int default_version = 100;
  /// gl_MaxDrawBuffers and the size of gl_FragData.
  int max_draw_buffers = 4;
  /// Run DCE and constant folding after lowering (off only for IR debugging).
  bool optimize = true;
  /// How mediump and lowp values round (ir/passes/lower_precision.cpp); applied with or
  /// without `optimize`.
  ir::PrecisionPolicy precision = ir::PrecisionPolicy::kFp32;
  /// Operations GLSL ES leaves undefined: checked at run time (ir/passes/ub_checks.cpp) unless
  /// off, and calls glslang folds from literal arguments reported now, as warnings, or as
  /// errors that fail the compile under kError. Off by default, which costs nothing.
  ir::UbPolicy ub = ir::UbPolicy::kOff;
  /// Fragment-stage source places whose ops keep binary32 under fp16/es-min: the stability
  /// report measures what each place's rounding costs by leaving it out.
  std::vector<ir::SourceLoc> precision_exempt;
  std::vector<std::string> precision_exempt_interface;  // uniforms/inputs read at binary32
  std::vector<ir::SourceLoc> precision_exempt_vertex;   // the vertex stage's such places
  /// Evaluate every float register in binary64 whatever `precision` (which fp64 implies): the
  /// policy's rounding ops still round, so a place rounded alone under fp16 has every other
  /// op exact to binary64 (the stability report's attribution against an fp64 reference).
  bool binary64 = false;
  /// Hard limits against hostile input. Inlining every call can grow code exponentially
  /// (f1 calls f0 twice, f2 calls f1 twice, ...): lowering stops with a "too large" error when
  /// the stage needs more scalar registers, or more IR statements, than these. The interpreter
  /// keeps every register for 64 lanes (256 bytes each, per thread) and zeroes the variables
  /// for every batch, so 65,536 registers cost 16 MB a thread; the dEQP and piglit suites
  /// pass with a quarter of that.
  uint32_t max_registers = 1u << 16;
  uint32_t max_statements = 1u << 18;
  /// Longest accepted source text per compilation unit, in bytes. glslang recurses over its
  /// tree, so the source length bounds the stack a flat `u+u+...+u` needs (see frontend.cpp).
  size_t max_source_bytes = 1u << 20;
  /// Most tokens the preprocessor may produce, by the bound of frontend/macro_budget.h: a
  /// source whose macros expand further is refused before glslang runs.
  double max_expanded_tokens = double(1u << 21);
  /// Address space a compile may add to the process, in bytes (0: no ceiling). Beyond it
  /// glslang's allocations fail and the compile ends with an error instead of exhausting the
  /// machine. Not applied in sanitizer builds, which reserve terabytes of shadow memory.
  size_t max_compile_memory = size_t(640) << 20;
};

struct BuildResult {
  enum class Status { kOk, kCompileError, kLinkError };
  Status status = Status::kOk;
  Diagnostics diagnostics;  // errors and warnings from both stages and the link
  ir::Module vertex, fragment;
  bool ok() const { return status == Status::kOk; }
};

/// Compile one stage on its own (for `fragcheck ir`).
struct StageResult {
  bool ok = false;
  Diagnostics diagnostics;
  ir::Module module;
};
StageResult compile_stage(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts);

/// Compile both stages and link them: interface matching, then lowering to IR.
BuildResult build_program(const ShaderSource& vertex, const ShaderSource& fragment,
                          const CompileOptions& opts);
/// Desktop GLSL allows several compilation units per stage (one defines main, others define
/// functions it calls); they are linked into one module per stage.
BuildResult build_program(const std::vector<ShaderSource>& vertex,
                          const std::vector<ShaderSource>& fragment, const CompileOptions& opts);

/// Every user function of one shader lowered on its own (ir/function_module.h says what each
/// module holds), for emit-cpp's C++ header.
struct FunctionsResult {
  bool ok = false;  // the source compiled (individual functions may still be refused)
  Diagnostics diagnostics;
  std::vector<ir::FunctionModule> functions;  // every defined function but main, in source order
};
FunctionsResult lower_functions(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts);

/// The glslang fragcheck was built with ("12.0.0").
std::string glslang_version();

}  // namespace fragcheck::frontend
