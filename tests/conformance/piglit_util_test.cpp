// Tests for the piglit-util reproductions (texel images, matrices, C casts); engine-free.
#include "conformance/piglit/util.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>

namespace fragcheck::conformance::piglit {
namespace {

std::array<uint8_t, 4> texel(const std::vector<uint8_t>& img, int w, int x, int y) {
  const size_t k = (static_cast<size_t>(y) * w + x) * 4;
  return {img[k], img[k + 1], img[k + 2], img[k + 3]};
}

TEST(PiglitUtil, RgbwQuadrantsBottomRowFirst) {
  const auto img = rgbw_image(4, 4);
  EXPECT_EQ(texel(img, 4, 0, 0), (std::array<uint8_t, 4>{255, 0, 0, 255}));  // bottom-left red
  EXPECT_EQ(texel(img, 4, 3, 0), (std::array<uint8_t, 4>{0, 255, 0, 255}));  // bottom-right green
  EXPECT_EQ(texel(img, 4, 0, 3), (std::array<uint8_t, 4>{0, 0, 255, 255}));  // top-left blue
  EXPECT_EQ(texel(img, 4, 3, 3), (std::array<uint8_t, 4>{255, 255, 255, 255}));  // top-right white
}

TEST(PiglitUtil, RgbwOddSizeSplitsAtIntegerHalf) {
  const auto img = rgbw_image(3, 3);  // 3/2 = 1: the left part is one texel wide
  EXPECT_EQ(texel(img, 3, 0, 0)[0], 255);
  EXPECT_EQ(texel(img, 3, 1, 0)[1], 255);  // x = 1 is already right (green)
  EXPECT_EQ(texel(img, 3, 0, 1)[2], 255);  // y = 1 is already top (blue)
  const auto red_only = rgbw_image(2, 2, false, false);
  EXPECT_EQ(texel(red_only, 2, 1, 1), (std::array<uint8_t, 4>{255, 0, 0, 255}));
}

TEST(PiglitUtil, CheckerboardTiles) {
  const std::array<uint8_t, 4> a{1, 2, 3, 4}, b{9, 9, 9, 9};
  const auto img = checkerboard_image(4, 4, a, b);
  EXPECT_EQ(texel(img, 4, 0, 0), a);  // bottom-left and top-right: colour 1
  EXPECT_EQ(texel(img, 4, 3, 3), a);
  EXPECT_EQ(texel(img, 4, 3, 0), b);  // bottom-right and top-left: colour 2
  EXPECT_EQ(texel(img, 4, 0, 3), b);
  const auto odd = checkerboard_image(5, 2, a, b);  // tile width 2: a third column of tiles
  EXPECT_EQ(texel(odd, 5, 4, 0), a);
  EXPECT_TRUE(checkerboard_image(1, 4, a, b).empty());
}

TEST(PiglitUtil, OrthoMatrixMapsWindowToNdc) {
  const Mat4 m = ortho_matrix(0, 250, 0, 250, -1, 1);
  auto apply = [&](float x, float y) {
    return std::array<float, 2>{m[0] * x + m[4] * y + m[12], m[1] * x + m[5] * y + m[13]};
  };
  EXPECT_EQ(apply(0, 0), (std::array<float, 2>{-1, -1}));
  EXPECT_EQ(apply(250, 250), (std::array<float, 2>{1, 1}));
  EXPECT_EQ(m[10], -1.0f);
  EXPECT_EQ(m[14], 0.0f);
  const Mat4 p = multiply(m, identity4());
  EXPECT_EQ(p, m);
  const Mat4 inv = inverse(m);
  const Mat4 id = multiply(m, inv);
  for (int k = 0; k < 16; ++k) EXPECT_NEAR(id[k], identity4()[k], 1e-6);
  EXPECT_EQ(transpose(m)[3], m[12]);
}

TEST(PiglitUtil, CCasts) {
  EXPECT_EQ(c_ubyte_cast(0.5f * 255), 127);  // truncation: 127.5 -> 127
  EXPECT_EQ(c_ubyte_cast(255.0), 255);
  EXPECT_EQ(c_ubyte_cast(256.0), 0);   // low byte of 256
  EXPECT_EQ(c_ubyte_cast(-1.0), 255);  // low byte of -1
  EXPECT_EQ(c_ubyte_cast(NAN), 0);
  EXPECT_EQ(c_int_cast(12.9f), 12);
  EXPECT_EQ(c_int_cast(-0.5f), 0);
  EXPECT_EQ(c_int_cast(3e9f), INT32_MIN);
}

}  // namespace
}  // namespace fragcheck::conformance::piglit
