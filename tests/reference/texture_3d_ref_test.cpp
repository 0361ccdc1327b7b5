// 2D arrays and 3D textures of the exact sampler (reference/texture/sampler_3d.h) against
// hand-worked values of ES 3.0.6 §3.8.10-3.8.11: layer rounding and clamping, r wrap,
// trilinear-in-space filtering, the 3D mip chain and ρ with the ∂w term.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

#include "reference/texture/sampler_3d.h"

namespace fragcheck::reference {
namespace {

// Texel (i, j, k) has red = 10 + i + 2 j + 4 k (times 10), i.e. a distinct value per texel.
TextureLevel numbered(int w, int h, int d) {
  TextureLevel level{w, h, {}};
  level.depth = d;
  for (int k = 0; k < d; ++k) {
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        level.rgba8.insert(level.rgba8.end(),
                           {static_cast<uint8_t>(10 * (1 + i + 2 * j + 4 * k)), 0, 0, 255});
      }
    }
  }
  return level;
}

SamplerState state(Filter filter, Wrap wrap = Wrap::kRepeat) {
  SamplerState s;
  s.min = filter;
  // The mag filter has no mipmap variants (GL's INVALID_ENUM): its within-level part.
  s.mag = filter == Filter::kLinear || filter == Filter::kLinearMipmapLinear ||
                  filter == Filter::kLinearMipmapNearest
              ? Filter::kLinear
              : Filter::kNearest;
  s.s = s.t = s.r = wrap;
  return s;
}

double red(glm::dvec4 c) { return c.r * 255.0; }

TEST(TextureRefArray, LayerIsFloorRPlusHalfClamped) {
  EXPECT_EQ(select_array_layer(0.49, 3), 0);
  EXPECT_EQ(select_array_layer(0.5, 3), 1);
  EXPECT_EQ(select_array_layer(1.5, 3), 2);
  EXPECT_EQ(select_array_layer(-0.5, 3), 0);
  EXPECT_EQ(select_array_layer(-0.51, 3), 0);
  EXPECT_EQ(select_array_layer(-7.0, 3), 0);
  EXPECT_EQ(select_array_layer(2.6, 3), 2);
  EXPECT_EQ(select_array_layer(1e30, 3), 2);
  // 1x1 layers: red 10, 50, 90 for layers 0, 1, 2.
  const Texture2DArray array{{numbered(1, 1, 3)}};
  const SamplerState nearest = state(Filter::kNearest);
  EXPECT_NEAR(red(sample_2d_array(array, nearest, Api::kGles3, {0.5, 0.5, 1.49}, 0.0)), 50, 1e-12);
  EXPECT_NEAR(red(sample_2d_array(array, nearest, Api::kGles3, {0.5, 0.5, 1.5}, 0.0)), 90, 1e-12);
  EXPECT_NEAR(red(sample_2d_array(array, nearest, Api::kGles3, {0.5, 0.5, -4.0}, 0.0)), 10, 1e-12);
  // LINEAR filters within the layer only, never across layers.
  const Texture2DArray wide{{numbered(2, 1, 2)}};  // layer 1: red 50 | 60
  EXPECT_NEAR(red(sample_2d_array(wide, state(Filter::kLinear, Wrap::kClampToEdge), Api::kGles3,
                                  {0.5, 0.5, 0.7}, 0.0)),
              55, 1e-12);
  EXPECT_THROW(sample_2d_array(array, nearest, Api::kGles2, {0.5, 0.5, 0.0}, 0.0),
               std::invalid_argument);
  // Every level must keep the layer count.
  Texture2DArray mips{{numbered(2, 2, 2), numbered(1, 1, 1)}};
  EXPECT_FALSE(is_complete_2d_array(mips, state(Filter::kNearestMipmapNearest), Api::kGles3));
  mips.levels[1] = numbered(1, 1, 2);
  EXPECT_TRUE(is_complete_2d_array(mips, state(Filter::kNearestMipmapNearest), Api::kGles3));
}

TEST(TextureRefArray, ShadowComparePerLayer) {
  // Two 1x1 DEPTH32F layers, 0.25 and 0.75; LEQUAL with dref 0.5 passes on layer 1 only.
  TextureLevel depth{1, 1, {}, Format::kDepth32f, {0.25f, 0.75f}};
  depth.depth = 2;
  SamplerState s = state(Filter::kLinear, Wrap::kClampToEdge);
  s.compare = true;
  s.compare_func = CompareFunc::kLequal;
  const Texture2DArray array{{depth}};
  EXPECT_EQ(sample_2d_array(array, s, Api::kGles3, {0.5, 0.5, 0.0}, 0.0, 0.5),
            glm::dvec4(0, 0, 0, 1));
  EXPECT_EQ(sample_2d_array(array, s, Api::kGles3, {0.5, 0.5, 1.0}, 0.0, 0.5),
            glm::dvec4(1, 0, 0, 1));
}

