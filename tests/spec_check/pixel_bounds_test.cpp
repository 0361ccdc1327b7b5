// `compare --tolerance spec` (spec_check/): the interval evaluator's bounds on shaders whose
// allowed results are known from the precision tables by hand, the verdict catching an image
// that leaves them, and the cases where bounds cannot be given saying why instead of passing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engines/evaluator_engine.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "spec_check/interval_evaluator.h"
#include "spec_check/interval_ops.h"
#include "spec_check/pixel_bounds.h"
#include "spec_check/verdict.h"

namespace fragcheck {
namespace {

namespace fs = std::filesystem;
using spec_check::PixelBounds;
using spec_check::PixelStatus;

const char* kQuadVertex = R"(attribute vec4 position;
attribute vec2 texcoord;
varying vec2 v_texcoord;
void main() {
  v_texcoord = texcoord;
  gl_Position = position;
}
)";

/// A 16x16 fullscreen quad drawn with `fragment` (and kQuadVertex); `extra` adds fields.
scene::Scene quad_scene(const std::string& fragment, const std::string& extra = "", int size = 16) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("fragcheck_spec_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(dir);
  std::ofstream(dir / "q.vert") << kQuadVertex;
  std::ofstream(dir / "q.frag") << fragment;
  std::ofstream(dir / "scene.json") << "{\"width\": " << size << ", \"height\": " << size
                                    << ", \"vertex_shader\": \"q.vert\", \"fragment_shader\": \"q.frag\", "
                                       "\"geometry\": {\"type\": \"fullscreen_quad\"}"
                                    << extra << "}";
  scene::Scene s;
  Diagnostics d;
  EXPECT_TRUE(scene::load_scene((dir / "scene.json").string(), &s, &d)) << format_diagnostics(d);
  return s;
}

PixelBounds bounds_of(const scene::Scene& s) {
  PixelBounds b;
  std::string error;
  EXPECT_TRUE(spec_check::compute_pixel_bounds(s, 1, &b, &error)) << error;
  return b;
}

engines::EngineRun interp_run(const scene::Scene& s) {
  scene::PreparedScene prepared;
  Diagnostics d;
  EXPECT_TRUE(scene::prepare_scene(s, &prepared, &d)) << format_diagnostics(d);
  engines::EngineRun r = engines::run_interpreter(s, prepared, 1, nullptr);
  EXPECT_TRUE(r.ok) << r.error;
  return r;
}

size_t pixel(const PixelBounds& b, int x, int y) { return size_t(y) * b.width + x; }

TEST(SpecBounds, AConstantColourAllowsBothNeighboursOfEachChannel) {
  // 0.5 * 255 = 127.5: ES 3.0 §2.1.6.2 allows either neighbour; 0.25 * 255 = 63.75 likewise;
  // 1 and 0 are exact.
  const PixelBounds b = bounds_of(quad_scene("void main() { gl_FragColor = vec4(0.5, 0.25, 1.0, 0.0); }\n"));
  ASSERT_EQ(b.count(PixelStatus::kBounded), size_t(16 * 16));
  const size_t p = pixel(b, 7, 9) * 4;
  EXPECT_EQ(b.lo[p + 0], 127);
  EXPECT_EQ(b.hi[p + 0], 128);
  EXPECT_EQ(b.lo[p + 1], 63);
  EXPECT_EQ(b.hi[p + 1], 64);
  EXPECT_EQ(b.lo[p + 2], 255);
  EXPECT_EQ(b.hi[p + 2], 255);
  EXPECT_EQ(b.lo[p + 3], 0);
  EXPECT_EQ(b.hi[p + 3], 0);
}

TEST(SpecBounds, TheInterpreterIsInsideAndAMovedPixelIsCaught) {
  const scene::Scene s = quad_scene(
      "precision highp float;\nvarying vec2 v_texcoord;\n"
      "void main() { gl_FragColor = vec4(v_texcoord * v_texcoord, sqrt(v_texcoord.x), 1.0); }\n",
      "", 64);
  const PixelBounds b = bounds_of(s);
  engines::EngineRun run = interp_run(s);
  spec_check::EngineVerdict v = spec_check::judge(b, run.image);
  EXPECT_EQ(v.judged, size_t(64 * 64));
  EXPECT_TRUE(v.conformant());
  // The bounds are tight at highp: the two neighbours of the exact value, widened by the
  // snapping allowance (2^-5 px times a gradient of 1/64 per pixel: under half a step of v^2),
  // except near x = 0 where sqrt's slope is steep.
  for (int y = 0; y < 64; ++y)
    for (int x = 4; x < 64; ++x)
      for (int k = 0; k < 3; ++k) EXPECT_LE(b.hi[pixel(b, x, y) * 4 + k] - b.lo[pixel(b, x, y) * 4 + k], 2) << x << "," << y;
  // One channel three steps off is outside, and reported where it is.
  ASSERT_FALSE(run.image.rgba.empty());
  const size_t p = pixel(b, 5, 11) * 4;
  run.image.rgba8.clear();
  run.image.rgba[p + 2] += 3.0f / 255.0f;
  std::vector<spec_check::PixelVerdict> map;
  v = spec_check::judge(b, run.image, &map);
  ASSERT_EQ(map.size(), size_t(64 * 64));
  EXPECT_EQ(map[pixel(b, 5, 11)], spec_check::PixelVerdict::kOutside);
  EXPECT_EQ(map[pixel(b, 6, 11)], spec_check::PixelVerdict::kInside);
  EXPECT_FALSE(v.conformant());
  EXPECT_EQ(v.outside, 1u);
  ASSERT_EQ(v.first_outside.size(), 1u);
  EXPECT_EQ(v.first_outside[0].x, 5);
  EXPECT_EQ(v.first_outside[0].y, 11);
  EXPECT_EQ(v.first_outside[0].channel, 2);
}

TEST(SpecBounds, MediumPrecisionAllowsMoreThanHigh) {
  // pow(x, 8.0) through exp2/log2: mediump's 10-bit results spread over several RGBA8 values
  // where highp's do not.
  auto widest = [](const PixelBounds& b) {
    int w = 0;
    for (size_t p = 0; p < b.status.size(); ++p)
      if (b.status[p] == PixelStatus::kBounded) w = std::max(w, b.hi[p * 4] - b.lo[p * 4]);
    return w;
  };
  const std::string body = "float;\nvarying vec2 v_texcoord;\nvoid main() {\n"
                           "  gl_FragColor = vec4(pow(v_texcoord.x * 0.5 + 0.5, 8.0) * 1.0, 0.0, 0.0, 1.0);\n}\n";
  const int high = widest(bounds_of(quad_scene("precision highp " + body, "", 64)));
  const int medium = widest(bounds_of(quad_scene("precision mediump " + body, "", 64)));
  EXPECT_GT(medium, high);
}

TEST(SpecBounds, ADerivativeMakesThePixelUnboundedAndSaysSo) {
  const PixelBounds b = bounds_of(quad_scene(
      "#extension GL_OES_standard_derivatives : enable\nprecision highp float;\nvarying vec2 v_texcoord;\n"
      "void main() { gl_FragColor = vec4(dFdx(v_texcoord.x) * 16.0, 0.0, 0.0, 1.0); }\n"));
  EXPECT_EQ(b.count(PixelStatus::kUnbounded), size_t(16 * 16));
  ASSERT_FALSE(b.reasons.empty());
  EXPECT_NE(b.reasons[0].find("dFdx"), std::string::npos) << b.reasons[0];
  EXPECT_NE(b.reasons[0].find("q.frag:4"), std::string::npos) << b.reasons[0];
}

TEST(SpecBounds, AnUncertainDiscardIsUnboundedOnlyWhereItIsUncertain) {
  // v_texcoord.x crosses 0.5 between two pixel columns, never at a pixel centre, so every
  // pixel's discard is decided. x - x is 0 in every implementation that rounds x once, but
  // the intervals do not know the two operands are one value (interval arithmetic forgets
  // correlations), so there the discard is undecided everywhere.
  const PixelBounds undecided = bounds_of(quad_scene(
      "precision highp float;\nvarying vec2 v_texcoord;\n"
      "void main() { if (v_texcoord.x - v_texcoord.x != 0.0) discard; gl_FragColor = vec4(1.0); }\n"));
  EXPECT_EQ(undecided.count(PixelStatus::kUnbounded), size_t(16 * 16));
  ASSERT_FALSE(undecided.reasons.empty());
  EXPECT_NE(undecided.reasons[0].find("discard"), std::string::npos) << undecided.reasons[0];
}

TEST(SpecBounds, UncertainBranchesJoinBothSides) {
  // At column 6's centre the condition may go either way: the colour is 0 or 1, both allowed;
  // elsewhere one branch is taken and the bound is a single value.
  const PixelBounds b = bounds_of(quad_scene(
      "precision highp float;\nvarying vec2 v_texcoord;\n"
      "void main() { float c = 0.0; if (v_texcoord.x >= 0.40625) c = 1.0; else c = 0.0;\n"
      "  gl_FragColor = vec4(c, 0.0, 0.0, 1.0); }\n"));
  EXPECT_EQ(b.count(PixelStatus::kBounded), size_t(16 * 16));
  EXPECT_EQ(b.lo[pixel(b, 6, 3) * 4], 0);
  EXPECT_EQ(b.hi[pixel(b, 6, 3) * 4], 255);
  EXPECT_EQ(b.lo[pixel(b, 2, 3) * 4], 0);
  EXPECT_EQ(b.hi[pixel(b, 2, 3) * 4], 0);
  EXPECT_EQ(b.lo[pixel(b, 12, 3) * 4], 255);
}

TEST(SpecBounds, LoopsWithCertainExitsRunAndEndlessOnesAreReported) {
  const PixelBounds counted = bounds_of(quad_scene(
      "precision highp float;\nvarying vec2 v_texcoord;\n"
      "void main() { float s = 0.0; for (int i = 0; i < 10; i++) { s += 0.0625; if (s > 0.4) break; }\n"
      "  gl_FragColor = vec4(s, 0.0, 0.0, 1.0); }\n",
      "", 4));
  EXPECT_EQ(counted.count(PixelStatus::kBounded), 16u);
  EXPECT_EQ(counted.lo[0], 111);  // 7 * 0.0625 = 0.4375, * 255 = 111.56
  EXPECT_EQ(counted.hi[0], 112);
  // Past its iteration limit the evaluator gives up and names the loop.
  const scene::Scene s = quad_scene(
      "precision highp float;\nvarying vec2 v_texcoord;\n"
      "void main() { float s = 0.0;\n  for (int i = 0; i < 10; i++) s += v_texcoord.x;\n"
      "  gl_FragColor = vec4(s, 0.0, 0.0, 1.0); }\n");
  scene::PreparedScene prepared;
  Diagnostics d;
  ASSERT_TRUE(scene::prepare_scene(s, &prepared, &d)) << format_diagnostics(d);
  spec_check::EvaluatorLimits limits;
  limits.max_loop_iterations = 5;
  spec_check::IntervalEvaluator ev(prepared.program->fragment(), {}, texture::es2_rules(), limits);
  spec_check::Unbounded why;
  EXPECT_FALSE(ev.run(&why));
  EXPECT_NE(why.why.find("did not end within 5 iterations"), std::string::npos) << why.why;
  EXPECT_EQ(why.loc.line, 4u);
}

TEST(SpecBounds, TextureLookupsAreBoundedByTheTexelsTheyMayRead) {
  // A 4x4 noise texture, nearest, no mipmaps: each pixel's bound is the hull of the texels its
  // coordinate's footprint may reach, which holds the one the interpreter read.
  const scene::Scene s = quad_scene(
      "precision highp float;\nvarying vec2 v_texcoord;\nuniform sampler2D tex;\n"
      "void main() { gl_FragColor = texture2D(tex, v_texcoord); }\n",
      ", \"samplers\": {\"tex\": {\"pattern\": {\"kind\": \"noise\", \"width\": 4, \"height\": 4}, "
      "\"min_filter\": \"nearest\", \"mag_filter\": \"nearest\", \"wrap_s\": \"clamp_to_edge\", "
      "\"wrap_t\": \"clamp_to_edge\"}}");
  const PixelBounds b = bounds_of(s);
  EXPECT_EQ(b.count(PixelStatus::kBounded), size_t(16 * 16));
  const spec_check::EngineVerdict v = spec_check::judge(b, interp_run(s).image);
  EXPECT_TRUE(v.conformant());
  EXPECT_EQ(v.judged, size_t(16 * 16));
}

TEST(IntervalOps, ComparisonsWithNaNAndOverlapsAreUndecided) {
  using spec_check::Interval;
  const ir::ScalarType ff[2] = {ir::ScalarType::kFloat, ir::ScalarType::kFloat};
  auto lt = [&](Interval a, Interval b) {
    const Interval args[2] = {a, b};
    return spec_check::eval_interval_op(ir::Op::kFLt, ir::ScalarType::kBool, spec_check::Precision::kHigh, args, ff);
  };
  EXPECT_EQ(lt(Interval::of(0, 1), Interval::of(2, 3)).lo, 1);
  EXPECT_EQ(lt(Interval::of(2, 3), Interval::of(0, 1)).hi, 0);
  const Interval either = lt(Interval::of(0, 2), Interval::of(1, 3));
  EXPECT_EQ(either.lo, 0);
  EXPECT_EQ(either.hi, 1);
  Interval maybe_nan = Interval::of(0, 1);
  maybe_nan.nan = true;
  EXPECT_EQ(lt(maybe_nan, Interval::of(2, 3)).lo, 0);  // NaN < 2 is false
  // fract across an integer reaches both ends; int() of an uncertain float is a range.
  const Interval fract_args[1] = {Interval::of(0.9, 1.1)};
  const Interval fr = spec_check::eval_interval_op(ir::Op::kFFract, ir::ScalarType::kFloat,
                                                   spec_check::Precision::kHigh, fract_args, ff);
  EXPECT_EQ(fr.lo, 0);
  EXPECT_EQ(fr.hi, 1);
  const Interval to_int = spec_check::eval_interval_op(ir::Op::kF2S, ir::ScalarType::kInt,
                                                       spec_check::Precision::kHigh, fract_args, ff);
  EXPECT_EQ(to_int.lo, 0);
  EXPECT_EQ(to_int.hi, 1);
  // Single integers are exact, wrapping as the interpreter does.
  const ir::ScalarType ii[2] = {ir::ScalarType::kInt, ir::ScalarType::kInt};
  const Interval add_args[2] = {Interval::point(2147483647.0), Interval::point(1)};
  EXPECT_EQ(spec_check::eval_interval_op(ir::Op::kIAdd, ir::ScalarType::kInt, spec_check::Precision::kHigh,
                                         add_args, ii)
                .lo,
            -2147483648.0);
}

}  // namespace
}  // namespace fragcheck
