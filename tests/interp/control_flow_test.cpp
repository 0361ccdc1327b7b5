// Divergent control flow in the quad-batched interpreter: every test makes neighbouring lanes
// take different paths (by gl_FragCoord) and checks each pixel against the same program
// evaluated in plain C++, so a wrong execution mask shows up as a wrong pixel.
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <string>

#include "frontend/frontend.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

using Rgba = std::array<float, 4>;
using Expect = std::function<Rgba(int x, int y)>;

testing::RenderOutput render300(const std::string& fs, int w = 8, int h = 8) {
  testing::DrawSpec spec;
  spec.width = w;
  spec.height = h;
  spec.clear = {-1, -1, -1, -1};
  return testing::render(fs, spec, testing::kPassthroughVS300);
}

// Compares every pixel; stops reporting after a few mismatches so a broken mask stays readable.
void expect_image(const testing::RenderOutput& out, int w, int h, const Expect& expected) {
  ASSERT_TRUE(out.ok) << out.log;
  int failures = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Rgba want = expected(x, y), got = testing::pixel(out, x, y);
      for (int c = 0; c < 4; ++c)
        if (!(want[c] == got[c]) && failures++ < 8)
          ADD_FAILURE() << "pixel (" << x << "," << y << ") channel " << c << ": got " << got[c]
                        << ", want " << want[c];
    }
  EXPECT_EQ(failures, 0);
}

constexpr Rgba kCleared{-1, -1, -1, -1};

// ---- discard ---------------------------------------------------------------------------------

// Quad q of the 8x8 tile (q = x/2 + 4*(y/2)) discards lane i (i = x%2 + 2*(y%2)) when bit i of
// q is set, so the 16 quads cover all 16 discard patterns. Derivatives taken before the discard
// are in uniform control flow, so the survivors must see the exact 1/8 of the full-screen v_uv.
TEST(ControlFlow, DiscardEveryLaneSubsetOfAQuad) {
  auto out = render300(R"(#version 300 es
precision highp float;
in vec2 v_uv;
out vec4 o;
void main() {
  float du = dFdx(v_uv.x);
  float dv = dFdy(v_uv.y);
  float wu = fwidth(v_uv.x);
  ivec2 p = ivec2(gl_FragCoord.xy);
  int q = p.x / 2 + 4 * (p.y / 2);
  int lane = p.x % 2 + 2 * (p.y % 2);
  if (((q >> lane) & 1) == 1) discard;
  o = vec4(du, dv, wu, 2.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    int q = x / 2 + 4 * (y / 2), lane = x % 2 + 2 * (y % 2);
    if ((q >> lane) & 1) return kCleared;
    return {0.125f, 0.125f, 0.125f, 2.0f};
  });
}

// A discard in the middle of a loop: the discarded lane must stop (no write), its quad
// neighbours must run the loop to the end.
TEST(ControlFlow, DiscardInsideLoopInOneLane) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int n = 0;
  for (int i = 0; i < 8; ++i) {
    if (i == p.x && p.y % 2 == 1 && p.x % 2 == 0) discard;
    n += i;
  }
  o = vec4(float(n), float(p.x), float(p.y), 1.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    if (y % 2 == 1 && x % 2 == 0) return kCleared;
    return {28.0f, float(x), float(y), 1.0f};
  });
}

// ---- loops -------------------------------------------------------------------------------------

TEST(ControlFlow, BreakInHalfTheLanes) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int n = 0;
  int last = -1;
  for (int i = 0; i < 10; ++i) {
    if ((p.x + p.y) % 2 == 0 && i == p.x + 1) break;
    n += 1;
    last = i;
  }
  int after = n * 3;  // runs for every lane once the loop is done
  o = vec4(float(n), float(last), float(after), 1.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    int n = 0, last = -1;
    for (int i = 0; i < 10; ++i) {
      if ((x + y) % 2 == 0 && i == x + 1) break;
      n += 1;
      last = i;
    }
    return {float(n), float(last), float(n * 3), 1.0f};
  });
}

TEST(ControlFlow, ContinueInSomeLanes) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int s = 0;
  int skipped = 0;
  for (int i = 0; i < 8; ++i) {
    if ((i + p.y) % 3 == 0 && p.x > 2) {
      skipped += 1;
      continue;
    }
    s += i;
  }
  o = vec4(float(s), float(skipped), 0.0, 1.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    int s = 0, skipped = 0;
    for (int i = 0; i < 8; ++i) {
      if ((i + y) % 3 == 0 && x > 2) {
        skipped += 1;
        continue;
      }
      s += i;
    }
    return {float(s), float(skipped), 0.0f, 1.0f};
  });
}