TEST(TextureRef3D, RWrapModes) {
  const Texture3D texture{{numbered(2, 2, 2)}};
  // s = t = 1/4 -> (0, 0); r = 1.25 -> w = 2.5, k = ⌊2.5⌋ = 2.
  const glm::dvec3 str(0.25, 0.25, 1.25);
  EXPECT_NEAR(red(sample_3d(texture, state(Filter::kNearest, Wrap::kRepeat), Api::kGles3, str,
                            0.0)),
              10, 1e-12);  // 2 mod 2 = 0
  EXPECT_NEAR(red(sample_3d(texture, state(Filter::kNearest, Wrap::kClampToEdge), Api::kGles3,
                            str, 0.0)),
              50, 1e-12);  // clamp -> 1
  EXPECT_NEAR(red(sample_3d(texture, state(Filter::kNearest, Wrap::kMirroredRepeat), Api::kGles3,
                            str, 0.0)),
              50, 1e-12);  // (2 - 1) - mirror(2 mod 4 - 2) = 1
  // r = -0.25 -> k = -1: REPEAT 1, CLAMP 0, MIRRORED 0.
  const glm::dvec3 below(0.25, 0.25, -0.25);
  EXPECT_NEAR(red(sample_3d(texture, state(Filter::kNearest, Wrap::kRepeat), Api::kGles3, below,
                            0.0)),
              50, 1e-12);
  EXPECT_NEAR(red(sample_3d(texture, state(Filter::kNearest, Wrap::kClampToEdge), Api::kGles3,
                            below, 0.0)),
              10, 1e-12);
  EXPECT_NEAR(red(sample_3d(texture, state(Filter::kNearest, Wrap::kMirroredRepeat), Api::kGles3,
                            below, 0.0)),
              10, 1e-12);
}

TEST(TextureRef3D, TrilinearInSpace) {
  const Texture3D texture{{numbered(2, 2, 2)}};
  const SamplerState linear = state(Filter::kLinear, Wrap::kClampToEdge);
  // The centre weighs all eight texels 1/8: mean of 10 * (1..8) = 45.
  EXPECT_NEAR(red(sample_3d(texture, linear, Api::kGles3, {0.5, 0.5, 0.5}, 0.0)), 45, 1e-12);
  // At texel (0, 0) in s, t and r = 0.5 only r blends: (10 + 50) / 2.
  EXPECT_NEAR(red(sample_3d(texture, linear, Api::kGles3, {0.25, 0.25, 0.5}, 0.0)), 30, 1e-12);
  // γ = 0.25 at r = 3/8 (w - 1/2 = 0.25): 0.75 * 10 + 0.25 * 50.
  EXPECT_NEAR(red(sample_3d(texture, linear, Api::kGles3, {0.25, 0.25, 0.375}, 0.0)), 20, 1e-12);
  // REPEAT in r at r = 0: texels k = -1 -> 1 and k = 0, γ = 1/2.
  EXPECT_NEAR(red(sample_3d(texture, state(Filter::kLinear, Wrap::kRepeat), Api::kGles3,
                            {0.25, 0.25, 0.0}, 0.0)),
              30, 1e-12);
}

TEST(TextureRef3D, MipChainHalvesDepthAndLodUsesDw) {
  // 4x4x2 -> 2x2x1 -> 1x1x1; q = 2.
  Texture3D texture{{numbered(4, 4, 2), numbered(2, 2, 1), numbered(1, 1, 1)}};
  const SamplerState mip = state(Filter::kNearestMipmapNearest);
  EXPECT_TRUE(is_complete_3d(texture, mip, Api::kGles3));
  EXPECT_NEAR(red(sample_3d(texture, mip, Api::kGles3, {0.9, 0.1, 0.9}, 1.0)), 20, 1e-12);
  EXPECT_NEAR(red(sample_3d(texture, mip, Api::kGles3, {0.9, 0.9, 0.9}, 9.0)), 10, 1e-12);
  Texture3D wrong = texture;
  wrong.levels[1] = numbered(2, 2, 2);  // depth must halve too
  EXPECT_FALSE(is_complete_3d(wrong, mip, Api::kGles3));
  EXPECT_EQ(sample_3d(wrong, mip, Api::kGles3, {0.5, 0.5, 0.5}, 1.0), glm::dvec4(0, 0, 0, 1));
  // Level 0 is 4x4x2: ∂r/∂x = 1 gives ∂w = 2, λ = 1; (∂s, ∂r) = (1/4, 1/2) gives
  // (∂u, ∂w) = (1, 1), ρ = √2, λ = 1/2.
  EXPECT_DOUBLE_EQ(lambda_base_3d(texture, mip, Api::kGles3, {0, 0, 1.0}, {0, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(lambda_base_3d(texture, mip, Api::kGles3, {0.25, 0, 0.5}, {0, 0, 0}),
                   0.5);
  EXPECT_THROW(sample_3d(texture, mip, Api::kGles2, {0.5, 0.5, 0.5}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace fragcheck::reference
