// What a texture conformance case says about its fragment shader: which lookups it writes
// straight to its output (conformance/cases/texture, docs/texture-conformance.md). The
// texture-reference engine evaluates exactly these lookups; the case runner reads the rest.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "texture/texel_format.h"

namespace fragcheck::engines {

/// A number the lookup takes (bias, explicit LOD, a gradient): literal values, or a uniform of
/// the scene ("u_bias", "u_lods[2]" for an array element), so that variants can change it.
struct LookupValue {
  std::string uniform;  // empty: `values` holds the literal
  int index = -1;       // array element, or -1
  std::vector<double> values;
};

/// The lookup applies to pixels whose `input` component lies in [ge, lt) (divergent control
/// flow: the shader picks a lookup per pixel with the same comparison, in fp32).
struct LookupCondition {
  std::string input;
  int component = 0;
  double ge = -1e300, lt = 1e300;
};

/// One lookup as the shader writes it: texture2D / texture / textureProj / textureLod /
/// textureGrad / textureOffset... on the fragment input `coord` taken as it is.
struct TextureLookup {
  enum class Lod { kImplicit, kBias, kLod, kGrad };
  std::string coord;  // fragment input holding the coordinate
  int proj = 0;       // 0, or 3 / 4: a projective lookup dividing by the 3rd / 4th component
  bool has_coord_add = false;
  LookupValue coord_add;  // the shader passes coord + this (added in fp32, as the shader does)
  Lod lod = Lod::kImplicit;
  LookupValue bias, lod_value, dpdx, dpdy;
  bool has_offset = false;
  std::array<int, 2> offset{0, 0};  // ES3 texel offset (textureOffset & co.)
  std::optional<LookupCondition> when;
};

struct TextureCaseSpec {
  std::string description;
  std::string sampler;
  texture::TextureTarget target = texture::TextureTarget::k2D;
  std::vector<TextureLookup> lookups;  // the first whose condition holds applies
  /// Non-empty: softpipe is known to follow another rule here (the reason, documented in
  /// docs/texture-conformance.md); its agreement is recorded but is not a pass criterion.
  std::string softpipe_differs;
  /// Completeness cases: the reference must return (0,0,0,1) on every pixel (kIncomplete) or
  /// not (kComplete), else the case fails: the case's texture is not what its name says.
  enum class Expect { kAny, kComplete, kIncomplete } expect = Expect::kAny;
};

}  // namespace fragcheck::engines