int nested_reference(int x, int y, int* inner_runs) {
  int acc = 0;
  *inner_runs = 0;
  for (int i = 0; i < 6; ++i) {
    if (i == y % 6) continue;
    if (i > x + 1) break;
    for (int j = 0; j < 6; ++j) {
      if (j == (x + i) % 4) continue;
      if (j > (y + i) % 5) break;
      acc += i * 10 + j;
      *inner_runs += 1;
    }
    acc += 100;
  }
  return acc;
}

TEST(ControlFlow, NestedLoopsDivergentBreakAndContinueAtBothLevels) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int acc = 0;
  int inner_runs = 0;
  for (int i = 0; i < 6; ++i) {
    if (i == p.y % 6) continue;
    if (i > p.x + 1) break;
    for (int j = 0; j < 6; ++j) {
      if (j == (p.x + i) % 4) continue;
      if (j > (p.y + i) % 5) break;
      acc += i * 10 + j;
      inner_runs += 1;
    }
    acc += 100;
  }
  o = vec4(float(acc), float(inner_runs), 0.0, 1.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    int runs = 0;
    int acc = nested_reference(x, y, &runs);
    return {float(acc), float(runs), 0.0f, 1.0f};
  });
}

// In a do-while, continue jumps to the loop test (the `continuing` block), it does not skip it.
TEST(ControlFlow, DoWhileContinueStillRunsTheTest) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int k = 0;
  int c = 0;
  do {
    k++;
    if (k % 2 == p.x % 2) continue;
    c += k;
  } while (k < p.y + 2);
  o = vec4(float(k), float(c), 0.0, 1.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    int k = 0, c = 0;
    do {
      k++;
      if (k % 2 == x % 2) continue;
      c += k;
    } while (k < y + 2);
    return {float(k), float(c), 0.0f, 1.0f};
  });
}

// Every pixel of a 16x16 target runs a different number of iterations (0..255).
TEST(ControlFlow, TripCountFromFragCoordDiffersPerPixel) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  int n = int(gl_FragCoord.x) + 16 * int(gl_FragCoord.y);
  int count = 0;
  int sum = 0;
  for (int i = 0; i < n; ++i) {
    count++;
    sum += i;
  }
  int k = 0;
  while (k * k < n) k++;  // ceil(sqrt(n)), a second data-dependent loop
  o = vec4(float(count), float(sum), float(k), 1.0);
}
)",
                       16, 16);
  expect_image(out, 16, 16, [](int x, int y) -> Rgba {
    int n = x + 16 * y, k = 0;
    while (k * k < n) k++;
    return {float(n), float(n * (n - 1) / 2), float(k), 1.0f};
  });
}

// ---- functions -------------------------------------------------------------------------------

// Lanes with u < 0.5 return early; both groups must get their own out/inout values copied back
// and continue with the code after the call.
TEST(ControlFlow, EarlyReturnFromInlinedFunctionCopiesOutParamsForBothGroups) {
  auto out = render300(R"(#version 300 es
precision highp float;
in vec2 v_uv;
out vec4 o;
float f(float x, out float r, inout float acc) {
  r = -1.0;
  acc += 1.0;
  if (x < 0.5) {
    r = x * 2.0;
    return 10.0;
  }
  acc += 2.0;
  r = x + 100.0;
  return 20.0;
}
void main() {
  float r = 7.0;
  float acc = 5.0;
  float ret = f(v_uv.x, r, acc);
  o = vec4(ret, r, acc, ret + acc);
}
)");
  expect_image(out, 8, 8, [](int x, int) -> Rgba {
    float u = (float(x) + 0.5f) / 8.0f;
    if (u < 0.5f) return {10.0f, u * 2.0f, 6.0f, 16.0f};
    return {20.0f, u + 100.0f, 8.0f, 28.0f};
  });
}

// Two levels of inlining, each returning early in a different set of lanes, and the same
// function inlined at two call sites with different divergence.
int inner_ref(int a, int* trace) {
  *trace += 1;
  if (a % 3 == 0) return a * 2;
  *trace += 10;
  return a + 1;
}
int outer_ref(int a, int b, int* trace) {
  if (b % 2 == 1) {
    *trace += 100;
    return inner_ref(a, trace) + 1000;
  }
  int v = inner_ref(a + b, trace);
  if (v > 6) return v;
  *trace += 1000;
  return -v;
}

