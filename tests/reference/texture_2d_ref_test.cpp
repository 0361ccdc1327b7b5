// The exact mipmapped 2D sampler (reference/texture/sampler.h) against values worked out by
// hand from ES 2.0.25 §3.7.6-3.7.10, §3.8.2 and ES 3.0.6 §3.8.10-3.8.16: level choice per
// filter, trilinear blending, the ES2 c = 0.5 threshold, LOD clamps and base/max level, LOD
// from derivatives, completeness per API, the ES2/ES3 MIRRORED_REPEAT difference, every
// texel format (sRGB included) and every shadow comparison function.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "reference/texture/sampler.h"

namespace fragcheck::reference {
namespace {

constexpr double kEps = 1e-12;

TextureLevel constant_level(int width, int height, uint8_t red) {
  TextureLevel level{width, height, {}};
  for (int n = 0; n < width * height; ++n) {
    level.rgba8.insert(level.rgba8.end(), {red, 7, 9, 255});
  }
  return level;
}

// 8x8 with levels 8, 4, 2, 1; level L is constant with red = L * 40 (so λ maps to a red value).
Texture2D mip_pyramid() {
  Texture2D texture;
  for (int size = 8, level = 0; size >= 1; size /= 2, ++level) {
    texture.levels.push_back(constant_level(size, size, static_cast<uint8_t>(level * 40)));
  }
  return texture;
}

SamplerState sampler(Filter min, Filter mag = Filter::kLinear, Wrap wrap = Wrap::kRepeat) {
  SamplerState state;
  state.min = min;
  state.mag = mag;
  state.s = state.t = state.r = wrap;
  return state;
}

double red_at(const SamplerState& state, Api api, double lambda) {
  return sample_2d(mip_pyramid(), state, api, glm::dvec2(0.3, 0.6), lambda).r * 255.0;
}

TEST(TextureRef2D, MipmapNearestPicksCeilLambdaPlusHalfMinusOne) {
  for (Filter min : {Filter::kNearestMipmapNearest, Filter::kLinearMipmapNearest}) {
    const SamplerState state = sampler(min);
    // q = 3. d = 0 for λ <= 1/2; ⌈λ + 1/2⌉ - 1 up to q + 1/2; q beyond (ES3 §3.8.10.4).
    EXPECT_NEAR(red_at(state, Api::kGles3, 0.4), 0.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles3, 0.5), 0.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles3, 0.6), 40.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles3, 1.5), 40.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles3, 1.51), 80.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles3, 2.5), 80.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles3, 3.4), 120.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles3, 50.0), 120.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles2, 1.51), 80.0, kEps);
  }
}

TEST(TextureRef2D, MipmapLinearBlendsFloorAndNextLevelByFracLambda) {
  for (Filter min : {Filter::kNearestMipmapLinear, Filter::kLinearMipmapLinear}) {
    const SamplerState state = sampler(min);
    EXPECT_NEAR(red_at(state, Api::kGles3, 1.25), 0.75 * 40 + 0.25 * 80, 1e-9);
    EXPECT_NEAR(red_at(state, Api::kGles3, 0.5), 20.0, 1e-9);
    EXPECT_NEAR(red_at(state, Api::kGles3, 2.0), 80.0, 1e-9);
    EXPECT_NEAR(red_at(state, Api::kGles3, 2.9), 0.1 * 80 + 0.9 * 120, 1e-9);
    // λ >= q reads level q alone (eq. 3.18).
    EXPECT_NEAR(red_at(state, Api::kGles3, 3.0), 120.0, kEps);
    EXPECT_NEAR(red_at(state, Api::kGles3, 7.7), 120.0, kEps);
  }
  const LevelSelection s = select_levels(sampler(Filter::kLinearMipmapLinear), Api::kGles3, 0, 3,
                                         1.25);
  EXPECT_FALSE(s.magnified);
  EXPECT_EQ(s.d1, 1);
  EXPECT_EQ(s.d2, 2);
  EXPECT_DOUBLE_EQ(s.blend, 0.25);
}

