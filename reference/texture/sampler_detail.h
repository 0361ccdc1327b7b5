// Internal pieces of the exact sampler shared by its 2D, cube, array/3D and verifier parts
// (reference/texture/*.cpp only; not part of the public API).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "reference/texture/sampler.h"

namespace fragcheck::reference::detail {

// ES2 §3.8.2 / ES3 §3.8.13: what an incomplete texture returns to the shader.
inline constexpr glm::dvec4 kIncompleteTextureColor{0.0, 0.0, 0.0, 1.0};
// GL leaves non-finite coordinates undefined; NaN keeps that visible.
inline const glm::dvec4 kUndefinedColor{std::numeric_limits<double>::quiet_NaN()};

// One lookup's fixed inputs: the API whose rules apply, the sampler and the shadow reference.
struct Lookup {
  Api api;
  const SamplerState* sampler;
  double dref;
};

bool is_mipmapped(Filter filter);
// The filter applied within one level: the first word of the GL name.
Filter within_level_filter(Filter filter);
int bytes_per_texel(Format format);
int floats_per_texel(Format format);
// Throws std::invalid_argument when the texel storage does not match size and format.
void check_level(const TextureLevel& level, std::size_t index);
// Throws for a mipmap mag filter, ES3-only state under ES2 and negative levels.
void check_state(const SamplerState& sampler, Api api);
int floor_log2(int n);
int base_level(const SamplerState& sampler, Api api);
// ES2 §3.7.8: whether c = 0.5.
bool half_threshold(const SamplerState& sampler, Api api);
bool format_filterable(Format format, const SamplerState& sampler, Api api);
// ES2 §3.7.6 mirror(f) on the normalized coordinate.
double mirror_normalized(double f);
// The coordinate transform applied before scaling to texels (ES2 MIRRORED_REPEAT only).
double pre_wrap(double coordinate, Wrap wrap, Api api);
// The texel-index wrap (ES3 table 3.22; ES2's REPEAT/CLAMP equivalents; ES2 mirrored = clamp
// after pre_wrap). `index` is an integer held in double.
int wrap_index(double index, int size, Wrap wrap, Api api);
// texel_rgba, with shadow comparison applied when the sampler compares.
glm::dvec4 fetch(const Lookup& lookup, const TextureLevel& level, int i, int j, int k);
// NEAREST or LINEAR within one level of a 2D texture (slice `slice` of an array level).
glm::dvec4 sample_level_2d(const Lookup& lookup, const TextureLevel& level, Filter filter,
                           glm::dvec2 st, int slice);
// q: the last level used by mipmapping (ES2 §3.7.7; ES3 §3.8.10.4 with max_level).
int last_level_2d(const std::vector<TextureLevel>& levels, const SamplerState& sampler, Api api);
// Completeness of a 2D-like level chain (2D, a cube face, a 2D array: depth must match).
bool levels_complete_2d(const std::vector<TextureLevel>& levels, const SamplerState& sampler,
                        Api api);

}  // namespace fragcheck::reference::detail
