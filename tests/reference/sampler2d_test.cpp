// The exact sampler against values worked out by hand from the ES 2.0 equations (§3.7.6-3.7.8,
// §3.8.2): texel centres, points between texels, every wrap mode on negative and large
// coordinates, the magnification threshold and incomplete textures.
#include "reference/texture/sampler2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace fragcheck::reference {
namespace {

// Texel (i, j) gets red = 10 + 15 * (j * width + i) (up to 16 texels), so every texel is
// distinct and its index can be read back; green and blue vary differently, alpha is constant.
TextureLevel numbered_level(int width, int height) {
  TextureLevel level{width, height, {}};
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const int k = j * width + i;
      level.rgba8.push_back(static_cast<uint8_t>(10 + 15 * k));
      level.rgba8.push_back(static_cast<uint8_t>(255 - 7 * k));
      level.rgba8.push_back(static_cast<uint8_t>(3 * k));
      level.rgba8.push_back(200);
    }
  }
  return level;
}

Texture2D numbered(int width, int height) { return Texture2D{{numbered_level(width, height)}}; }

glm::dvec4 expected_texel(const Texture2D& texture, int i, int j) {
  const TextureLevel& level = texture.levels[0];
  const std::size_t offset = (static_cast<std::size_t>(j) * level.width + i) * 4;
  return glm::dvec4(level.rgba8[offset], level.rgba8[offset + 1], level.rgba8[offset + 2],
                    level.rgba8[offset + 3]) /
         255.0;
}

SamplerParams params(Filter filter, Wrap wrap) { return SamplerParams{filter, filter, wrap, wrap}; }

void expect_near(glm::dvec4 actual, glm::dvec4 expected, double tolerance = 1e-15) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "channel " << c;
}

// Texel index along s of a nearest lookup into a 4x1 numbered texture.
int nearest_index_4x1(double s, Wrap wrap) {
  const glm::dvec4 texel =
      sample_level0(numbered(4, 1), params(Filter::kNearest, wrap), glm::dvec2(s, 0.5));
  const double k = (texel.r * 255.0 - 10.0) / 15.0;
  EXPECT_NEAR(k, std::round(k), 1e-9) << "s = " << s;
  return static_cast<int>(std::round(k));
}

TEST(Sampler2dTest, TexelsConvertAsKOver255Exactly) {
  const std::vector<uint8_t> values{0, 1, 127, 128, 254, 255, 51, 204};
  const Texture2D texture{{TextureLevel{2, 1, values}}};
  const glm::dvec4 left =
      sample_level0(texture, params(Filter::kNearest, Wrap::kClampToEdge), glm::dvec2(0.25, 0.5));
  const glm::dvec4 right =
      sample_level0(texture, params(Filter::kNearest, Wrap::kClampToEdge), glm::dvec2(0.75, 0.5));
  EXPECT_EQ(left, glm::dvec4(0.0, 1.0 / 255.0, 127.0 / 255.0, 128.0 / 255.0));
  EXPECT_EQ(right, glm::dvec4(254.0 / 255.0, 1.0, 0.2, 0.8));  // 51/255 and 204/255 are exact
}

TEST(Sampler2dTest, NearestAndLinearReturnTheTexelAtItsCentre) {
  for (const auto& [width, height] : {std::pair{2, 2}, std::pair{4, 4}, std::pair{4, 2}}) {
    const Texture2D texture = numbered(width, height);
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) {
        const glm::dvec2 centre((i + 0.5) / width, (j + 0.5) / height);
        for (Filter filter : {Filter::kNearest, Filter::kLinear}) {
          for (Wrap wrap : {Wrap::kRepeat, Wrap::kClampToEdge, Wrap::kMirroredRepeat}) {
            EXPECT_EQ(sample_level0(texture, params(filter, wrap), centre),
                      expected_texel(texture, i, j))
                << width << "x" << height << " texel " << i << "," << j;
          }
        }
      }
    }
  }
}

TEST(Sampler2dTest, RowZeroIsNearTZero) {
  const Texture2D texture = numbered(1, 2);
  const SamplerParams nearest = params(Filter::kNearest, Wrap::kClampToEdge);
  EXPECT_EQ(sample_level0(texture, nearest, glm::dvec2(0.5, 0.1)), expected_texel(texture, 0, 0));
  EXPECT_EQ(sample_level0(texture, nearest, glm::dvec2(0.5, 0.9)), expected_texel(texture, 0, 1));
}

