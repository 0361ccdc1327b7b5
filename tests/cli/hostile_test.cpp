// Hostile shaders: endless and enormous loops, exponential inlining, huge and deeply nested
// sources. Each must end in a diagnostic with a place (or compile, when it is merely big), in
// bounded time and memory, never a crash, hang or allocation failure.
#include <gtest/gtest.h>

#include <string>

#include "frontend/frontend.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace fragcheck {
namespace {

const char* kVS = "attribute vec4 position;\nvoid main() { gl_Position = position; }\n";
const char* kVS300 = "#version 300 es\nin vec4 position;\nvoid main() { gl_Position = position; }\n";

struct Drawn {
  bool built = false, drawn = false;
  Diagnostics diags;
  interp::Framebuffer fb;
  std::string log() const { return format_diagnostics(diags); }
  const Diagnostic* first_error() const {
    for (const Diagnostic& d : diags)
      if (d.severity == Severity::kError) return &d;
    return nullptr;
  }
};

/// Small budgets, so a runaway shader fails fast.
interp::Budget small_budget() {
  interp::Budget b;
  b.max_loop_iterations = 1000;
  b.max_instructions = 1u << 20;
  return b;
}

/// Build `fs` (and `vs`) and draw a full-screen quad on 8x8 pixels, uniforms set by `set`.
Drawn draw(const std::string& fs, const std::string& vs = kVS, interp::Budget budget = small_budget(),
           const std::function<void(interp::UniformStore&)>& set = {}) {
  Drawn out;
  frontend::BuildResult b = frontend::build_program({vs, "hostile.vert"}, {fs, "hostile.frag"}, frontend::CompileOptions{});
  out.diags = b.diagnostics;
  if (!b.ok()) return out;
  out.built = true;
  interp::Program prog(std::move(b.vertex), std::move(b.fragment));
  interp::UniformStore store(prog);
  if (set) set(store);
  interp::DrawCall call;
  call.uniforms = &store;
  call.attribs = {{"position", 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1}}};
  call.count = 6;
  out.fb = interp::Framebuffer(8, 8, prog.draw_buffer_count());
  interp::RenderState state;
  state.threads = 1;
  state.budget = budget;
  interp::DrawResult r = interp::draw(prog, call, state, out.fb);
  out.drawn = r.ok;
  out.diags.insert(out.diags.end(), r.diagnostics.begin(), r.diagnostics.end());
  return out;
}

frontend::StageResult compile_fs(const std::string& fs, const frontend::CompileOptions& opts = {}) {
  return frontend::compile_stage({fs, "hostile.frag"}, ir::Stage::kFragment, opts);
}

std::string first_error(const Diagnostics& d) {
  for (const Diagnostic& x : d)
    if (x.severity == Severity::kError) return x.str();
  return "(no error)";
}


// ---- runaway loops --------------------------------------------------------------------------

TEST(HostileLoop, EndlessWhileLoopEndsAtItsLine) {
  Drawn d = draw(R"(precision mediump float;
uniform float step_size;
void main() {
  float x = 0.0;
  while (x >= 0.0) {
    x += step_size;
  }
  gl_FragColor = vec4(x);
})");
  ASSERT_TRUE(d.built) << d.log();
  EXPECT_FALSE(d.drawn);
  const Diagnostic* e = d.first_error();
  ASSERT_NE(e, nullptr) << d.log();
  EXPECT_EQ(e->file, "hostile.frag");
  EXPECT_EQ(e->line, 5) << d.log();
  EXPECT_NE(e->message.find("loop ran more than 1000 iterations (endless loop?)"), std::string::npos) << d.log();
}

TEST(HostileLoop, EmptyEndlessForLoop) {
  // DCE leaves nothing in the body; the loop must still end by its budget.
  Drawn d = draw("precision mediump float;\nvoid main() {\n  for (;;) {}\n  gl_FragColor = vec4(1.0);\n}\n");
  ASSERT_TRUE(d.built) << d.log();
  EXPECT_FALSE(d.drawn);
  ASSERT_NE(d.first_error(), nullptr) << d.log();
  EXPECT_EQ(d.first_error()->line, 3) << d.log();
}