TEST(ControlFlow, NestedFunctionsReturnEarlyAtBothLevels) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
int inner(int a, inout int trace) {
  trace += 1;
  if (a % 3 == 0) return a * 2;
  trace += 10;
  return a + 1;
}
int outer(int a, int b, inout int trace) {
  if (b % 2 == 1) {
    trace += 100;
    return inner(a, trace) + 1000;
  }
  int v = inner(a + b, trace);
  if (v > 6) return v;
  trace += 1000;
  return -v;
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int t1 = 0;
  int t2 = 0;
  int r1 = outer(p.x, p.y, t1);
  int r2 = outer(p.y, p.x, t2);
  o = vec4(float(r1), float(t1), float(r2), float(t2));
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    int t1 = 0, t2 = 0;
    int r1 = outer_ref(x, y, &t1);
    int r2 = outer_ref(y, x, &t2);
    return {float(r1), float(t1), float(r2), float(t2)};
  });
}

TEST(ControlFlow, EarlyReturnFromMainInSomeLanes) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  o = vec4(1.0, float(p.x), float(p.y), 0.0);
  if ((p.x ^ p.y) % 3 == 0) return;
  o = vec4(2.0, float(p.x), float(p.y), 0.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    return {(x ^ y) % 3 == 0 ? 1.0f : 2.0f, float(x), float(y), 0.0f};
  });
}

int first_multiple_ref(int start, int m) {
  for (int i = start; i < 12; ++i)
    if (i % m == 0) return i;
  return -1;
}
int find_pair_ref(int a, int b) {
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      if (j > i) break;
      if (i * j == a + b) return i * 10 + j;
    }
  return -7;
}

// A return inside a loop (and inside a nested loop) leaves the whole function for those lanes;
// the other lanes keep iterating, and lanes that never return take the fall-back return.
TEST(ControlFlow, ReturnInsideLoopsInsideFunction) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
int first_multiple(int start, int m) {
  for (int i = start; i < 12; ++i) {
    if (i % m == 0) return i;
  }
  return -1;
}
int find_pair(int a, int b) {
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      if (j > i) break;
      if (i * j == a + b) return i * 10 + j;
    }
  }
  return -7;
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int a = first_multiple(p.y + 1, p.x + 2);
  int b = find_pair(p.x, p.y);
  o = vec4(float(a), float(b), float(a + b), 1.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    int a = first_multiple_ref(y + 1, x + 2), b = find_pair_ref(x, y);
    return {float(a), float(b), float(a + b), 1.0f};
  });
}

// ---- switch (ES 3.00) ------------------------------------------------------------------------

int switch_ref(int s) {
  int r = 0;
  switch (s) {
    case 0: r += 1; [[fallthrough]];
    case 1: r += 10; break;
    default: r += 100; [[fallthrough]];
    case 5: r += 1000; [[fallthrough]];
    case 6:
    case 8: r += 10000; break;
    case 7: r = -1;
  }
  return r;
}

TEST(ControlFlow, SwitchFallThroughBreakAndDefaultInTheMiddle) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int s = (p.x + p.y * 3) % 10;
  int r = 0;
  switch (s) {
    case 0: r += 1;
    case 1: r += 10; break;
    default: r += 100;
    case 5: r += 1000;
    case 6:
    case 8: r += 10000; break;
    case 7: r = -1;
  }
  o = vec4(float(r), float(s), 0.0, 1.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    int s = (x + y * 3) % 10;
    return {float(switch_ref(s)), float(s), 0.0f, 1.0f};
  });
}

int switch_loop_ref(int x, int y) {
  int acc = 0;
  for (int i = 0; i < 8; ++i) {
    switch ((i + x) % 4) {
      case 0: continue;
      case 1: acc += 1; break;
      case 2:
        if (y > 3) continue;
        acc += 10;
        [[fallthrough]];
      default: acc += 100; break;
    }
    acc += 1000;
    if (acc > 3000 + 1000 * (y % 3)) break;
  }
  return acc;
}