TEST(TextureRef2D, TrilinearIsTwoBilinearLookupsBlended) {
  // Level 0 (2x2): red 0, 200 / 100, 40; level 1 (1x1): red 250. At s = t = 1/2 the bilinear
  // of level 0 is the average 85; λ = 0.25 blends 0.75 * 85 + 0.25 * 250 = 126.25.
  Texture2D texture;
  texture.levels.push_back(TextureLevel{2, 2, {0, 0, 0, 255, 200, 0, 0, 255, 100, 0, 0, 255,
                                               40, 0, 0, 255}});
  texture.levels.push_back(constant_level(1, 1, 250));
  const glm::dvec4 c = sample_2d(texture, sampler(Filter::kLinearMipmapLinear), Api::kGles3,
                                 glm::dvec2(0.5, 0.5), 0.25);
  EXPECT_NEAR(c.r * 255.0, 126.25, 1e-9);
  // NEAREST_MIPMAP_LINEAR takes texel (1,1) = 40 at (1/2, 1/2): 0.75 * 40 + 0.25 * 250.
  const glm::dvec4 n = sample_2d(texture, sampler(Filter::kNearestMipmapLinear), Api::kGles3,
                                 glm::dvec2(0.5, 0.5), 0.25);
  EXPECT_NEAR(n.r * 255.0, 92.5, 1e-9);
}

TEST(TextureRef2D, Es2HalfThresholdForLinearMagWithNearestMipmapMin) {
  // Level 0 (2x1 repeated to 2x2): red 0 | 200. At s = 1/2 LINEAR gives 100, NEAREST 200.
  Texture2D texture;
  texture.levels.push_back(TextureLevel{2, 2, {0, 0, 0, 255, 200, 0, 0, 255, 0, 0, 0, 255,
                                               200, 0, 0, 255}});
  texture.levels.push_back(constant_level(1, 1, 250));
  const SamplerState state = sampler(Filter::kNearestMipmapNearest, Filter::kLinear);
  const glm::dvec2 st(0.5, 0.25);
  // ES2 §3.7.8: c = 0.5, so λ = 0.4 magnifies (LINEAR on level 0).
  EXPECT_NEAR(sample_2d(texture, state, Api::kGles2, st, 0.4).r * 255.0, 100.0, 1e-9);
  EXPECT_NEAR(sample_2d(texture, state, Api::kGles2, st, 0.5).r * 255.0, 100.0, 1e-9);
  // ES3 §3.8.11: λ > 0 minifies: NEAREST on level 0 (λ <= 1/2).
  EXPECT_NEAR(sample_2d(texture, state, Api::kGles3, st, 0.4).r * 255.0, 200.0, kEps);
  EXPECT_TRUE(select_levels(state, Api::kGles2, 0, 1, 0.5).magnified);
  EXPECT_FALSE(select_levels(state, Api::kGles2, 0, 1, 0.51).magnified);
  EXPECT_FALSE(select_levels(state, Api::kGles3, 0, 1, 0.01).magnified);
  EXPECT_TRUE(select_levels(state, Api::kGles3, 0, 1, 0.0).magnified);
  // c = 0 for every other pairing, e.g. MAG = NEAREST or MIN = LINEAR_MIPMAP_*.
  EXPECT_FALSE(select_levels(sampler(Filter::kNearestMipmapLinear, Filter::kNearest),
                             Api::kGles2, 0, 1, 0.3).magnified);
  EXPECT_FALSE(select_levels(sampler(Filter::kLinearMipmapNearest, Filter::kLinear), Api::kGles2,
                             0, 1, 0.3).magnified);
  EXPECT_TRUE(select_levels(sampler(Filter::kNearestMipmapLinear, Filter::kLinear), Api::kGles2,
                            0, 1, 0.3).magnified);
}

