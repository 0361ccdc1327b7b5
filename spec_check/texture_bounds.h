// What a texture lookup may return when its coordinates are intervals: the hull of every
// texel any conforming filter could weigh. A filtered value is a convex combination of texels
// in the coordinates' footprint (one texel further for LINEAR), on any level the LOD may
// select, so the smallest and largest texel there bound it whatever the filter's weights and
// their precision. The LOD is not bounded from derivatives here: every level the sampler
// may read counts (sound, and tight when the sampler has no mipmaps).
#pragma once

#include <string>

#include "ir/module.h"
#include "reference/spec_bounds/interval.h"
#include "texture/sample.h"
#include "texture/texture.h"

namespace fragcheck::spec_check {

using reference::spec_bounds::Interval;

/// Operands of one lookup as intervals, in TexOp's order (coord has coord_count entries).
struct LookupOperands {
  Interval coord[4];
  Interval lod_or_bias;
};

/// The four results of `op` on `tex` (nullptr: no texture on the unit, which samples as an
/// incomplete texture). False with `why` for lookups bounded nowhere here (cube, 3D, array
/// and shadow lookups).
bool lookup_bounds(const texture::Texture* tex, const texture::TextureRules& rules, const ir::TexOp& op,
                   const LookupOperands& in, Interval out[4], std::string* why);

}  // namespace fragcheck::spec_check
