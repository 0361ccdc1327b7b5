// The lookup verifier (reference/texture/lookup_verifier.h): it must accept the exact result,
// accept results produced with coordinates and λ inside the stated bounds, and reject colours
// that no admissible lookup produces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "reference/texture/lookup_verifier.h"

namespace fragcheck::reference {
namespace {

// 4x4, red = 80 i, green = 60 j: steep in both directions so coordinate errors show.
Texture2D gradient() {
  TextureLevel level{4, 4, {}};
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      level.rgba8.insert(level.rgba8.end(),
                         {static_cast<uint8_t>(80 * i), static_cast<uint8_t>(60 * j), 7, 255});
    }
  }
  return Texture2D{{level}};
}

// 8x8 pyramid, level L constant red = 40 L.
Texture2D pyramid() {
  Texture2D texture;
  for (int size = 8, l = 0; size >= 1; size /= 2, ++l) {
    TextureLevel level{size, size, {}};
    for (int n = 0; n < size * size; ++n) {
      level.rgba8.insert(level.rgba8.end(), {static_cast<uint8_t>(40 * l), 0, 0, 255});
    }
    texture.levels.push_back(level);
  }
  return texture;
}

SamplerState sampler(Filter min, Filter mag, Wrap wrap = Wrap::kClampToEdge) {
  SamplerState s;
  s.min = min;
  s.mag = mag;
  s.s = s.t = s.r = wrap;
  return s;
}

const glm::dvec4 kTight(1e-12);
const CoordPrecision kFine{22, 16};
const CoordPrecision kCoarse{8, 16};  // s = 0.3: error 2^(-2 + 1 - 8) = 2^-9

TEST(LookupVerifier, AcceptsTheExactResultAndRejectsAWrongColour) {
  const Texture2D texture = gradient();
  for (Api api : {Api::kGles2, Api::kGles3}) {
    for (Filter f : {Filter::kNearest, Filter::kLinear}) {
      const SamplerState state = sampler(f, f);
      const glm::dvec2 st(0.3, 0.6);
      const glm::dvec4 exact = sample_2d(texture, state, api, st, 0.0);
      EXPECT_TRUE(is_lookup_valid(texture, state, api, st, kFine, {0, 0}, exact, kTight));
      glm::dvec4 wrong = exact;
      wrong.r += 0.2;
      EXPECT_FALSE(is_lookup_valid(texture, state, api, st, kFine, {0, 0}, wrong,
                                   glm::dvec4(1.0 / 64)));
      EXPECT_THROW(is_lookup_valid(texture, state, api, {INFINITY, 0.5}, kFine, {0, 0}, exact,
                                   kTight),
                   std::invalid_argument);
      EXPECT_THROW(is_lookup_valid(texture, state, api, st, kFine, {1, 0}, exact, kTight),
                   std::invalid_argument);
      // A negative threshold ignores the channel.
      EXPECT_TRUE(is_lookup_valid(texture, state, api, st, kFine, {0, 0}, wrong,
                                  glm::dvec4(-1, 1e-12, 1e-12, 1e-12)));
    }
  }
}

