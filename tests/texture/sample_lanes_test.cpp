// The batched 2D lookups (sample_2d_lod_lanes, which takes the four-lane trilinear path for
// POT chains, and sample_2d_lanes, which takes the four-lane LINEAR path where REPEAT sides are
// POT) against the one-lane sample_2d, bit for bit: every filter pair, wrap pair, POT
// and NPOT chains, level_base / max_level / LOD ranges, texel offsets, and awkward lane inputs
// (NaN, infinities, huge and negative coordinates and LODs, -0 texels).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "texture/texture.h"
#include "texture/sample.h"

namespace fragcheck {
namespace {

using texture::Filter;
using texture::Texture;
using texture::Wrap;

Texture chain(int w, int h, std::mt19937& rng) {
  Texture t;
  t.format = texture::TexelFormat::kRgba16f;  // filterable under ES 3.0 rules; any float texels
  std::uniform_real_distribution<float> val(-2.0f, 2.0f);
  for (;;) {
    texture::TextureLevel l;
    l.width = w;
    l.height = h;
    l.texels.resize(size_t(w) * h * 4);
    for (float& x : l.texels) x = rng() % 17 == 0 ? -0.0f : val(rng);
    t.levels.push_back(std::move(l));
    if (w == 1 && h == 1) break;
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  return t;
}

float lane_value(std::mt19937& rng, float lo, float hi) {
  static const float odd[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(), 0.0f, -0.0f, 1.0f, 3e9f, -3e9f, 0.5f};
  if (rng() % 11 == 0) return odd[rng() % (sizeof odd / sizeof odd[0])];
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

/// Every lane and channel of `o` bit for bit equal to one-lane sampling of the same request
/// (`one_lane(request, out)`); `lod` may be null (the single-level lookups take none).
template <class OneLane>
::testing::AssertionResult lanes_match(const float (*o)[64], const float* s, const float* t, const float* lod, int ox,
                                       int oy, OneLane one_lane) {
  for (int l = 0; l < 64; ++l) {
    texture::SampleRequest r;
    r.s = s[l];
    r.t = t[l];
    if (lod) r.lod = lod[l];
    r.offset_x = ox;
    r.offset_y = oy;
    float want[4];
    one_lane(r, want);
    for (int k = 0; k < 4; ++k)
      if (std::bit_cast<uint32_t>(o[k][l]) != std::bit_cast<uint32_t>(want[k]))
        return ::testing::AssertionFailure() << "lane " << l << " s " << s[l] << " t " << t[l] << " lod "
                                             << (lod ? lod[l] : 0.0f) << " offset " << ox << "," << oy << " channel "
                                             << k << ": " << o[k][l] << " vs one lane " << want[k];
  }
  return ::testing::AssertionSuccess();
}

TEST(TextureLanes, LodLanesMatchOneLaneSamplingBitForBit) {
  std::mt19937 rng(1234);
  const Filter mins[] = {Filter::kNearest, Filter::kLinear, Filter::kNearestMipmapNearest,
                         Filter::kLinearMipmapNearest, Filter::kNearestMipmapLinear, Filter::kLinearMipmapLinear};
  const Wrap wraps[] = {Wrap::kRepeat, Wrap::kClampToEdge, Wrap::kMirroredRepeat};
  const int sizes[][2] = {{16, 16}, {32, 8}, {1, 64}, {12, 20}};
  int checked = 0;
  for (auto [w, h] : sizes)
    for (Filter mn : mins)
      for (Filter mg : {Filter::kNearest, Filter::kLinear})
        for (Wrap ws : wraps)
          for (Wrap wt : wraps)
            for (int variant = 0; variant < 3; ++variant) {
              Texture tex = chain(w, h, rng);
              tex.sampler.min_filter = mn;
              tex.sampler.mag_filter = mg;
              tex.sampler.wrap_s = ws;
              tex.sampler.wrap_t = wt;
              if (variant == 1) {
                tex.sampler.base_level = 1;
                tex.sampler.max_level = 3;
                tex.sampler.min_lod = 0.25f;
                tex.sampler.max_lod = 2.5f;
              } else if (variant == 2) {
                tex.sampler.min_lod = -2.0f;
                tex.sampler.max_lod = 0.75f;
              }
              texture::SamplePlan plan = texture::plan_sampling(tex, texture::es3_rules());
              if (plan.incomplete) continue;
              alignas(64) float s[64], t[64], lod[64], o[4][64];
              float* out[4] = {o[0], o[1], o[2], o[3]};
              for (int round = 0; round < 4; ++round) {
                int ox = int(rng() % 5) - 2, oy = int(rng() % 5) - 2;
                for (int l = 0; l < 64; ++l) {
                  s[l] = lane_value(rng, -3.0f, 3.0f);
                  t[l] = lane_value(rng, -3.0f, 3.0f);
                  lod[l] = lane_value(rng, -2.0f, 8.0f);
                }
                texture::sample_2d_lod_lanes(plan, s, t, lod, ox, oy, out);
                ASSERT_TRUE(lanes_match(o, s, t, lod, ox, oy,
                                        [&](const texture::SampleRequest& r, float* want) { texture::sample_2d(plan, r, want); }))
                    << w << "x" << h << " min " << int(mn) << " mag " << int(mg) << " wraps " << int(ws) << ","
                    << int(wt) << " variant " << variant;
                ++checked;
              }
            }
  EXPECT_GT(checked, 1000);
}

TEST(TextureLanes, SingleLevelLanesMatchOneLaneSamplingBitForBit) {
  std::mt19937 rng(4321);
  const Wrap wraps[] = {Wrap::kRepeat, Wrap::kClampToEdge, Wrap::kMirroredRepeat};
  const int sizes[][2] = {{16, 16}, {32, 8}, {1, 64}, {12, 20}, {256, 2}, {7, 1}};
  int checked = 0;
  for (auto [w, h] : sizes)
    for (Filter f : {Filter::kNearest, Filter::kLinear})
      for (Wrap ws : wraps)
        for (Wrap wt : wraps)
          for (int base : {0, 1}) {
            Texture tex = chain(w, h, rng);
            tex.sampler.min_filter = tex.sampler.mag_filter = f;
            tex.sampler.wrap_s = ws;
            tex.sampler.wrap_t = wt;
            tex.sampler.base_level = base;
            alignas(64) float s[64], t[64], o[4][64];
            float* out[4] = {o[0], o[1], o[2], o[3]};
            for (int round = 0; round < 4; ++round) {
              int ox = int(rng() % 5) - 2, oy = int(rng() % 5) - 2;
              for (int l = 0; l < 64; ++l) {
                s[l] = lane_value(rng, -3.0f, 3.0f);
                t[l] = lane_value(rng, -3.0f, 3.0f);
              }
              texture::sample_2d_lanes(tex, s, t, ox, oy, out);
              ASSERT_TRUE(lanes_match(o, s, t, nullptr, ox, oy,
                                      [&](const texture::SampleRequest& r, float* want) { texture::sample_2d(tex, r, want); }))
                  << w << "x" << h << " filter " << int(f) << " wraps " << int(ws) << "," << int(wt) << " base " << base;
              ++checked;
            }
          }
  EXPECT_GT(checked, 800);
}

}  // namespace
}  // namespace fragcheck