TEST(TextureRef2D, MinMaxLodAndBiasClamps) {
  SamplerState state = sampler(Filter::kLinearMipmapLinear);
  state.min_lod = 1.5;
  state.max_lod = 2.25;
  EXPECT_DOUBLE_EQ(final_lambda(-5.0, 0.0, state, Api::kGles3), 1.5);
  EXPECT_DOUBLE_EQ(final_lambda(7.0, 0.0, state, Api::kGles3), 2.25);
  EXPECT_DOUBLE_EQ(final_lambda(1.0, 0.75, state, Api::kGles3), 1.75);
  EXPECT_DOUBLE_EQ(final_lambda(-INFINITY, 0.0, state, Api::kGles3), 1.5);
  // ES3 eq. 3.17: the bias is clamped to ±MAX_TEXTURE_LOD_BIAS first.
  const SamplerState wide = sampler(Filter::kLinearMipmapLinear);
  EXPECT_DOUBLE_EQ(final_lambda(0.0, 5.0, wide, Api::kGles3, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(final_lambda(0.0, -5.0, wide, Api::kGles3, 2.0), -2.0);
  // ES2 adds the bias with no clamp at all.
  EXPECT_DOUBLE_EQ(final_lambda(0.0, 5.0, wide, Api::kGles2, 2.0), 5.0);
  // sample_2d_grad with zero derivatives (λ_base = -inf) lands on min_lod = 1.5: 60.
  const glm::dvec4 c = sample_2d_grad(mip_pyramid(), state, Api::kGles3, glm::dvec2(0.2, 0.2),
                                      glm::dvec2(0.0), glm::dvec2(0.0));
  EXPECT_NEAR(c.r * 255.0, 60.0, 1e-9);
}

TEST(TextureRef2D, BaseAndMaxLevel) {
  SamplerState state = sampler(Filter::kNearestMipmapNearest, Filter::kNearest);
  state.base_level = 1;
  // Magnified lookups and λ <= 1/2 read level_base.
  EXPECT_NEAR(red_at(state, Api::kGles3, -1.0), 40.0, kEps);
  EXPECT_NEAR(red_at(state, Api::kGles3, 0.5), 40.0, kEps);
  // d = ⌈level_base + λ + 1/2⌉ - 1 = ⌈2.5⌉ - 1 = 2.
  EXPECT_NEAR(red_at(state, Api::kGles3, 1.0), 80.0, kEps);
  state.max_level = 2;  // q = min(1 + log2 4, 2) = 2
  EXPECT_NEAR(red_at(state, Api::kGles3, 10.0), 80.0, kEps);
  state.min = Filter::kLinearMipmapLinear;
  EXPECT_NEAR(red_at(state, Api::kGles3, 0.5), 60.0, 1e-9);
  EXPECT_NEAR(red_at(state, Api::kGles3, 1.0), 80.0, kEps);
  // LOD scale uses level_base's size in ES3: 4x4 at base 1, so ds/dx = 1/4 gives λ = 0.
  EXPECT_DOUBLE_EQ(lambda_base_2d(mip_pyramid(), state, Api::kGles3, glm::dvec2(0.25, 0.0),
                                  glm::dvec2(0.0)),
                   0.0);
  // max_level only limits the chain completeness needs: levels 0..1 alone are complete.
  Texture2D two = mip_pyramid();
  two.levels.resize(2);
  SamplerState short_chain = sampler(Filter::kLinearMipmapLinear);
  short_chain.max_level = 1;
  EXPECT_TRUE(is_complete_2d(two, short_chain, Api::kGles3));
  EXPECT_NEAR(sample_2d(two, short_chain, Api::kGles3, glm::dvec2(0.1), 5.0).r * 255.0, 40.0,
              kEps);
  EXPECT_FALSE(is_complete_2d(two, sampler(Filter::kLinearMipmapLinear), Api::kGles3));
  // level_base > level_max is mipmap-incomplete (ES3 §3.8.13).
  SamplerState inverted = sampler(Filter::kLinearMipmapLinear);
  inverted.base_level = 2;
  inverted.max_level = 1;
  EXPECT_EQ(sample_2d(mip_pyramid(), inverted, Api::kGles3, glm::dvec2(0.1), 0.0),
            glm::dvec4(0, 0, 0, 1));
  // ES2 has no such state.
  EXPECT_THROW(sample_2d(mip_pyramid(), state, Api::kGles2, glm::dvec2(0.1), 0.0),
               std::invalid_argument);
}

TEST(TextureRef2D, LambdaFromDerivativesIsLog2OfTheLongerTexelSpaceGradient) {
  const Texture2D texture = mip_pyramid();  // 8x8
  const SamplerState state = sampler(Filter::kLinearMipmapLinear);
  // x: (du, dv) = (3/32, 4/32) * 8 = (0.75, 1), length 1.25; y: (0, 2): ρ = 2, λ = 1.
  EXPECT_DOUBLE_EQ(lambda_base_2d(texture, state, Api::kGles2, glm::dvec2(3.0 / 32, 4.0 / 32),
                                  glm::dvec2(0.0, 0.25)),
                   1.0);
  // x: (3, 4), length 5 (not max(|du|,|dv|) = 4 nor |du|+|dv| = 7): λ = log2 5.
  EXPECT_NEAR(lambda_base_2d(texture, state, Api::kGles3, glm::dvec2(3.0 / 8, 4.0 / 8),
                             glm::dvec2(0.0)),
              std::log2(5.0), 1e-15);
  // ρ = 2^1.25 along y: λ = 1.25, red 50.
  const double r = std::pow(2.0, 1.25) / 8.0;
  EXPECT_NEAR(sample_2d_grad(texture, state, Api::kGles3, glm::dvec2(0.3), glm::dvec2(0.0),
                             glm::dvec2(0.0, r))
                      .r *
                  255.0,
              50.0, 1e-9);
  // Bias: +0.5 moves it to 1.75: 0.25 * 40 + 0.75 * 80 = 70.
  EXPECT_NEAR(sample_2d_grad(texture, state, Api::kGles2, glm::dvec2(0.3), glm::dvec2(0.0),
                             glm::dvec2(0.0, r), 0.5)
                      .r *
                  255.0,
              70.0, 1e-9);
}

TEST(TextureRef2D, CompletenessPerApi) {
  const glm::dvec4 black(0, 0, 0, 1);
  // 6x4 NPOT with its full chain 6x4, 3x2, 1x1.
  Texture2D npot;
  npot.levels = {constant_level(6, 4, 10), constant_level(3, 2, 20), constant_level(1, 1, 30)};
  const SamplerState mip_repeat = sampler(Filter::kLinearMipmapLinear);
  const SamplerState linear_clamp = sampler(Filter::kLinear, Filter::kLinear, Wrap::kClampToEdge);
  const SamplerState linear_repeat = sampler(Filter::kLinear);
  const SamplerState mip_clamp =
      sampler(Filter::kNearestMipmapNearest, Filter::kLinear, Wrap::kClampToEdge);
  // ES2 §3.8.2 (c): NPOT needs CLAMP_TO_EDGE and NEAREST or LINEAR.
  EXPECT_FALSE(is_complete_2d(npot, linear_repeat, Api::kGles2));
  EXPECT_FALSE(is_complete_2d(npot, mip_clamp, Api::kGles2));
  EXPECT_TRUE(is_complete_2d(npot, linear_clamp, Api::kGles2));
  EXPECT_EQ(sample_2d(npot, mip_repeat, Api::kGles2, glm::dvec2(0.5), 2.0), black);
  // ES3 accepts NPOT with any wrap and mipmaps; q = ⌊log2 6⌋ = 2.
  EXPECT_TRUE(is_complete_2d(npot, mip_repeat, Api::kGles3));
  EXPECT_NEAR(sample_2d(npot, mip_repeat, Api::kGles3, glm::dvec2(0.5), 2.0).r * 255.0, 30.0,
              kEps);
  // A missing or mis-sized level breaks mipmap completeness in both, not LINEAR sampling.
  Texture2D missing = mip_pyramid();
  missing.levels.pop_back();
  Texture2D missized = mip_pyramid();
  missized.levels[2] = constant_level(2, 1, 80);
  for (Api api : {Api::kGles2, Api::kGles3}) {
    EXPECT_FALSE(is_complete_2d(missing, mip_repeat, api));
    EXPECT_FALSE(is_complete_2d(missized, mip_repeat, api));
    EXPECT_TRUE(is_complete_2d(missing, linear_repeat, api));
    EXPECT_TRUE(is_complete_2d(mip_pyramid(), mip_repeat, api));
    EXPECT_FALSE(is_complete_2d(Texture2D{}, linear_repeat, api));
    EXPECT_FALSE(is_complete_2d(Texture2D{{TextureLevel{0, 4, {}}}}, linear_repeat, api));
  }
  // A level of another format breaks the chain.
  Texture2D mixed = mip_pyramid();
  mixed.levels[3] = TextureLevel{1, 1, {}, Format::kRgba32f, {0, 0, 0, 1}};
  EXPECT_FALSE(is_complete_2d(mixed, mip_repeat, Api::kGles3));
  // ES3 §3.8.13: RGBA32F is not filterable.
  const Texture2D f32{{TextureLevel{1, 1, {}, Format::kRgba32f, {0.5f, 0, 0, 1}}}};
  EXPECT_FALSE(is_complete_2d(f32, linear_repeat, Api::kGles3));
  EXPECT_TRUE(is_complete_2d(f32, sampler(Filter::kNearest, Filter::kNearest), Api::kGles3));
  // Malformed storage throws.
  EXPECT_THROW(is_complete_2d(Texture2D{{TextureLevel{2, 2, {1, 2, 3}}}}, linear_repeat,
                              Api::kGles3),
               std::invalid_argument);
}

// Texel index read back from a 4x1 texture whose texel i has red = 10 + 15 i.
int index_4x1(double s, Api api, Filter filter = Filter::kNearest) {
  TextureLevel level{4, 1, {}};
  for (int i = 0; i < 4; ++i) level.rgba8.insert(level.rgba8.end(), {uint8_t(10 + 15 * i), 0, 0, 255});
  const double red =
      sample_2d(Texture2D{{level}}, sampler(filter, filter, Wrap::kMirroredRepeat), api,
                glm::dvec2(s, 0.5), 0.0)
          .r *
      255.0;
  return static_cast<int>(std::lround((red - 10.0) / 15.0));
}

TEST(TextureRef2D, MirroredRepeatEs2CoordinateFormVsEs3IndexForm) {
  // First period: identical.
  EXPECT_EQ(index_4x1(0.3, Api::kGles2), 1);
  EXPECT_EQ(index_4x1(0.3, Api::kGles3), 1);
  // Inside the odd period away from boundaries: identical (s = 1.3 -> 2).
  EXPECT_EQ(index_4x1(1.3, Api::kGles2), 2);
  EXPECT_EQ(index_4x1(1.3, Api::kGles3), 2);
  // At an exact boundary in an odd period: ES2 mirror(1.25) * 4 = 3 -> texel 3; ES3 ⌊5⌋ = 5
  // -> (4 - 1) - mirror(5 mod 8 - 4) = 2.
  EXPECT_EQ(index_4x1(1.25, Api::kGles2), 3);
  EXPECT_EQ(index_4x1(1.25, Api::kGles3), 2);
  // Negative: s = -0.3 lies in period -1 (odd): texel 1 in both.
  EXPECT_EQ(index_4x1(-0.3, Api::kGles2), 1);
  EXPECT_EQ(index_4x1(-0.3, Api::kGles3), 1);
  // LINEAR gives the same colour in both forms, also at the boundary.
  for (double s : {1.25, 1.3, -0.3, 2.01, 0.99}) {
    TextureLevel level{4, 1, {10, 0, 0, 255, 25, 0, 0, 255, 40, 0, 0, 255, 55, 0, 0, 255}};
    const SamplerState st = sampler(Filter::kLinear, Filter::kLinear, Wrap::kMirroredRepeat);
    EXPECT_NEAR(sample_2d(Texture2D{{level}}, st, Api::kGles2, glm::dvec2(s, 0.5), 0.0).r,
                sample_2d(Texture2D{{level}}, st, Api::kGles3, glm::dvec2(s, 0.5), 0.0).r, 1e-12)
        << "s = " << s;
  }
}

glm::dvec4 nearest_texel(TextureLevel level, double s = 0.25) {
  return sample_2d(Texture2D{{level}}, sampler(Filter::kNearest, Filter::kNearest), Api::kGles3,
                   glm::dvec2(s, 0.5), 0.0);
}

void expect_rgba(glm::dvec4 actual, glm::dvec4 expected, double tolerance = 1e-15) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "channel " << c;
}

TEST(TextureRefFormat, EightBitFormatsExpandPerTable315) {
  expect_rgba(nearest_texel(TextureLevel{1, 1, {51, 102, 153, 204}, Format::kRgba8}),
              glm::dvec4(0.2, 0.4, 0.6, 0.8));
  expect_rgba(nearest_texel(TextureLevel{1, 1, {51, 102, 255}, Format::kRgb8}),
              glm::dvec4(0.2, 0.4, 1.0, 1.0));
  expect_rgba(nearest_texel(TextureLevel{1, 1, {51}, Format::kLuminance8}),
              glm::dvec4(0.2, 0.2, 0.2, 1.0));
  expect_rgba(nearest_texel(TextureLevel{1, 1, {51, 204}, Format::kLuminanceAlpha8}),
              glm::dvec4(0.2, 0.2, 0.2, 0.8));
  expect_rgba(nearest_texel(TextureLevel{1, 1, {204}, Format::kAlpha8}),
              glm::dvec4(0.0, 0.0, 0.0, 0.8));
  // Texel order for multi-byte formats: texel 1 of a 2x1 LUMINANCE_ALPHA.
  expect_rgba(nearest_texel(TextureLevel{2, 1, {0, 0, 102, 153}, Format::kLuminanceAlpha8}, 0.75),
              glm::dvec4(0.4, 0.4, 0.4, 0.6));
  EXPECT_DOUBLE_EQ(texel_rgba(TextureLevel{1, 1, {1, 127, 128, 254}}, 0, 0).g, 127.0 / 255.0);
}

TEST(TextureRefFormat, Srgb8Alpha8DecodesBeforeFiltering) {
  EXPECT_DOUBLE_EQ(srgb_to_linear(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgb_to_linear(1.0), 1.0);
  // 10/255 = 0.0392 is on the linear segment, 11/255 = 0.0431 on the power one.
  EXPECT_NEAR(srgb_to_linear(10.0 / 255.0), 10.0 / 255.0 / 12.92, 1e-17);
  EXPECT_NEAR(srgb_to_linear(11.0 / 255.0), 0.003346535763899161, 1e-15);
  const glm::dvec4 t =
      nearest_texel(TextureLevel{1, 1, {128, 188, 10, 128}, Format::kSrgb8Alpha8});
  expect_rgba(t, glm::dvec4(0.21586050011389926, 0.5028864580325687, 0.003035269835488375,
                            128.0 / 255.0),
              1e-14);
  // Filtering after decode: halfway between sRGB 0 and 255 is linear 0.5, not decode(0.5).
  const Texture2D pair{{TextureLevel{2, 1, {0, 0, 0, 0, 255, 255, 255, 255},
                                     Format::kSrgb8Alpha8}}};
  const glm::dvec4 mid =
      sample_2d(pair, sampler(Filter::kLinear, Filter::kLinear, Wrap::kClampToEdge), Api::kGles3,
                glm::dvec2(0.5, 0.5), 0.0);
  expect_rgba(mid, glm::dvec4(0.5), 1e-15);
}

TEST(TextureRefFormat, FloatFormatsKeepTheirValues) {
  // 1638 / 16384 is binary16's nearest value to 0.1; 2^-24 its smallest subnormal.
  const float tenth = 1638.0f / 16384.0f, tiny = 0x1p-24f;
  const TextureLevel f16{1, 1, {}, Format::kRgba16f, {-2.5f, tenth, 65504.0f, tiny}};
  expect_rgba(nearest_texel(f16), glm::dvec4(-2.5, 1638.0 / 16384.0, 65504.0, 0x1p-24));
  // Values a half texel cannot hold are refused rather than sampled.
  for (float bad : {0.1f, 65505.0f, 0x1p-25f, 1.0f + 0x1p-11f}) {
    const TextureLevel level{1, 1, {}, Format::kRgba16f, {bad, 0, 0, 1}};
    EXPECT_THROW(nearest_texel(level), std::invalid_argument) << bad;
  }
  const TextureLevel f32{1, 1, {}, Format::kRgba32f, {0.1f, 3.0f, -1e10f, 0.0f}};
  expect_rgba(nearest_texel(f32), glm::dvec4(static_cast<double>(0.1f), 3.0, -1e10, 0.0));
  // RGBA16F filters (ES3 table 3.13): midpoint of 0 and 3 is 1.5.
  const Texture2D pair{{TextureLevel{2, 1, {}, Format::kRgba16f, {0, 0, 0, 0, 3, 3, 3, 3}}}};
  expect_rgba(sample_2d(pair, sampler(Filter::kLinear, Filter::kLinear, Wrap::kClampToEdge),
                        Api::kGles3, glm::dvec2(0.5), 0.0),
              glm::dvec4(1.5));
}

SamplerState shadow_sampler(CompareFunc func, Filter filter) {
  SamplerState state = sampler(filter, filter, Wrap::kClampToEdge);
  state.compare = true;
  state.compare_func = func;
  return state;
}

TEST(TextureRefShadow, EachCompareFunctionPerTexel) {
  // Depth texels 0.25 | 0.75; reference 0.5 against texel 0 (D_t = 0.25), then equality.
  const Texture2D depth{{TextureLevel{2, 1, {}, Format::kDepth32f, {0.25f, 0.75f}}}};
  struct Case {
    CompareFunc func;
    double at_half, at_quarter;  // dref = 0.5, dref = 0.25 against D_t = 0.25
  };
  const Case cases[] = {
      {CompareFunc::kLequal, 0, 1},  {CompareFunc::kGequal, 1, 1}, {CompareFunc::kLess, 0, 0},
      {CompareFunc::kGreater, 1, 0}, {CompareFunc::kEqual, 0, 1},  {CompareFunc::kNotequal, 1, 0},
      {CompareFunc::kAlways, 1, 1},  {CompareFunc::kNever, 0, 0},
  };
  for (const Case& c : cases) {
    const SamplerState state = shadow_sampler(c.func, Filter::kNearest);
    EXPECT_EQ(sample_2d(depth, state, Api::kGles3, glm::dvec2(0.25, 0.5), 0.0, 0.5),
              glm::dvec4(c.at_half, 0, 0, 1))
        << static_cast<int>(c.func);
    EXPECT_EQ(sample_2d(depth, state, Api::kGles3, glm::dvec2(0.25, 0.5), 0.0, 0.25),
              glm::dvec4(c.at_quarter, 0, 0, 1))
        << static_cast<int>(c.func);
  }
  // Compared per texel, then filtered: LEQUAL at the midpoint with dref 0.5 gives 0 and 1 ->
  // 0.5 (comparing the filtered depth 0.5 would give 1).
  EXPECT_EQ(sample_2d(depth, shadow_sampler(CompareFunc::kLequal, Filter::kLinear), Api::kGles3,
                      glm::dvec2(0.5, 0.5), 0.0, 0.5),
            glm::dvec4(0.5, 0, 0, 1));
  // Without comparison a depth texture reads (D, 0, 0, 1) and only NEAREST is complete.
  expect_rgba(nearest_texel(depth.levels[0]), glm::dvec4(0.25, 0, 0, 1));
  EXPECT_FALSE(is_complete_2d(depth, sampler(Filter::kLinear), Api::kGles3));
  // ES2 has neither depth textures nor comparison.
  EXPECT_THROW(sample_2d(depth, sampler(Filter::kNearest, Filter::kNearest), Api::kGles2,
                         glm::dvec2(0.25), 0.0),
               std::invalid_argument);
}

TEST(TextureRef2D, SamplerParamsConvertAndLevel0ApiStillWorks) {
  const SamplerParams params{Filter::kNearest, Filter::kLinear, Wrap::kClampToEdge, Wrap::kRepeat};
  const SamplerState state = to_sampler_state(params);
  EXPECT_EQ(state.min, Filter::kNearest);
  EXPECT_EQ(state.mag, Filter::kLinear);
  EXPECT_EQ(state.s, Wrap::kClampToEdge);
  EXPECT_EQ(state.t, Wrap::kRepeat);
  const Texture2D texture{{TextureLevel{1, 1, {51, 102, 153, 204}}}};
  EXPECT_EQ(sample_level0(texture, params, glm::dvec2(0.5)),
            sample_2d(texture, state, Api::kGles2, glm::dvec2(0.5), 0.0));
}

// sample_2d under ES2 on level 0 agrees exactly with the level-0 sampler written before it,
// for both within-level filters, every wrap, POT and NPOT sizes and any coordinate.
TEST(TextureRef2D, AgreesWithSampleLevel0OnLevel0) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> coord(-3.0, 4.0);
  for (glm::ivec2 size : {glm::ivec2(4, 2), glm::ivec2(3, 5), glm::ivec2(1, 1)}) {
    TextureLevel level{size.x, size.y, {}};
    for (int n = 0; n < size.x * size.y * 4; ++n) level.rgba8.push_back(static_cast<uint8_t>(n * 29));
    const Texture2D texture{{level}};
    for (Filter f : {Filter::kNearest, Filter::kLinear}) {
      for (Wrap w : {Wrap::kRepeat, Wrap::kClampToEdge, Wrap::kMirroredRepeat}) {
        const SamplerParams params{f, f, w, w};
        for (int n = 0; n < 50; ++n) {
          const glm::dvec2 st(coord(rng), coord(rng));
          EXPECT_EQ(sample_2d(texture, to_sampler_state(params), Api::kGles2, st, 0.0),
                    sample_level0(texture, params, st))
              << size.x << "x" << size.y << " st " << st.x << "," << st.y;
        }
      }
    }
  }
}

}  // namespace
}  // namespace fragcheck::reference