TEST(LookupVerifier, AcceptsAColourFromACoordinateWithinThePrecisionBound) {
  const Texture2D texture = gradient();
  const SamplerState linear = sampler(Filter::kLinear, Filter::kLinear);
  const glm::dvec2 st(0.3, 0.6);
  // 0.0015 < 2^-9: inside the coarse bound, outside the fine one.
  const glm::dvec4 perturbed = sample_2d(texture, linear, Api::kGles3, {0.3015, 0.6}, 0.0);
  EXPECT_TRUE(is_lookup_valid(texture, linear, Api::kGles3, st, kCoarse, {0, 0}, perturbed,
                              kTight));
  EXPECT_FALSE(is_lookup_valid(texture, linear, Api::kGles3, st, kFine, {0, 0}, perturbed,
                               kTight));
  // 0.01 is outside even the coarse bound.
  const glm::dvec4 far = sample_2d(texture, linear, Api::kGles3, {0.31, 0.6}, 0.0);
  EXPECT_FALSE(is_lookup_valid(texture, linear, Api::kGles3, st, kCoarse, {0, 0}, far, kTight));
  // NEAREST: at s = 0.2505 (u = 1.002) the coarse range reaches back over the 0/1 boundary, so
  // texel 0 is admissible too; at s = 0.3 (u = 1.2) it is not.
  const SamplerState nearest = sampler(Filter::kNearest, Filter::kNearest);
  const glm::dvec4 texel0 = sample_2d(texture, nearest, Api::kGles3, {0.1, 0.6}, 0.0);
  EXPECT_TRUE(is_lookup_valid(texture, nearest, Api::kGles3, {0.2505, 0.6}, kCoarse, {0, 0},
                              texel0, kTight));
  EXPECT_FALSE(is_lookup_valid(texture, nearest, Api::kGles3, {0.3, 0.6}, kCoarse, {0, 0},
                               texel0, kTight));
}

TEST(LookupVerifier, TiesTheWeightsOfAllChannelsTogetherWithinALevel) {
  // 2x1: (0, 255) | (255, 0) in red, green; at s = 1/2 LINEAR gives (α, 1 - α) with α = 1/2.
  // coord_bits 4: s = 1/2 ± 2^-4, so α in [0.375, 0.625].
  const Texture2D texture{{TextureLevel{2, 1, {0, 255, 0, 255, 255, 0, 0, 255}}}};
  const SamplerState linear = sampler(Filter::kLinear, Filter::kLinear);
  const CoordPrecision loose{4, 16};
  const glm::dvec4 threshold(0.01);
  EXPECT_TRUE(is_lookup_valid(texture, linear, Api::kGles3, {0.5, 0.5}, loose, {0, 0},
                              glm::dvec4(0.6, 0.4, 0, 1), threshold));
  // Red 0.6 needs α = 0.6, green 0.6 needs α = 0.4: each channel alone is reachable, the
  // pair is not.
  EXPECT_FALSE(is_lookup_valid(texture, linear, Api::kGles3, {0.5, 0.5}, loose, {0, 0},
                               glm::dvec4(0.6, 0.6, 0, 1), threshold));
  EXPECT_FALSE(is_lookup_valid(texture, linear, Api::kGles3, {0.5, 0.5}, loose, {0, 0},
                               glm::dvec4(0.7, 0.3, 0, 1), threshold));
}

TEST(LookupVerifier, LambdaBoundsFromDerivativesContainTheExactLambda) {
  const Texture2D texture = pyramid();  // 8x8
  const SamplerState state = sampler(Filter::kLinearMipmapLinear, Filter::kLinear);
  // (∂u, ∂v)/∂x = (3, 4), ∂/∂y = (1, 0): m_u = 3, m_v = 4: [log2 4, log2 7] around log2 5.
  const glm::dvec2 dx(3.0 / 8, 4.0 / 8), dy(1.0 / 8, 0.0);
  const glm::dvec2 bounds = lambda_bounds_2d(texture, state, Api::kGles3, dx, dy);
  EXPECT_DOUBLE_EQ(bounds.x, 2.0);
  EXPECT_DOUBLE_EQ(bounds.y, std::log2(7.0));
  const double exact = lambda_base_2d(texture, state, Api::kGles3, dx, dy);
  EXPECT_LT(bounds.x, exact);
  EXPECT_GT(bounds.y, exact);
  // Axis-aligned, ∂u/∂x = 2 and ∂v/∂y = 1: the exact ρ = 2 is the lower bound itself, while
  // m_u + m_v = 3 still bounds it above.
  const glm::dvec2 axis = lambda_bounds_2d(texture, state, Api::kGles2, {0.25, 0}, {0, 0.125});
  EXPECT_DOUBLE_EQ(axis.x, 1.0);
  EXPECT_DOUBLE_EQ(axis.y, std::log2(3.0));
  EXPECT_DOUBLE_EQ(lambda_base_2d(texture, state, Api::kGles2, {0.25, 0}, {0, 0.125}), 1.0);
}

