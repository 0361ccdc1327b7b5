// The float -> UNORM8 conversion, as measured on Mesa (MESA-NOTES C.5, SPEC-NOTES D):
// byte = round_half_to_even(fl32(clamp(v, 0, 1) * 255)), NaN -> 0. The reference below rounds
// with integer arithmetic on the exactly computed product, independently of the engine.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "interp/framebuffer.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

int reference_unorm8(float v) {
  if (std::isnan(v)) return 0;
  float c = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
  // The product of a binary32 and 255 is exact in double (24 + 8 bits); rounding that to
  // binary32 once is fl32(c * 255).
  float p = float(double(c) * 255.0);
  double f = std::floor(double(p)), frac = double(p) - f;
  int k = int(f);
  if (frac > 0.5) return k + 1;
  if (frac < 0.5) return k;
  return k % 2 == 0 ? k : k + 1;  // tie: to even
}

TEST(Framebuffer, Unorm8AtEveryHalfBoundaryWithNeighbouringFloats) {
  int checked = 0, product_ties = 0, inexact_ties = 0;
  for (int k = 0; k < 255; ++k) {
    float center = float((k + 0.5) / 255.0);
    float lo = center, hi = center;
    for (int i = 0; i < 6; ++i) {  // 6 floats either side of the nearest float to (k + 0.5)/255
      lo = std::nextafter(lo, 0.0f);
      hi = std::nextafter(hi, 1.0f);
    }
    for (float v = lo; v <= hi; v = std::nextafter(v, 1.0f)) {
      int want = reference_unorm8(v);
      ASSERT_TRUE(want == k || want == k + 1) << v;
      EXPECT_EQ(int(interp::to_unorm8(v)), want) << "v = " << v << " (bits 0x" << std::hex << std::bit_cast<uint32_t>(v)
                                                 << std::dec << "), k = " << k;
      float p = v * 255.0f;
      if (p == float(k) + 0.5f) {
        ++product_ties;
        if (double(v) * 255.0 != double(k) + 0.5) ++inexact_ties;  // tie only after rounding the product
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 255 * 12);
  // The sweep must reach the cases that tell this rule from rounding the exact product.
  EXPECT_GT(product_ties, 100);
  EXPECT_GT(inexact_ties, 100);
}

// Ties go to even: fl32(v * 255) = k + 0.5 gives k for even k and k + 1 for odd k.
TEST(Framebuffer, Unorm8TiesRoundToEven) {
  int seen_even = 0, seen_odd = 0;
  for (int k = 0; k < 255; ++k) {
    float center = float((k + 0.5) / 255.0);
    for (float v = std::nextafter(center, 0.0f); v <= std::nextafter(center, 1.0f); v = std::nextafter(v, 1.0f)) {
      if (v * 255.0f != float(k) + 0.5f) continue;
      EXPECT_EQ(int(interp::to_unorm8(v)), k % 2 == 0 ? k : k + 1) << "k = " << k;
      (k % 2 == 0 ? seen_even : seen_odd)++;
    }
  }
  EXPECT_GT(seen_even, 50);
  EXPECT_GT(seen_odd, 50);
  EXPECT_EQ(interp::to_unorm8(0.5f), 128);  // 127.5 -> 128 (even)
}

TEST(Framebuffer, Unorm8ClampsAndMapsNanToZero) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(interp::to_unorm8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(interp::to_unorm8(-std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(interp::to_unorm8(std::bit_cast<float>(0x7fa00000u)), 0);  // signalling NaN
  EXPECT_EQ(interp::to_unorm8(-0.0f), 0);
  EXPECT_EQ(interp::to_unorm8(-1e-30f), 0);
  EXPECT_EQ(interp::to_unorm8(-0.5f), 0);
  EXPECT_EQ(interp::to_unorm8(-inf), 0);
  EXPECT_EQ(interp::to_unorm8(std::numeric_limits<float>::denorm_min()), 0);
  EXPECT_EQ(interp::to_unorm8(0.0f), 0);
  EXPECT_EQ(interp::to_unorm8(1.0f), 255);
  EXPECT_EQ(interp::to_unorm8(std::nextafter(1.0f, 0.0f)), 255);  // 254.99998 -> 255
  EXPECT_EQ(interp::to_unorm8(std::nextafter(1.0f, 2.0f)), 255);
  EXPECT_EQ(interp::to_unorm8(1.5f), 255);
  EXPECT_EQ(interp::to_unorm8(1e30f), 255);
  EXPECT_EQ(interp::to_unorm8(inf), 255);
  for (int k = 0; k <= 255; ++k) EXPECT_EQ(interp::to_unorm8(float(k) / 255.0f), k) << k;  // k/255 round-trips
}

// A strided sweep over every binary32 in [0, 1].
TEST(Framebuffer, Unorm8MatchesTheRuleAcrossTheUnitInterval) {
  const uint32_t one = std::bit_cast<uint32_t>(1.0f);
  int mismatches = 0;
  for (uint32_t bits = 0; bits <= one; bits += 977) {
    float v = std::bit_cast<float>(bits);
    if (int(interp::to_unorm8(v)) != reference_unorm8(v) && mismatches++ < 8)
      ADD_FAILURE() << "v = " << v << ": got " << int(interp::to_unorm8(v)) << ", want " << reference_unorm8(v);
  }
  EXPECT_EQ(mismatches, 0);
}

// The Framebuffer's RGBA8 views use the rule per channel and keep row 0 at the bottom.
TEST(Framebuffer, Rgba8ViewsConvertEveryChannelRowZeroAtTheBottom) {
  auto out = testing::render(R"(precision highp float;
void main() {
  gl_FragColor = gl_FragCoord.y < 1.0 ? vec4(0.5, -3.0, 2.0, 0.25) : vec4(128.5 / 255.0, 0.0, 1.0, 0.0);
}
)",
                             testing::DrawSpec{});
  ASSERT_TRUE(out.ok) << out.log;
  EXPECT_EQ(out.fb.pixel(3, 0)[1], -3.0f) << "the float buffer stays unclamped";
  auto bottom = out.fb.rgba8(3, 0);
  EXPECT_EQ(bottom[0], 128);
  EXPECT_EQ(bottom[1], 0);
  EXPECT_EQ(bottom[2], 255);
  EXPECT_EQ(bottom[3], 64);  // 63.75 -> 64
  std::vector<uint8_t> all = out.fb.to_rgba8();
  ASSERT_EQ(all.size(), size_t(8 * 8 * 4));
  EXPECT_EQ(all[(0 * 8 + 3) * 4 + 0], 128);
  EXPECT_EQ(all[(5 * 8 + 3) * 4 + 0], reference_unorm8(float(128.5 / 255.0)));
  EXPECT_EQ(all[(5 * 8 + 3) * 4 + 2], 255);
}

TEST(Framebuffer, ClearDepthClampsToTheUnitRange) {
  interp::Framebuffer fb(4, 4);
  EXPECT_EQ(fb.depth[5], 1.0f);
  fb.clear_depth(-2.0f);
  EXPECT_EQ(fb.depth[5], 0.0f);
  fb.clear_depth(0.25f);
  EXPECT_EQ(fb.depth[5], 0.25f);
  fb.clear_depth(7.0f);
  EXPECT_EQ(fb.depth[15], 1.0f);
}

}  // namespace
}  // namespace fragcheck