TEST(HostileLoop, EndlessLoopInTheVertexShader) {
  Drawn d = draw("precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n",
                 "attribute vec4 position;\nvoid main() {\n  vec4 p = position;\n"
                 "  for (int i = 0; i >= 0; i += 0) { p.x += 1.0; }\n  gl_Position = p;\n}\n");
  ASSERT_TRUE(d.built) << d.log();
  EXPECT_FALSE(d.drawn);
  const Diagnostic* e = d.first_error();
  ASSERT_NE(e, nullptr) << d.log();
  EXPECT_EQ(e->file, "hostile.vert") << d.log();
  EXPECT_EQ(e->line, 4) << d.log();
}

TEST(HostileLoop, DeeplyNestedHugeLoopsHitTheInstructionBudget) {
  // Each loop alone is within the iteration budget's reach only after 10^8 steps; nested four
  // deep they are 10^32. The instruction budget per batch ends them.
  std::string fs = R"(precision highp float;
uniform float u;
void main() {
  float s = 0.0;
  for (int i = 0; i < 100000000; i++)
    for (int j = 0; j < 100000000; j++)
      for (int k = 0; k < 100000000; k++)
        for (int l = 0; l < 100000000; l++)
          s += u;
  gl_FragColor = vec4(s);
})";
  interp::Budget budget;
  budget.max_loop_iterations = uint64_t(1) << 40;  // leave it to the instruction budget
  budget.max_instructions = 1u << 20;
  Drawn d = draw(fs, kVS, budget);
  ASSERT_TRUE(d.built) << d.log();
  EXPECT_FALSE(d.drawn);
  const Diagnostic* e = d.first_error();
  ASSERT_NE(e, nullptr) << d.log();
  EXPECT_NE(e->message.find("instruction budget of 1048576 exceeded"), std::string::npos) << d.log();
  EXPECT_GE(e->line, 5) << d.log();
  EXPECT_LE(e->line, 9) << d.log();
}

TEST(HostileLoop, NestedLoopsWithTheDefaultBudgetEnd) {
  // What a scene render gets: the default budget must stop 10^16 iterations quickly too.
  std::string fs = R"(precision highp float;
uniform float u;
void main() {
  float s = 0.0;
  for (int i = 0; i < 100000000; i++)
    for (int j = 0; j < 100000000; j++)
      s += u;
  gl_FragColor = vec4(s);
})";
  Drawn d = draw(fs, kVS, interp::Budget{});
  ASSERT_TRUE(d.built) << d.log();
  EXPECT_FALSE(d.drawn);
  ASSERT_NE(d.first_error(), nullptr) << d.log();
  EXPECT_EQ(d.first_error()->line, 6) << d.log();  // the inner loop runs out first
}

TEST(HostileArith, IntegerTrapsDoNotTrap) {
  // x / 0, INT_MIN / -1, INT_MIN % -1 and oversized shifts at run time: undefined in GLSL,
  // fatal in C++ if evaluated naively. The draw must come back with some value.
  Drawn d = draw(R"(#version 300 es
precision highp float;
precision highp int;
uniform int zero;
uniform int minus_one;
uniform int big_shift;
out vec4 color;
void main() {
  int m = -2147483647 - 1;
  int a = 100 / zero;
  int b = m / minus_one;
  int c = m % minus_one;
  int e = 7 % zero;
  int f = 1 << big_shift;
  uint g = 5u / uint(zero);
  color = vec4(float(a), float(b), float(c + e + f), float(g));
})",
                 kVS300, small_budget(), [](interp::UniformStore& s) {
                   s.set("zero", {0});
                   s.set("minus_one", {-1});
                   s.set("big_shift", {40});
                 });
  ASSERT_TRUE(d.built) << d.log();
  EXPECT_TRUE(d.drawn) << d.log();
}

// ---- exponential inlining -------------------------------------------------------------------

/// f0 .. fN, each f(i) calling f(i-1) twice: 2^N inlined calls of f0.
std::string doubling_chain(int n, bool with_values) {
  std::string s = "precision highp float;\n";
  if (with_values) {
    s += "varying float v;\nfloat f0(float x) { return x * 1.5 + 0.25; }\n";
    for (int i = 1; i <= n; ++i)
      s += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) + "(x) + f" +
           std::to_string(i - 1) + "(x * 0.5); }\n";
    s += "void main() { gl_FragColor = vec4(f" + std::to_string(n) + "(v)); }\n";
  } else {
    s += "void f0() { }\n";
    for (int i = 1; i <= n; ++i)
      s += "void f" + std::to_string(i) + "() { f" + std::to_string(i - 1) + "(); f" + std::to_string(i - 1) + "(); }\n";
    s += "void main() { f" + std::to_string(n) + "(); gl_FragColor = vec4(1.0); }\n";
  }
  return s;
}

