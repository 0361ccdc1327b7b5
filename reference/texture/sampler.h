// The exact texture sampler in double: mipmapped 2D sampling with level selection, LOD from
// derivatives, completeness per API, every texel format of sampler2d.h's Format, and shadow
// comparison, written from the OpenGL ES 2.0.25 (§3.7.6-3.7.10, §3.8.2) and ES 3.0.6
// (§3.8.10-3.8.16) equations independently of interp/'s optimized sampler, so that the two
// can check each other. Clarity over speed: one texel at a time, no tables, no fixed point.
//
// Where the two APIs differ this follows each one's own text:
// - Wrap (ES2 §3.7.6 vs ES3 table 3.22): ES2 wraps the normalized coordinate (REPEAT frac(s),
//   CLAMP_TO_EDGE clamp to [1/2N, 1-1/2N], MIRRORED_REPEAT mirror(s) then clamp); ES3 wraps
//   integer texel indices. REPEAT and CLAMP_TO_EDGE select the same texels and weights either
//   way (in exact arithmetic), so both use the index form. MIRRORED_REPEAT differs under
//   NEAREST at exact texel boundaries inside odd periods: ES2's mirror(s)*N floors to N-k
//   where ES3's index form gives N-1-k (e.g. N=4, s=1.25: ES2 texel 3, ES3 texel 2). LINEAR
//   gives the same colour in both.
// - Magnification threshold: ES2 §3.7.8 c = 0.5 for MAG=LINEAR with MIN=NEAREST_MIPMAP_*,
//   else 0; ES3 §3.8.11 magnifies when λ <= 0 whatever the filters.
// - LOD scale and mip chain: ES2 uses level 0; ES3 uses level_base, and levels run from
//   level_base to q = min(level_base + floor(log2(max size)), max_level) (§3.8.10.4).
// - Completeness: ES2 §3.8.2 (NPOT needs CLAMP_TO_EDGE and a non-mipmapped min filter); ES3
//   §3.8.13 (any size; RGBA32F is not filterable, depth without comparison is not filterable).
// - ES2 has no TEXTURE_MIN_LOD/MAX_LOD/BASE_LEVEL/MAX_LEVEL nor shadow comparison: under
//   Api::kGles2 those SamplerState fields must keep their defaults (std::invalid_argument).
#pragma once

#include <glm/glm.hpp>
#include <limits>

#include "reference/texture/sampler2d.h"