TEST(Sampler2dTest, NearestTakesTheFloorAtTexelBoundaries) {
  const Texture2D texture = numbered(2, 2);
  const SamplerParams clamp = params(Filter::kNearest, Wrap::kClampToEdge);
  // u = 1 exactly: ⌊u⌋ = 1, the upper texel.
  EXPECT_EQ(sample_level0(texture, clamp, glm::dvec2(0.5, 0.25)), expected_texel(texture, 1, 0));
  // s = 1: texel w - 1 under CLAMP_TO_EDGE (eq. 3.14), texel 0 under REPEAT (frac(1) = 0).
  EXPECT_EQ(sample_level0(texture, clamp, glm::dvec2(1.0, 1.0)), expected_texel(texture, 1, 1));
  EXPECT_EQ(sample_level0(texture, params(Filter::kNearest, Wrap::kRepeat), glm::dvec2(1.0, 1.0)),
            expected_texel(texture, 0, 0));
}

TEST(Sampler2dTest, LinearWeightsBetweenTexels) {
  const Texture2D texture = numbered(2, 2);
  const SamplerParams clamp = params(Filter::kLinear, Wrap::kClampToEdge);
  // The centre of a 2x2 texture: α = β = 1/2, the plain average.
  const glm::dvec4 average = (expected_texel(texture, 0, 0) + expected_texel(texture, 1, 0) +
                              expected_texel(texture, 0, 1) + expected_texel(texture, 1, 1)) /
                             4.0;
  expect_near(sample_level0(texture, clamp, glm::dvec2(0.5, 0.5)), average);

  // s = 0.3 on four texels: u = 1.2, i0 = ⌊0.7⌋ = 0, α = 0.7; t at a row centre: β = 0.
  const Texture2D wide = numbered(4, 4);
  expect_near(sample_level0(wide, clamp, glm::dvec2(0.3, 0.625)),
              0.3 * expected_texel(wide, 0, 2) + 0.7 * expected_texel(wide, 1, 2));
  // Both directions: s = 0.6 (u = 2.4, i0 = 1, α = 0.9), t = 0.2 (v = 0.8, j0 = 0, β = 0.3).
  expect_near(sample_level0(wide, clamp, glm::dvec2(0.6, 0.2)),
              0.1 * 0.7 * expected_texel(wide, 1, 0) + 0.9 * 0.7 * expected_texel(wide, 2, 0) +
                  0.1 * 0.3 * expected_texel(wide, 1, 1) + 0.9 * 0.3 * expected_texel(wide, 2, 1));
}

TEST(Sampler2dTest, RepeatWrapsTheTexelIndexIncludingNegativeCoordinates) {
  EXPECT_EQ(nearest_index_4x1(-0.125, Wrap::kRepeat), 3);  // u = -0.5: ⌊u⌋ = -1 ≡ 3
  EXPECT_EQ(nearest_index_4x1(-0.375, Wrap::kRepeat), 2);
  EXPECT_EQ(nearest_index_4x1(-1.875, Wrap::kRepeat), 0);  // u = -7.5: -8 ≡ 0
  EXPECT_EQ(nearest_index_4x1(2.375, Wrap::kRepeat), 1);   // u = 9.5: 9 ≡ 1
  EXPECT_EQ(nearest_index_4x1(-1e9 + 0.125, Wrap::kRepeat), 0);
  EXPECT_EQ(nearest_index_4x1(1e300, Wrap::kRepeat), 0);  // huge but finite: no int overflow

  // Linear at s = 0 blends the last and the first texel half and half.
  const Texture2D texture = numbered(4, 1);
  const SamplerParams repeat = params(Filter::kLinear, Wrap::kRepeat);
  expect_near(sample_level0(texture, repeat, glm::dvec2(0.0, 0.5)),
              0.5 * expected_texel(texture, 3, 0) + 0.5 * expected_texel(texture, 0, 0));
  expect_near(sample_level0(texture, repeat, glm::dvec2(-1.0, 0.5)),
              0.5 * expected_texel(texture, 3, 0) + 0.5 * expected_texel(texture, 0, 0));
  // s = -0.0625: u = -0.25, i0 = -1 ≡ 3, α = 0.25.
  expect_near(sample_level0(texture, repeat, glm::dvec2(-0.0625, 0.5)),
              0.75 * expected_texel(texture, 3, 0) + 0.25 * expected_texel(texture, 0, 0));
}

