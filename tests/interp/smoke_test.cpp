// End-to-end smoke test of the support helper: a constant colour fills the target.
#include <gtest/gtest.h>

#include "tests/support/render.h"

namespace fragcheck {
namespace {

TEST(Smoke, ConstantColourFillsTarget) {
  auto out = testing::render("precision mediump float; void main() { gl_FragColor = vec4(0.25, 0.5, 0.75, 1.0); }");
  ASSERT_TRUE(out.ok) << out.log;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      auto p = testing::pixel(out, x, y);
      EXPECT_EQ(p[0], 0.25f);
      EXPECT_EQ(p[1], 0.5f);
      EXPECT_EQ(p[2], 0.75f);
      EXPECT_EQ(p[3], 1.0f);
    }
  EXPECT_EQ(out.fb.rgba8(3, 3)[2], 191);  // round(0.75 * 255) = 191.25 -> 191
}

}  // namespace
}  // namespace fragcheck