namespace fragcheck::reference {

enum class Api { kGles2, kGles3 };

/// ES 3.0 §3.8.16 table 3.20: TEXTURE_COMPARE_FUNC values.
enum class CompareFunc { kLequal, kGequal, kLess, kGreater, kEqual, kNotequal, kAlways, kNever };

/// Sampler state as glTexParameter / glSamplerParameter set it, with GL's defaults (ES2
/// §3.7.12, ES3 §3.8.14 table 6.10): NEAREST_MIPMAP_LINEAR / LINEAR / REPEAT.
struct SamplerState {
  Filter min = Filter::kNearestMipmapLinear;
  Filter mag = Filter::kLinear;
  Wrap s = Wrap::kRepeat, t = Wrap::kRepeat, r = Wrap::kRepeat;
  double min_lod = -1000, max_lod = 1000;
  int base_level = 0, max_level = 1000;
  bool compare = false;  // TEXTURE_COMPARE_MODE = COMPARE_REF_TO_TEXTURE (ES3 only)
  CompareFunc compare_func = CompareFunc::kLequal;
};

/// The same sampler as SamplerParams describes, with the other fields at their defaults.
SamplerState to_sampler_state(const SamplerParams& params);

/// The mip levels a lookup at λ reads and how it blends them (ES2 §3.7.7-3.7.8 eqs. 3.17-3.19,
/// ES3 §3.8.10.4 and §3.8.11): magnified lookups read level_base with the mag filter; minified
/// ones read d1 (and d2 with weight `blend`) with the within-level part of the min filter.
struct LevelSelection {
  bool magnified = false;
  int d1 = 0, d2 = 0;
  double blend = 0.0;  // weight of d2: frac(λ) for *_MIPMAP_LINEAR below q, else 0
};

/// Level selection for a texture whose usable levels are level_base..q. *_MIPMAP_NEAREST uses
/// ES2 eq. 3.17 / ES3 §3.8.10.4: d = level_base for λ <= 1/2, ⌈level_base + λ + 1/2⌉ - 1 up to
/// q + 1/2, else q (not footnote 4's permitted ⌊level_base + λ + 1/2⌋, which differs only at
/// exact half-integers).
LevelSelection select_levels(const SamplerState& sampler, Api api, int level_base, int q,
                             double lambda);

/// ES2 §3.7.10 + §3.8.2 (a)-(c), or ES3 §3.8.13, for this sampler: whether sampling reads the
/// texture (true) or returns (0,0,0,1). Throws std::invalid_argument for malformed levels
/// (texel count not matching size and format).
bool is_complete_2d(const Texture2D& texture, const SamplerState& sampler, Api api);

/// The RGBA a texel reads as, after the format's expansion (sampler2d.h Format) and, for
/// SRGB8_ALPHA8, the sRGB decode of R, G, B (ES 3.0 §3.8.15 eq. 3.24). `k` is the slice.
/// Throws std::out_of_range outside the level; the storage size itself is checked by the
/// is_complete_* functions (and so by every sample_* call), not here.
glm::dvec4 texel_rgba(const TextureLevel& level, int i, int j, int k = 0);

/// ES 3.0 eq. 3.24: c_l = c_s / 12.92 for c_s <= 0.04045, else ((c_s + 0.055) / 1.055)^2.4.
double srgb_to_linear(double c);

/// λ_base = log2 ρ, ρ = max(sqrt((∂u/∂x)² + (∂v/∂x)²), sqrt((∂u/∂y)² + (∂v/∂y)²)) (ES2 eqs.
/// 3.11-3.12, ES3 eqs. 3.16, 3.20 without w), u = s * width and v = t * height of level 0
/// (ES2) or level_base (ES3); `dx` = (∂s/∂x, ∂t/∂x), `dy` likewise. Zero derivatives give -inf.
double lambda_base_2d(const Texture2D& texture, const SamplerState& sampler, Api api,
                      glm::dvec2 dx, glm::dvec2 dy);

/// λ from λ_base and the shader's bias: ES2 (GLSL ES 1.00 §8.7) adds the bias with no clamp;
/// ES3 eqs. 3.17-3.18 clamp the bias to [-max_lod_bias, max_lod_bias] (MAX_TEXTURE_LOD_BIAS,
/// implementation-defined, at least 2) and the sum to [min_lod, max_lod].
double final_lambda(double lambda_base, double bias, const SamplerState& sampler, Api api,
                    double max_lod_bias = std::numeric_limits<double>::infinity());

/// Samples at normalized (s, t) with the final λ. `dref` is the reference depth for shadow
/// comparison (ignored unless sampler.compare): each texel's depth D_t is replaced by the
/// comparison result (1 or 0) before filtering (ES3 §3.8.16), and the lookup returns
/// (r, 0, 0, 1); GLSL ES 3.00 shadow lookups return r alone. Incomplete textures return
/// (0,0,0,1); non-finite coordinates return NaN (GL leaves them undefined).
glm::dvec4 sample_2d(const Texture2D& texture, const SamplerState& sampler, Api api,
                     glm::dvec2 st, double lambda, double dref = 0.0);

/// sample_2d with λ = final_lambda(lambda_base_2d(dx, dy), bias).
glm::dvec4 sample_2d_grad(const Texture2D& texture, const SamplerState& sampler, Api api,
                          glm::dvec2 st, glm::dvec2 dx, glm::dvec2 dy, double bias = 0.0,
                          double dref = 0.0);

/// ES3 §3.8.16: the comparison result for reference `dref` and texel depth `texel_depth`
/// (1 when `dref OP texel_depth` holds, e.g. LEQUAL: dref <= D_t).
double compare_depth(CompareFunc func, double dref, double texel_depth);

}  // namespace fragcheck::reference
