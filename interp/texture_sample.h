// 2D texture sampling per the ES 2.0 / 3.0 equations (SPEC-NOTES B): LOD from derivatives,
// magnification/minification with the ES2 c = 0.5 threshold, NEAREST and LINEAR filters and
// the three wrap modes. Mipmapped min filters sample level 0 until mip chains exist (texturing
// issue): NEAREST_MIPMAP_* as NEAREST, LINEAR_MIPMAP_* as LINEAR.
#pragma once

#include "interp/texture.h"

namespace fragcheck::interp {

struct SampleRequest {
  float s = 0, t = 0;
  float lod = 0;
  int offset_x = 0, offset_y = 0;
};

/// What a lookup on `tex` does with the current rules: sample (0, 0, 0, 1) because the texture
/// is incomplete, or filter, with or without needing the LOD to choose between filters.
struct SamplePlan {
  bool incomplete = false;
  bool needs_lod = true;
};
SamplePlan plan_sampling(const Texture2D& tex, bool es2_npot_rule);

/// λ = log2(max(|d(u,v)/dx|, |d(u,v)/dy|)) with u = s * width, v = t * height (the exact
/// formula, ES 2.0 eq. 3.12).
float lod_from_gradients(const Texture2D& tex, float dsdx, float dtdx, float dsdy, float dtdy);
void sample_2d(const Texture2D& tex, const SampleRequest& req, float out[4]);
/// The filter that applies at `lod` (the ES2 c = 0.5 magnification threshold included).
bool linear_at(const Texture2D& tex, float lod);
/// All 64 lanes of one lookup on one texture whose filter does not depend on the LOD (the
/// common case): the same results as sample_2d per lane, with the wrap modes and the filter
/// resolved once instead of per lane.
void sample_2d_lanes(const Texture2D& tex, const float* s, const float* t, int offset_x, int offset_y,
                     float* const out[4]);

/// texelFetch: integer coordinates, out of range gives 0 (ES 3.0 §3.8.2 leaves it undefined).
void fetch_texel(const Texture2D& tex, int x, int y, float out[4]);

}  // namespace fragcheck::interp
