// A texture lookup verifier after dEQP's tcuTexLookupVerifier (SPEC-NOTES B5): instead of
// demanding one exact colour, it accepts a result when some coordinate within the stated
// precision, some λ in the given range and some admissible filter weights give a colour within
// the threshold. 2D textures only for now.
//
// How the search is bounded (and where it is looser than dEQP):
// - Coordinates: c ± 2^(ilogb(c) + 1 - coord_bits) (an error in the last 24 - coord_bits bits of
//   a float-like coordinate, as dEQP's computeFloatingPointError), times the level size, then
//   ± 2^-uvw_bits (sub-texel fixed-point error), as computeNonNormalizedCoordBounds.
// - Texels: NEAREST tries every i in [⌊u_min⌋, ⌊u_max⌋] (likewise j); LINEAR tries every quad
//   i0 in [⌊u_min - ½⌋, ⌊u_max - ½⌋] with α restricted to the part of [0, 1] the range allows.
//   Wrapping uses ES3's texel-index form for both APIs: ES2's coordinate-form MIRRORED_REPEAT
//   differs from it only at exact texel boundaries, which a range of positive width (always, as
//   2^-uvw_bits > 0) straddles, so both texels are candidates either way.
// - Levels: magnification when lod_lo <= c (ES2's 0.5 rule included), minification when
//   lod_hi > c; *_MIPMAP_NEAREST tries each level from d(lod_lo) to d(lod_hi), also allowing
//   ES3 footnote 4's ⌊level_base + λ + ½⌋; *_MIPMAP_LINEAR tries each level pair whose λ
//   interval meets the range, with the blend factor restricted accordingly.
// - Weights: a bilinear (or trilinear) result is multilinear in α, β (and the level blend f),
//   so per channel its range over a box of weights is spanned by the box corners.
//   Within one level (NEAREST, LINEAR, *_MIPMAP_NEAREST) the weights of all channels are tied
//   together: the (α, β) box is searched by subdivision (a box whose per-channel range misses
//   the colour is dropped, a box whose centre matches proves validity), and only boxes 2^-8
//   of the admissible range wide fall back to the per-channel test. Across two levels
//   (*_MIPMAP_LINEAR) each level's colour range and the blend f are treated per channel, which
//   can accept a colour no single weight choice produces (dEQP searches correlated weights in
//   steps there). Neither ever rejects a colour that some admissible lookup produces.
#pragma once

#include <glm/glm.hpp>

#include "reference/texture/sampler.h"

namespace fragcheck::reference {

/// dEQP's LookupPrecision coordinate part.
struct CoordPrecision {
  int coord_bits = 22;  // accurate bits of the normalized coordinate (float-like, relative)
  int uvw_bits = 16;    // fixed-point bits of the texel-space coordinate u, v (absolute)
};

/// The λ_base range the specs allow for these derivatives (ES2 §3.7.7 and ES3 §3.8.10.1 let
/// ρ be any f with max(m_u, m_v) <= f <= m_u + m_v, m_u = max(|∂u/∂x|, |∂u/∂y|), likewise m_v;
/// the exact ρ of lambda_base_2d lies inside): [log2 max(m_u, m_v), log2(m_u + m_v)], on
/// level 0 (ES2) or level_base (ES3). Bias and min/max LOD are monotonic, so final_lambda of
/// each end gives the range for is_lookup_valid. Derivative errors are the caller's to add.
glm::dvec2 lambda_bounds_2d(const Texture2D& texture, const SamplerState& sampler, Api api,
                            glm::dvec2 dx, glm::dvec2 dy);

/// Whether `colour` is an admissible result of looking up `coord` in `texture` with final λ in
/// [lod_range.x, lod_range.y] (bias and min/max LOD already applied), each enabled channel
/// within `colour_threshold` (a channel with a negative threshold is ignored). `dref` is the
/// shadow reference when sampler.compare. Incomplete textures admit (0,0,0,1) only. Throws
/// std::invalid_argument for a non-finite coordinate, an empty or NaN LOD range, and when the
/// precision is so loose that more than 2^16 texel candidates would be tried per level.
bool is_lookup_valid(const Texture2D& texture, const SamplerState& sampler, Api api,
                     glm::dvec2 coord, const CoordPrecision& coord_precision,
                     glm::dvec2 lod_range, glm::dvec4 colour, glm::dvec4 colour_threshold,
                     double dref = 0.0);

}  // namespace fragcheck::reference