// `continue` inside a switch belongs to the enclosing loop; `break` inside it only leaves the
// switch; a `break` after the switch leaves the loop.
TEST(ControlFlow, SwitchInsideLoopWithContinueAndBreak) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int acc = 0;
  for (int i = 0; i < 8; ++i) {
    switch ((i + p.x) % 4) {
      case 0: continue;
      case 1: acc += 1; break;
      case 2:
        if (p.y > 3) continue;
        acc += 10;
      default: acc += 100; break;
    }
    acc += 1000;
    if (acc > 3000 + 1000 * (p.y % 3)) break;
  }
  o = vec4(float(acc), 0.0, 0.0, 1.0);
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba { return {float(switch_loop_ref(x, y)), 0.0f, 0.0f, 1.0f}; });
}

// ---- short circuit and ternary ---------------------------------------------------------------

TEST(ControlFlow, ShortCircuitEvaluatesRightSideOnlyWhereNeeded) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  bool b = p.x % 2 == 0;
  bool c = p.y % 3 == 0;
  int x = 0;
  int y = 0;
  int z = 0;
  if (b && (x++ > 0)) z += 1;    // x becomes 1 where b; the test is false everywhere
  if (b && (x++ > 0)) z += 2;    // now true where b (x was 1), x becomes 2 there
  if (c || (y++ > -5)) z += 10;  // y increments only where !c; the test is always true
  bool d = (b && c) || (x++ == 0);
  o = vec4(float(x), float(y), float(z), d ? 1.0 : 0.0);
}
)");
  expect_image(out, 8, 8, [](int px, int py) -> Rgba {
    bool b = px % 2 == 0, c = py % 3 == 0;
    int x = 0, y = 0, z = 0;
    if (b && (x++ > 0)) z += 1;
    if (b && (x++ > 0)) z += 2;
    if (c || (y++ > -5)) z += 10;
    bool d = (b && c) || (x++ == 0);
    return {float(x), float(y), float(z), d ? 1.0f : 0.0f};
  });
}

TEST(ControlFlow, TernaryEvaluatesOnlyTheTakenArm) {
  auto out = render300(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  bool b = (p.x + p.y) % 3 == 1;
  int t = 0;
  int f = 0;
  int u = b ? (t += 3) : (f -= 1);
  int w = p.x > 4 ? (p.y > 2 ? (t += 100) : (f += 100)) : (t++);
  o = vec4(float(t), float(f), float(u), float(w));
}
)");
  expect_image(out, 8, 8, [](int x, int y) -> Rgba {
    bool b = (x + y) % 3 == 1;
    int t = 0, f = 0;
    int u = b ? (t += 3) : (f -= 1);
    int w = x > 4 ? (y > 2 ? (t += 100) : (f += 100)) : (t++);
    return {float(t), float(f), float(u), float(w)};
  });
}

// ---- budgets ---------------------------------------------------------------------------------

struct DirectDraw {
  bool built = false;
  std::string build_log;
  interp::DrawResult result;
};

// Builds and draws a full-screen quad itself so the test sees the structured diagnostics.
DirectDraw draw_direct(const std::string& fs, const interp::Budget& budget, int threads = 1) {
  DirectDraw d;
  frontend::BuildResult b = frontend::build_program({testing::kPassthroughVS300, "test.vert"}, {fs, "test.frag"}, frontend::CompileOptions{});
  if (!b.ok()) {
    d.build_log = format_diagnostics(b.diagnostics);
    return d;
  }
  d.built = true;
  interp::Program prog(std::move(b.vertex), std::move(b.fragment));
  interp::UniformStore store(prog);
  interp::DrawCall call;
  call.uniforms = &store;
  call.attribs = {{"position", 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1}},
                  {"texcoord", 2, {0, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1, 1}}};
  call.count = 6;
  interp::Framebuffer fb(16, 16);
  interp::RenderState state;
  state.threads = threads;
  state.budget = budget;
  d.result = interp::draw(prog, call, state, fb);
  return d;
}

// 1-based line of the first occurrence of `marker` in `src`.
int line_of(const std::string& src, const std::string& marker) {
  size_t at = src.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  int line = 1;
  for (size_t k = 0; k < at && k < src.size(); ++k) line += src[k] == '\n';
  return line;
}