double red(double value) { return value / 255.0; }

glm::dvec4 level_colour(double r) { return glm::dvec4(red(r), 0, 0, 1); }

TEST(LookupVerifier, LodRangeCoversLevelsAndBlends) {
  const Texture2D texture = pyramid();
  const SamplerState trilinear = sampler(Filter::kLinearMipmapLinear, Filter::kLinear);
  const glm::dvec2 st(0.3, 0.6);
  // λ in [1.2, 1.4]: 40 (1 - f) + 80 f for f in [0.2, 0.4], i.e. red 48..56.
  EXPECT_TRUE(is_lookup_valid(texture, trilinear, Api::kGles3, st, kFine, {1.2, 1.4},
                              level_colour(52), kTight));
  EXPECT_FALSE(is_lookup_valid(texture, trilinear, Api::kGles3, st, kFine, {1.2, 1.4},
                               level_colour(60), kTight));
  EXPECT_TRUE(is_lookup_valid(texture, trilinear, Api::kGles3, st, kFine, {1.2, 1.6},
                              level_colour(60), kTight));
  // Across a level boundary: [1.8, 2.3] admits 72..80 and 80..92.
  EXPECT_TRUE(is_lookup_valid(texture, trilinear, Api::kGles3, st, kFine, {1.8, 2.3},
                              level_colour(90), kTight));
  EXPECT_FALSE(is_lookup_valid(texture, trilinear, Api::kGles3, st, kFine, {1.8, 2.3},
                               level_colour(100), kTight));
  // Beyond q only level q.
  EXPECT_TRUE(is_lookup_valid(texture, trilinear, Api::kGles3, st, kFine, {5, 9},
                              level_colour(120), kTight));
  EXPECT_FALSE(is_lookup_valid(texture, trilinear, Api::kGles3, st, kFine, {5, 9},
                               level_colour(110), kTight));
  // MIPMAP_NEAREST over [0.4, 0.6]: levels 0 and 1, not 2 nor blends.
  const SamplerState nearest_mip = sampler(Filter::kNearestMipmapNearest, Filter::kNearest);
  EXPECT_TRUE(is_lookup_valid(texture, nearest_mip, Api::kGles3, st, kFine, {0.4, 0.6},
                              level_colour(0), kTight));
  EXPECT_TRUE(is_lookup_valid(texture, nearest_mip, Api::kGles3, st, kFine, {0.4, 0.6},
                              level_colour(40), kTight));
  EXPECT_FALSE(is_lookup_valid(texture, nearest_mip, Api::kGles3, st, kFine, {0.4, 0.6},
                               level_colour(20), kTight));
  EXPECT_FALSE(is_lookup_valid(texture, nearest_mip, Api::kGles3, st, kFine, {0.4, 0.6},
                               level_colour(80), kTight));
  // At exactly λ = 1.5 footnote 4's ⌊λ + ½⌋ = 2 is admitted next to eq. 3.17's level 1.
  EXPECT_TRUE(is_lookup_valid(texture, nearest_mip, Api::kGles3, st, kFine, {1.5, 1.5},
                              level_colour(80), kTight));
}

