// Texture sampling per the ES 2.0 / 3.0 equations (SPEC-NOTES B) for every target the shading
// languages sample (2D, 3D, cube, 2D array), the shadow forms and integer textures:
// - λ from derivatives (the exact formula, ES 2.0 eq. 3.12 / ES 3.0 eq. 3.20; cube maps on the
//   selected face's s, t by the quotient rule) plus the bias (clamped to ±MAX_TEXTURE_LOD_BIAS
//   in ES 3.0, eq. 3.17), clamped to [min_lod, max_lod] (eq. 3.18);
// - magnification/minification with the ES2 c = 0.5 threshold (ES 3.0: c = 0); level
//   selection for the four mipmapped min filters (ES 2.0 eq. 3.17-3.19 with ES 3.0's
//   level_base/q, §3.8.10.4); NEAREST and LINEAR within a level, the three wrap modes in ES 3.0's
//   texel-index form (table 3.22), 3D with wrap_r and trilinear weights (eq. 3.23);
// - cube face selection (table 3.21), per-face sampling with the s/t wraps (ES 2.0 §3.7.5) or
//   ES 3.0's seamless filtering (§3.8.10.1: LINEAR texels beyond an edge come from the
//   adjacent face, a corner texel is the mean of the other three);
// - 2D arrays: layer clamp(⌊r + 1/2⌋, 0, layers - 1), λ from s, t;
// - depth comparison per texel before filtering (ES 3.0 §3.8.16);
// - completeness (ES 2.0 §3.7.10/§3.8.2, ES 3.0 §3.8.13): incomplete textures sample
//   (0, 0, 0, 1) (integer lookups: the integers 0, 0, 0, 1).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "texture/texture.h"