TEST(Sampler2dTest, ClampToEdgeNeverLeavesTheTexture) {
  EXPECT_EQ(nearest_index_4x1(-5.0, Wrap::kClampToEdge), 0);
  EXPECT_EQ(nearest_index_4x1(-0.001, Wrap::kClampToEdge), 0);
  EXPECT_EQ(nearest_index_4x1(1.001, Wrap::kClampToEdge), 3);
  EXPECT_EQ(nearest_index_4x1(7.0, Wrap::kClampToEdge), 3);

  const Texture2D texture = numbered(4, 1);
  const SamplerParams clamp = params(Filter::kLinear, Wrap::kClampToEdge);
  // Within half a texel of the edge (and beyond) only the edge texel contributes.
  EXPECT_EQ(sample_level0(texture, clamp, glm::dvec2(0.0, 0.5)), expected_texel(texture, 0, 0));
  EXPECT_EQ(sample_level0(texture, clamp, glm::dvec2(-3.0, 0.5)), expected_texel(texture, 0, 0));
  EXPECT_EQ(sample_level0(texture, clamp, glm::dvec2(1.0, 0.5)), expected_texel(texture, 3, 0));
  EXPECT_EQ(sample_level0(texture, clamp, glm::dvec2(9.0, 9.0)), expected_texel(texture, 3, 0));
}

TEST(Sampler2dTest, MirroredRepeatRunsForwardThenBackward) {
  // Texel centres over five periods: 0 1 2 3 3 2 1 0 | 0 1 2 3 3 2 1 0 ...; the mirror axis
  // is s = 0, so s in [-1, 0) reads 3 2 1 0 going left to right.
  for (int k = -16; k < 24; ++k) {
    const int m = ((k % 8) + 8) % 8;
    const int expected = m < 4 ? m : 7 - m;
    EXPECT_EQ(nearest_index_4x1((k + 0.5) / 4.0, Wrap::kMirroredRepeat), expected) << "k = " << k;
  }
  // At a texel boundary inside an odd period ES2's mirror(s) decides: s = 1.25 mirrors to
  // 0.75, u = 3, texel 3 (ES3's integer form would pick texel 2 there).
  EXPECT_EQ(nearest_index_4x1(1.25, Wrap::kMirroredRepeat), 3);
  EXPECT_EQ(nearest_index_4x1(1.0, Wrap::kMirroredRepeat), 3);
  EXPECT_EQ(nearest_index_4x1(2.0, Wrap::kMirroredRepeat), 0);

  const Texture2D texture = numbered(4, 1);
  const SamplerParams mirrored = params(Filter::kLinear, Wrap::kMirroredRepeat);
  // Around the mirror axes the edge texel meets itself.
  EXPECT_EQ(sample_level0(texture, mirrored, glm::dvec2(1.0, 0.5)), expected_texel(texture, 3, 0));
  EXPECT_EQ(sample_level0(texture, mirrored, glm::dvec2(0.0, 0.5)), expected_texel(texture, 0, 0));
  expect_near(sample_level0(texture, mirrored, glm::dvec2(-0.0625, 0.5)),
              expected_texel(texture, 0, 0));
  // s = 1.3 mirrors to 0.7: u = 2.8, i0 = 2, α = 0.3.
  expect_near(sample_level0(texture, mirrored, glm::dvec2(1.3, 0.5)),
              0.7 * expected_texel(texture, 2, 0) + 0.3 * expected_texel(texture, 3, 0));
  // s = -0.3 mirrors to 0.3: u = 1.2, i0 = 0, α = 0.7.
  expect_near(sample_level0(texture, mirrored, glm::dvec2(-0.3, 0.5)),
              0.3 * expected_texel(texture, 0, 0) + 0.7 * expected_texel(texture, 1, 0));
}

TEST(Sampler2dTest, WrapModesApplyPerAxis) {
  const Texture2D texture = numbered(4, 4);
  const SamplerParams mixed{Filter::kNearest, Filter::kNearest, Wrap::kRepeat, Wrap::kClampToEdge};
  EXPECT_EQ(sample_level0(texture, mixed, glm::dvec2(-0.125, -0.125)),
            expected_texel(texture, 3, 0));
  EXPECT_EQ(sample_level0(texture, mixed, glm::dvec2(1.125, 1.125)), expected_texel(texture, 0, 3));
}