void expect_loop_error(const DirectDraw& d, int line) {
  ASSERT_TRUE(d.built) << d.build_log;
  EXPECT_FALSE(d.result.ok);
  ASSERT_FALSE(d.result.diagnostics.empty());
  const Diagnostic& diag = d.result.diagnostics.front();
  EXPECT_EQ(diag.severity, Severity::kError);
  EXPECT_EQ(diag.line, line) << diag.str();
  EXPECT_EQ(diag.file, "test.frag") << diag.str();
  EXPECT_NE(diag.message.find("loop"), std::string::npos) << diag.str();
}

TEST(ControlFlow, EndlessWhileTrueEndsWithErrorNamingItsLine) {
  const std::string fs = R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  o = vec4(1.0);
  while (true) {}
}
)";
  interp::Budget budget;
  budget.max_loop_iterations = 1000;
  expect_loop_error(draw_direct(fs, budget), line_of(fs, "while"));
}

// Only one pixel spins, inside an inlined function with a `for (;;)`; the error names that
// loop, with two threads as with one.
TEST(ControlFlow, EndlessLoopInOneLaneInsideFunctionNamesItsLine) {
  const std::string fs = R"(#version 300 es
precision highp float;
out vec4 o;
float spin(float x) {
  float y = x;
  for (;;) {
    y += 1.0;
    if (y < 0.0) break;
  }
  return y;
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float v = 0.0;
  if (p.x == 5 && p.y == 11) v = spin(gl_FragCoord.x);
  o = vec4(v);
}
)";
  interp::Budget budget;
  budget.max_loop_iterations = 1000;
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    expect_loop_error(draw_direct(fs, budget, threads), line_of(fs, "for (;;)"));
  }
}

// The default budget must also end an endless loop in reasonable time.
TEST(ControlFlow, EndlessLoopEndsUnderTheDefaultBudget) {
  const std::string fs = R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  int i = 0;
  do { i += 0; } while (i == 0);
  o = vec4(float(i));
}
)";
  expect_loop_error(draw_direct(fs, interp::Budget{}), line_of(fs, "do {"));
}

// A finite loop longer than the budget is reported like an endless one.
TEST(ControlFlow, FiniteLoopOverTheIterationBudgetIsAnError) {
  const std::string fs = R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  int s = 0;
  for (int i = 0; i < 4000 + int(gl_FragCoord.x); ++i) s += 1;
  o = vec4(float(s));
}
)";
  interp::Budget budget;
  budget.max_loop_iterations = 1000;
  expect_loop_error(draw_direct(fs, budget), line_of(fs, "for ("));
}

// A loop of 200000 iterations (data dependent, so it cannot be folded away) under a budget of
// 250000 completes with the exact result.
TEST(ControlFlow, HugeButFiniteLoopUnderTheBudgetCompletes) {
  const std::string fs = R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  int n = 200000 - int(gl_FragCoord.x) + int(gl_FragCoord.y);  // 199993..200015
  int s = 0;
  int x = 0;
  for (int i = 0; i < n; ++i) {
    s += 1;
    x ^= i;
  }
  o = vec4(float(s), float(x), 0.0, 1.0);
}
)";
  testing::DrawSpec spec;
  spec.width = spec.height = 8;
  spec.state.budget.max_loop_iterations = 250000;
  auto out = testing::render(fs, spec, testing::kPassthroughVS300);
  expect_image(out, 8, 8, [](int px, int py) -> Rgba {
    int n = 200000 - px + py, x = 0;
    for (int i = 0; i < n; ++i) x ^= i;
    return {float(n), float(x), 0.0f, 1.0f};
  });
}

TEST(ControlFlow, InstructionBudgetStopsALongLoopWithItsLine) {
  const std::string fs = R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  float s = 0.0;
  for (int i = 0; i < 100000; ++i) {
    s += sin(float(i));
  }
  o = vec4(s);
}
)";
  interp::Budget budget;
  budget.max_instructions = 20000;  // far below 100000 iterations of several instructions
  DirectDraw d = draw_direct(fs, budget);
  ASSERT_TRUE(d.built) << d.build_log;
  EXPECT_FALSE(d.result.ok);
  ASSERT_FALSE(d.result.diagnostics.empty());
  const Diagnostic& diag = d.result.diagnostics.front();
  int loop_line = line_of(fs, "for ("), body_line = line_of(fs, "s += sin");
  EXPECT_TRUE(diag.line == loop_line || diag.line == body_line) << diag.str();
  EXPECT_NE(diag.message.find("budget"), std::string::npos) << diag.str();
}

}  // namespace
}  // namespace fragcheck