TEST(HostileInlining, ExponentialVoidCallsAreTooLargeWithTheDefaultLimits) {
  // No registers are needed here (empty void functions), so only the statement limit stops
  // 2^30 inlined scopes; before it existed this exhausted memory.
  frontend::StageResult r = compile_fs(doubling_chain(30, false));
  EXPECT_FALSE(r.ok);
  std::string e = first_error(r.diagnostics);
  EXPECT_NE(e.find("hostile.frag:"), std::string::npos) << e;
  EXPECT_NE(e.find("shader is too large: it needs more than 262144 IR statements after inlining"), std::string::npos) << e;
  EXPECT_NE(e.find("(inlining main -> f30 (line 33) -> f29"), std::string::npos) << e;
}

TEST(HostileInlining, ExponentialValueCallsAreTooLarge) {
  frontend::StageResult r = compile_fs(doubling_chain(30, true));
  EXPECT_FALSE(r.ok);
  std::string e = first_error(r.diagnostics);
  EXPECT_NE(e.find("shader is too large: it needs more than 65536 scalar registers"), std::string::npos) << e;
  EXPECT_NE(e.find("(inlining main -> f30 (line 34) ->"), std::string::npos) << e;
}

TEST(HostileInlining, ExponentialCallsThroughBuildProgram) {
  frontend::CompileOptions small;
  small.max_statements = 1u << 14;
  frontend::BuildResult r = frontend::build_program({kVS, "hostile.vert"}, {doubling_chain(24, false), "hostile.frag"}, small);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(first_error(r.diagnostics).find("too large"), std::string::npos) << format_diagnostics(r.diagnostics);
}

TEST(HostileInlining, ModerateInliningFitsTheDefaultLimits) {
  // 2^10 inlined calls: big for a shader, well inside the limits.
  frontend::StageResult r = compile_fs(doubling_chain(10, true));
  EXPECT_TRUE(r.ok) << format_diagnostics(r.diagnostics);
}

// ---- huge and deeply nested sources ---------------------------------------------------------

TEST(HostileSource, VeryLongSourceIsRefused) {
  std::string fs = "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n";
  fs += "// " + std::string(2u << 20, 'x') + "\n";
  frontend::StageResult r = compile_fs(fs);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(first_error(r.diagnostics).find("shader source is too large (" + std::to_string(fs.size()) +
                                            " bytes; the limit is 1048576)"),
            std::string::npos)
      << first_error(r.diagnostics);
}

TEST(HostileSource, LongButOrdinarySourceCompiles) {
  std::string fs = "precision mediump float;\nuniform float u;\nvoid main() {\n  float x = 0.0;\n";
  for (int i = 0; i < 4000; ++i) fs += "  x = x * 0.5 + u * " + std::to_string(i) + ".0;\n";
  fs += "  gl_FragColor = vec4(x);\n}\n";
  frontend::StageResult r = compile_fs(fs);
  EXPECT_TRUE(r.ok) << first_error(r.diagnostics);
}

TEST(HostileSource, DeeplyNestedParenthesesGiveADiagnostic) {
  // glslang's parser stack holds 10,000 entries: "memory exhausted", with the line.
  int n = 20000;
  std::string fs = "precision mediump float;\nuniform float u;\nvoid main() {\n  float x = " + std::string(size_t(n), '(') +
                   "u" + std::string(size_t(n), ')') + ";\n  gl_FragColor = vec4(x);\n}\n";
  frontend::StageResult r = compile_fs(fs);
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].line, 4) << format_diagnostics(r.diagnostics);
  EXPECT_NE(r.diagnostics[0].message.find("memory exhausted"), std::string::npos) << format_diagnostics(r.diagnostics);
}

TEST(HostileSource, NestedParenthesesWithinTheParserLimitCompile) {
  int n = 2000;
  std::string fs = "precision mediump float;\nuniform float u;\nvoid main() {\n  float x = " + std::string(size_t(n), '(') +
                   "u" + std::string(size_t(n), ')') + ";\n  gl_FragColor = vec4(x);\n}\n";
  frontend::StageResult r = compile_fs(fs);
  EXPECT_TRUE(r.ok) << first_error(r.diagnostics);
}