TEST(Sampler2dTest, MagnificationThresholdFollowsEs2) {
  Texture2D chain = numbered(2, 2);
  chain.levels.push_back(numbered_level(1, 1));
  const glm::dvec2 between(0.5, 0.25);  // halfway between texels (0,0) and (1,0)
  const glm::dvec4 blended = 0.5 * expected_texel(chain, 0, 0) + 0.5 * expected_texel(chain, 1, 0);
  const glm::dvec4 upper = expected_texel(chain, 1, 0);

  // MAG = LINEAR with MIN = NEAREST_MIPMAP_*: c = 0.5.
  SamplerParams p{Filter::kNearestMipmapNearest, Filter::kLinear, Wrap::kRepeat, Wrap::kRepeat};
  expect_near(sample_level0(chain, p, between, 0.0), blended);
  expect_near(sample_level0(chain, p, between, 0.5), blended);
  EXPECT_EQ(sample_level0(chain, p, between, 0.7), upper);
  p.min = Filter::kNearestMipmapLinear;
  expect_near(sample_level0(chain, p, between, 0.3), blended);
  // Otherwise c = 0.
  p.min = Filter::kNearest;
  EXPECT_EQ(sample_level0(chain, p, between, 0.3), upper);
  expect_near(sample_level0(chain, p, between, 0.0), blended);
  p = SamplerParams{Filter::kLinearMipmapLinear, Filter::kNearest, Wrap::kRepeat, Wrap::kRepeat};
  EXPECT_EQ(sample_level0(chain, p, between, 0.0), upper);
  expect_near(sample_level0(chain, p, between, 0.1), blended);
}

TEST(Sampler2dTest, IncompleteTexturesSampleOpaqueBlack) {
  const glm::dvec4 black(0.0, 0.0, 0.0, 1.0);
  const glm::dvec2 uv(0.3, 0.6);
  const SamplerParams linear_repeat = params(Filter::kLinear, Wrap::kRepeat);
  EXPECT_EQ(sample_level0(Texture2D{}, linear_repeat, uv), black);
  EXPECT_EQ(sample_level0(Texture2D{{TextureLevel{0, 4, {}}}}, linear_repeat, uv), black);

  // NPOT: only CLAMP_TO_EDGE with a non-mipmap min filter samples.
  const Texture2D npot = numbered(3, 3);
  EXPECT_EQ(sample_level0(npot, linear_repeat, uv), black);
  EXPECT_EQ(sample_level0(npot, params(Filter::kNearest, Wrap::kMirroredRepeat), uv), black);
  SamplerParams clamp = params(Filter::kNearest, Wrap::kClampToEdge);
  EXPECT_EQ(sample_level0(npot, clamp, glm::dvec2(0.5, 0.5)), expected_texel(npot, 1, 1));
  clamp.min = Filter::kNearestMipmapNearest;
  EXPECT_EQ(sample_level0(npot, clamp, glm::dvec2(0.5, 0.5)), black);

  // A mipmapped min filter needs the whole chain, whatever the lod.
  SamplerParams mipmapped = params(Filter::kNearest, Wrap::kRepeat);
  mipmapped.min = Filter::kLinearMipmapLinear;
  Texture2D chain = numbered(4, 2);
  EXPECT_EQ(sample_level0(chain, mipmapped, uv), black);
  chain.levels.push_back(numbered_level(2, 1));
  EXPECT_EQ(sample_level0(chain, mipmapped, uv), black);
  chain.levels.push_back(numbered_level(1, 1));
  EXPECT_EQ(sample_level0(chain, mipmapped, glm::dvec2(0.125, 0.25)), expected_texel(chain, 0, 0));
  chain.levels[1] = numbered_level(2, 2);  // breaks the halving sequence
  EXPECT_EQ(sample_level0(chain, mipmapped, uv), black);
}

TEST(Sampler2dTest, RejectsMalformedInput) {
  Texture2D short_texels = numbered(2, 2);
  short_texels.levels[0].rgba8.pop_back();
  EXPECT_THROW(sample_level0(short_texels, SamplerParams{}, glm::dvec2(0.5)),
               std::invalid_argument);
  SamplerParams mipmapped_mag;
  mipmapped_mag.mag = Filter::kLinearMipmapLinear;
  EXPECT_THROW(sample_level0(numbered(2, 2), mipmapped_mag, glm::dvec2(0.5)),
               std::invalid_argument);
  // Non-finite coordinates are undefined in GL and come back as NaN.
  const glm::dvec4 nan_result =
      sample_level0(numbered(2, 2), SamplerParams{}, glm::dvec2(std::nan(""), 0.5));
  EXPECT_TRUE(std::isnan(nan_result.r));
}

}  // namespace
}  // namespace fragcheck::reference
