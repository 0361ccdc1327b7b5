// 2D texture sampling per the ES 2.0 / 3.0 equations (SPEC-NOTES B): λ from derivatives (the
// exact formula) plus bias, clamped to [min_lod, max_lod]; magnification/minification with the
// ES2 c = 0.5 threshold; level selection for the four mipmapped min filters (ES 2.0 eq.
// 3.17-3.19 with ES 3.0's level_base/q, §3.8.10.4); NEAREST and LINEAR filters on a level and
// the three wrap modes; texture completeness (ES 2.0 §3.7.10/§3.8.2, ES 3.0 §3.8.13).
#pragma once

#include <algorithm>
#include <cmath>

#include "interp/texture.h"

namespace fragcheck::interp {

struct SampleRequest {
  float s = 0, t = 0;
  float lod = 0;  // λ' = λ_base + bias (or the explicit lod), before the [min_lod, max_lod] clamp
  int offset_x = 0, offset_y = 0;
};

/// Everything a lookup on `tex` needs that does not depend on the lane, resolved once per
/// batch of lanes: completeness, the filters, the magnification threshold and the levels.
struct SamplePlan {
  const Texture2D* tex = nullptr;
  bool incomplete = false;  // every lookup samples (0, 0, 0, 1)
  bool needs_lod = true;    // false: one filter on level_base whatever λ is (the fast path)
  bool mipmapped = false;   // the min filter reads levels beyond level_base
  bool mag_linear = true, min_linear = true, mip_linear = false;  // mip_linear: *_MIPMAP_LINEAR
  float c = 0;              // magnified when λ <= c
  int base = 0, q = 0;      // level_base and the last level a minified lookup may read
  float base_w = 0, base_h = 0;  // level_base size: u = s * base_w for λ (ES 3.0 eq. 3.19)
  float min_lod = -1000, max_lod = 1000;
};
/// `es2_npot_rule`: apply ES 2.0 §3.8.2 (c) (NPOT textures need CLAMP_TO_EDGE and a
/// non-mipmapped min filter). Mipmap completeness (levels base..q present with the halving
/// sizes) applies in every API.
SamplePlan plan_sampling(const Texture2D& tex, bool es2_npot_rule);

/// λ_base = log2(max(|d(u,v)/dx|, |d(u,v)/dy|)) with u = s * w, v = t * h (the exact formula,
/// ES 2.0 eq. 3.12), w x h the level_base size.
inline float lod_from_texel_gradients(float dudx, float dvdx, float dudy, float dvdy) {
  float rho = std::max(std::sqrt(dudx * dudx + dvdx * dvdx), std::sqrt(dudy * dudy + dvdy * dvdy));
  return std::log2(rho);
}
inline float lod_from_gradients(const SamplePlan& p, float dsdx, float dtdx, float dsdy, float dtdy) {
  return lod_from_texel_gradients(dsdx * p.base_w, dtdx * p.base_h, dsdy * p.base_w, dtdy * p.base_h);
}
float lod_from_gradients(const Texture2D& tex, float dsdx, float dtdx, float dsdy, float dtdy);

/// One lookup; (0, 0, 0, 1) when the plan says the texture is incomplete.
void sample_2d(const SamplePlan& plan, const SampleRequest& req, float out[4]);
/// The same with the plan made here (no ES2 NPOT rule).
void sample_2d(const Texture2D& tex, const SampleRequest& req, float out[4]);
/// Whether the filter that applies at `lod` is LINEAR (the ES2 c = 0.5 threshold included).
bool linear_at(const Texture2D& tex, float lod);

/// All 64 lanes of one lookup on one texture whose filter does not depend on the LOD (the
/// common case: !plan.needs_lod): the same results as sample_2d per lane, with the wrap modes
/// and the filter resolved once instead of per lane.
void sample_2d_lanes(const Texture2D& tex, const float* s, const float* t, int offset_x, int offset_y,
                     float* const out[4]);
/// All 64 lanes of one lookup on one complete texture with per-lane λ' (`lod`): the same
/// results as sample_2d per lane, with the plan and the wrap modes resolved once.
void sample_2d_lod_lanes(const SamplePlan& plan, const float* s, const float* t, const float* lod, int offset_x,
                         int offset_y, float* const out[4]);

/// texelFetch on level 0: integer coordinates, out of range gives 0 (ES 3.0 §3.8.2 leaves it
/// undefined).
void fetch_texel(const Texture2D& tex, int x, int y, float out[4]);

}  // namespace fragcheck::interp