TEST(LookupVerifier, Es2ThresholdAndIncompleteTextures) {
  // 2x2 level 0 red 0 | 200 per row, level 1 red 250: at s = 1/2 LINEAR (mag) gives 100,
  // NEAREST (min, level 0) 200.
  Texture2D texture;
  texture.levels.push_back(TextureLevel{2, 2, {0, 0, 0, 255, 200, 0, 0, 255, 0, 0, 0, 255, 200, 0,
                                               0, 255}});
  texture.levels.push_back(TextureLevel{1, 1, {250, 0, 0, 255}});
  const SamplerState state = sampler(Filter::kNearestMipmapNearest, Filter::kLinear);
  const glm::dvec2 st(0.5, 0.25);
  const CoordPrecision exact{52, 40};
  // ES2, λ in [0.3, 0.4] <= c = 0.5: magnified only.
  EXPECT_TRUE(is_lookup_valid(texture, state, Api::kGles2, st, exact, {0.3, 0.4},
                              level_colour(100), kTight));
  EXPECT_FALSE(is_lookup_valid(texture, state, Api::kGles2, st, exact, {0.3, 0.4},
                               level_colour(200), kTight));
  // ES3 minifies for λ > 0.
  EXPECT_TRUE(is_lookup_valid(texture, state, Api::kGles3, st, exact, {0.3, 0.4},
                              level_colour(200), kTight));
  EXPECT_FALSE(is_lookup_valid(texture, state, Api::kGles3, st, exact, {0.3, 0.4},
                               level_colour(100), kTight));
  // Incomplete (level 1 missing): only (0,0,0,1).
  texture.levels.pop_back();
  EXPECT_TRUE(is_lookup_valid(texture, state, Api::kGles3, st, exact, {0, 0},
                              glm::dvec4(0, 0, 0, 1), kTight));
  EXPECT_FALSE(is_lookup_valid(texture, state, Api::kGles3, st, exact, {0, 0},
                               level_colour(100), kTight));
}

// Soundness: whatever the exact sampler returns for a coordinate inside the precision bound
// and a λ inside the range, the verifier accepts with a zero-width threshold (1e-12 for
// rounding), for every filter, wrap and API, on a mipmapped texture with distinct texels.
TEST(LookupVerifier, AcceptsEverySampleFromWithinTheBounds) {
  Texture2D texture;
  uint8_t value = 3;
  for (int size = 8; size >= 1; size /= 2) {
    TextureLevel level{size, size, {}};
    for (int n = 0; n < size * size * 4; ++n) {
      value = static_cast<uint8_t>(value * 37 + 11);
      level.rgba8.push_back(value);
    }
    texture.levels.push_back(level);
  }
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> coord(-2.0, 3.0), unit(0.0, 1.0), lod(-1.0, 4.5);
  const CoordPrecision precision{10, 12};
  int checked = 0;
  for (Api api : {Api::kGles2, Api::kGles3}) {
    for (Filter min : {Filter::kNearest, Filter::kLinear, Filter::kNearestMipmapNearest,
                       Filter::kLinearMipmapNearest, Filter::kNearestMipmapLinear,
                       Filter::kLinearMipmapLinear}) {
      for (Filter mag : {Filter::kNearest, Filter::kLinear}) {
        for (Wrap wrap : {Wrap::kRepeat, Wrap::kClampToEdge, Wrap::kMirroredRepeat}) {
          const SamplerState state = sampler(min, mag, wrap);
          for (int n = 0; n < 40; ++n) {
            const glm::dvec2 st(coord(rng), coord(rng));
            double lo = lod(rng), hi = lod(rng);
            if (lo > hi) std::swap(lo, hi);
            const double lambda = lo + unit(rng) * (hi - lo);
            auto perturb = [&](double c) {
              const double err = std::ldexp(1.0, std::ilogb(c) + 1 - precision.coord_bits);
              return c + (2.0 * unit(rng) - 1.0) * 0.9 * err;
            };
            const glm::dvec4 result =
                sample_2d(texture, state, api, {perturb(st.x), perturb(st.y)}, lambda);
            EXPECT_TRUE(is_lookup_valid(texture, state, api, st, precision, {lo, hi}, result,
                                        kTight))
                << "api " << static_cast<int>(api) << " min " << static_cast<int>(min) << " mag "
                << static_cast<int>(mag) << " wrap " << static_cast<int>(wrap) << " st " << st.x
                << "," << st.y << " lod [" << lo << ", " << hi << "] at " << lambda;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 2 * 6 * 2 * 3 * 40);
}

}  // namespace
}  // namespace fragcheck::reference