std::string long_sum(int terms) {
  std::string fs = "precision mediump float;\nuniform float u;\nvoid main() {\n  float x = u";
  fs.reserve(fs.size() + size_t(terms) * 2 + 64);
  for (int i = 0; i < terms; ++i) fs += "+u";
  return fs + ";\n  gl_FragColor = vec4(x);\n}\n";
}

TEST(HostileSource, LongSumGivesADiagnosticNotAStackOverflow) {
  // 20,000 terms make a left-leaning tree 20,000 deep: lowering used to recurse through it
  // and overflow the stack (SIGSEGV). It now stops at its nesting limit, with the line.
  frontend::StageResult r = compile_fs(long_sum(20000));
  EXPECT_FALSE(r.ok);
  std::string e = first_error(r.diagnostics);
  EXPECT_NE(e.find("hostile.frag:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("nested too deeply (more than 4096 levels)"), std::string::npos) << e;
}

TEST(HostileSource, VeryLongSumSurvivesGlslang) {
  // 60,000 terms overflow glslang's own recursive traversals on an 8 MB stack; the frontend
  // runs glslang on a large stack, so this is a diagnostic too.
  frontend::StageResult r = compile_fs(long_sum(60000));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(first_error(r.diagnostics).find("nested too deeply"), std::string::npos) << first_error(r.diagnostics);
}

TEST(HostileSource, SumWithinTheNestingLimitCompiles) {
  frontend::StageResult r = compile_fs(long_sum(3000));
  EXPECT_TRUE(r.ok) << first_error(r.diagnostics);
}

TEST(HostileSource, DeeplyNestedBlocks) {
  int n = 6000;
  std::string fs = "precision mediump float;\nuniform float u;\nvoid main() {\n  float x = 0.0;\n" +
                   std::string(size_t(n), '{') + " x += u; " + std::string(size_t(n), '}') +
                   "\n  gl_FragColor = vec4(x);\n}\n";
  frontend::StageResult r = compile_fs(fs);
  EXPECT_FALSE(r.ok);  // glslang or the nesting limit refuses; either way a diagnostic
  EXPECT_NE(first_error(r.diagnostics).find("hostile.frag:"), std::string::npos) << first_error(r.diagnostics);
}

std::string else_if_chain(int n) {
  std::string fs = "precision mediump float;\nuniform float u;\nvoid main() {\n  float x = 0.0;\n  ";
  for (int i = 0; i < n; ++i) fs += "if (u > " + std::to_string(i) + ".0) x = " + std::to_string(i) + ".0; else ";
  return fs + "x = -1.0;\n  gl_FragColor = vec4(x);\n}\n";
}

TEST(HostileSource, LongElseIfChain) {
  frontend::StageResult r = compile_fs(else_if_chain(1000));
  EXPECT_TRUE(r.ok) << first_error(r.diagnostics);
  // Past glslang's parser stack (some 3,000 else-ifs): "memory exhausted" at the line.
  r = compile_fs(else_if_chain(5000));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(first_error(r.diagnostics).find("hostile.frag:5: error: memory exhausted"), std::string::npos)
      << first_error(r.diagnostics);
}

TEST(HostileSource, ManyFunctionsAndStatementsThroughBuildProgram) {
  std::string fs = "precision mediump float;\nuniform float u;\n";
  for (int i = 0; i < 500; ++i)
    fs += "float g" + std::to_string(i) + "(float x) { return x * " + std::to_string(i) + ".0 + u; }\n";
  fs += "void main() {\n  float x = u;\n";
  for (int i = 0; i < 500; ++i) fs += "  x = g" + std::to_string(i) + "(x);\n";
  fs += "  gl_FragColor = vec4(x);\n}\n";
  frontend::BuildResult r = frontend::build_program({kVS, "hostile.vert"}, {fs, "hostile.frag"}, frontend::CompileOptions{});
  EXPECT_TRUE(r.ok()) << format_diagnostics(r.diagnostics);
}

TEST(HostileSource, EmptyAndBinaryGarbage) {
  for (std::string text : {std::string(), std::string("\0\0\0", 3), std::string("\xff\xfe\x01 void main", 12),
                           std::string(1000, '#'), std::string("#define A A\nA\n"), std::string("/* never closed")}) {
    frontend::StageResult r = compile_fs(text);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_errors(r.diagnostics)) << "no error for input of " << text.size() << " bytes";
  }
}

}  // namespace
}  // namespace fragcheck