namespace fragcheck::texture {

/// MAX_TEXTURE_LOD_BIAS, the ES 3.0 bias clamp (eq. 3.17): 16, what Mesa's llvmpipe and softpipe
/// report (ES 3.0 requires at least 2).
constexpr float kMaxTextureLodBias = 16.0f;

/// The rules of the API a draw follows (renderer.h Api), resolved once per draw.
struct TextureRules {
  bool es2_npot = false;        // ES 2.0 §3.8.2 (c): NPOT needs CLAMP_TO_EDGE and no mipmaps
  bool half_threshold = true;   // ES 2.0 §3.7.8 (and desktop GL): c = 0.5 for MAG LINEAR with
                                // a NEAREST_MIPMAP_* min filter; ES 3.0 §3.8.11 has c = 0
  bool seamless_cube = false;   // ES 3.0 §3.8.10.1 (desktop GL: only when enabled, never here)
  bool float_depth_unfilterable = false;  // ES 3.0 §3.8.13: RGBA32F and uncompared depth
                                          // textures need NEAREST filters
  float max_lod_bias = std::numeric_limits<float>::infinity();  // ES 2.0 has no bias clamp
};
TextureRules es2_rules();
TextureRules es3_rules();
TextureRules desktop_rules();  // GL 2.x-3.x as piglit's GLSL 1.10-1.30 tests use it

struct SampleRequest {
  float s = 0, t = 0, r = 0;  // cube maps: the direction (rx, ry, rz); 2D arrays: r = layer
  float lod = 0;  // λ' = λ_base + bias (or the explicit lod), before the [min_lod, max_lod] clamp
  float dref = 0;  // shadow lookups: the reference depth
  int offset_x = 0, offset_y = 0, offset_z = 0;
};

/// Everything a lookup on `tex` needs that does not depend on the lane, resolved once per
/// batch of lanes: completeness, the filters, the magnification threshold and the levels.
struct SamplePlan {
  const Texture* tex = nullptr;
  TextureTarget target = TextureTarget::k2D;
  TexelKind kind = TexelKind::kFloat;
  bool incomplete = false;  // every lookup samples (0, 0, 0, 1)
  bool needs_lod = true;    // false: one filter on level_base whatever λ is (the fast path)
  bool mipmapped = false;   // the min filter reads levels beyond level_base
  bool mag_linear = true, min_linear = true, mip_linear = false;  // mip_linear: *_MIPMAP_LINEAR
  bool compare = false;     // depth comparison (a depth format with a compare function)
  bool seamless = false;    // ES 3.0 cube filtering across faces
  CompareFunc compare_func = CompareFunc::kLequal;
  float c = 0;              // magnified when λ <= c
  int base = 0, q = 0;      // level_base and the last level a minified lookup may read
  float base_w = 0, base_h = 0, base_d = 0;  // level_base size: u = s * base_w for λ (eq. 3.19)
  float min_lod = -1000, max_lod = 1000;
  float max_lod_bias = std::numeric_limits<float>::infinity();
};
SamplePlan plan_sampling(const Texture& tex, const TextureRules& rules);
/// The older form: `es2` true = es2_rules(), false = desktop_rules() (no NPOT rule, c = 0.5).
SamplePlan plan_sampling(const Texture& tex, bool es2);

/// λ_base = log2(max(|d(u,v)/dx|, |d(u,v)/dy|)) with u = s * w, v = t * h (the exact formula,
/// ES 2.0 eq. 3.12), w x h the level_base size.
inline float rho_from_texel_gradients(float dudx, float dvdx, float dudy, float dvdy) {
  return std::max(std::sqrt(dudx * dudx + dvdx * dvdx), std::sqrt(dudy * dudy + dvdy * dvdy));
}
inline float lod_from_texel_gradients(float dudx, float dvdx, float dudy, float dvdy) {
  return std::log2(rho_from_texel_gradients(dudx, dvdx, dudy, dvdy));
}
inline float lod_from_gradients(const SamplePlan& p, float dsdx, float dtdx, float dsdy, float dtdy) {
  return lod_from_texel_gradients(dsdx * p.base_w, dtdx * p.base_h, dsdy * p.base_w, dtdy * p.base_h);
}
float lod_from_gradients(const Texture& tex, float dsdx, float dtdx, float dsdy, float dtdy);
/// 3D: ρ adds the ∂w terms, w = r * depth (ES 3.0 eq. 3.20).
float lod_from_gradients_3d(const SamplePlan& p, const float dx[3], const float dy[3]);
/// Cube: λ_base on the face `dir` selects, from the direction's derivatives: ∂s/∂x etc. of
/// s = ½(sc/|ma| + 1) by the quotient rule (the face held fixed), in level_base texels.
float lod_from_gradients_cube(const SamplePlan& p, const float dir[3], const float dx[3], const float dy[3]);
/// λ' from λ_base and the shader's bias: ES 3.0 eq. 3.17 clamps the bias to ±max_lod_bias.
inline float biased_lod(const SamplePlan& p, float lambda_base, float bias) {
  return lambda_base + std::min(std::max(bias, -p.max_lod_bias), p.max_lod_bias);
}

/// Cube face selection (ES 3.0 table 3.21): face index in GL order and the face's s, t.
/// Ties: x beats y beats z; a zero major coordinate counts as positive.
struct CubeCoord {
  int face = 0;
  float s = 0, t = 0;
};
CubeCoord select_cube_face(float rx, float ry, float rz);

/// One lookup on any target; (0, 0, 0, 1) when the plan says the texture is incomplete.
/// Integer textures return their components' bit patterns; shadow lookups (plan.compare)
/// return (result, 0, 0, 1).
void sample(const SamplePlan& plan, const SampleRequest& req, float out[4]);
/// The 2D form (the plan must be for a 2D texture).
void sample_2d(const SamplePlan& plan, const SampleRequest& req, float out[4]);
/// The same with the plan made here (desktop rules).
void sample_2d(const Texture& tex, const SampleRequest& req, float out[4]);
/// Whether the filter that applies at `lod` is LINEAR (the ES2 c = 0.5 threshold included).
bool linear_at(const Texture& tex, float lod);

/// All 64 lanes of one lookup on one 2D float texture whose filter does not depend on the LOD
/// (!plan.needs_lod): the same results as sample_2d per lane, with the wrap modes and the
/// filter resolved once instead of per lane.
void sample_2d_lanes(const Texture& tex, const float* s, const float* t, int offset_x, int offset_y,
                     float* const out[4]);
/// All 64 lanes of one lookup on one complete 2D float texture with per-lane λ' (`lod`): the
/// same results as sample_2d per lane, with the plan and the wrap modes resolved once.
void sample_2d_lod_lanes(const SamplePlan& plan, const float* s, const float* t, const float* lod, int offset_x,
                         int offset_y, float* const out[4]);

/// texelFetch (ES 3.0 §3.8.2 "texel fetches", GLSL ES 3.00 §8.8): integer texel coordinates
/// (x, y, and z = slice of a 3D texture or layer of a 2D array) on level level_base + lod.
/// The spec leaves a level outside level_base..q (q = the last level of a complete chain, or
/// level_base for a non-mipmapped min filter) and a coordinate outside the level undefined;
/// here both give (0, 0, 0, 0). An incomplete texture gives (0, 0, 0, 1).
void fetch_texel(const SamplePlan& plan, int x, int y, int z, int lod, float out[4]);

/// textureSize (GLSL ES 3.00 §8.8): the size of level level_base + lod, from level_base's size
/// halved lod times (at least 1): 2D and cube (w, h) (a cube face), 3D (w, h, d), 2D array
/// (w, h, layers). A negative lod counts as 0 (undefined in the spec).
void texture_size(const Texture& tex, int lod, int out[3]);

/// The value an incomplete texture (or an unbound unit) returns, for float or integer lookups.
void incomplete_value(TexelKind kind, float out[4]);

}  // namespace fragcheck::texture
