// The exact texture oracle: a plain double-precision 2D sampler written from the OpenGL ES 2.0
// equations (§3.7.6 wrap, §3.7.7 filters, §3.7.8 magnification threshold, §3.8.2 incomplete
// textures), independently of interp/'s optimized sampler, so that the two can check each
// other. Clarity over speed: one texel at a time, no tables, no fixed point.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace fragcheck::reference {

/// How a level's texels are stored and what RGBA a texel reads as (ES 3.0 §3.8.3 table 3.15:
/// L -> (L,L,L,1), LA -> (L,L,L,A), A -> (0,0,0,A), RGB -> (R,G,B,1), depth D -> (D,0,0,1)).
enum class Format {
  kRgba8,           // 4 bytes, k/255
  kRgb8,            // 3 bytes
  kLuminance8,      // 1 byte
  kLuminanceAlpha8, // 2 bytes
  kAlpha8,          // 1 byte
  kSrgb8Alpha8,     // 4 bytes, RGB sRGB-decoded (ES 3.0 §3.8.15 eq. 3.24) before filtering
  kRgba16f,         // 4 floats in `floats`, each exactly a binary16 value (else invalid_argument)
  kRgba32f,         // 4 floats in `floats`
  kDepth32f,        // 1 float in `floats`: the depth used by shadow comparison
};

/// One mip level, row-major, row 0 = t near 0 (GL's order, as glTexImage2D); for 3D textures
/// and 2D arrays `depth` slices follow each other (slice k starts at texel k*width*height).
/// The 8-bit formats keep their bytes in `rgba8` (the name predates the other formats: it
/// holds 1-4 bytes per texel as Format says); the float formats use `floats` instead.
struct TextureLevel {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba8;  // width * height * depth * bytes per texel
  Format format = Format::kRgba8;
  std::vector<float> floats{}; // width * height * depth * floats per texel
  int depth = 1;
};

/// A 2D texture with its levels given explicitly, level 0 first.
struct Texture2D {
  std::vector<TextureLevel> levels;
};

enum class Filter {
  kNearest,
  kLinear,
  kNearestMipmapNearest,
  kLinearMipmapNearest,
  kNearestMipmapLinear,
  kLinearMipmapLinear,
};

enum class Wrap { kRepeat, kClampToEdge, kMirroredRepeat };

/// Filters and wraps as glTexParameteri sets them. The defaults are those of GlTexture in
/// reference/gl_renderer.h (LINEAR/LINEAR/REPEAT), not GL's NEAREST_MIPMAP_LINEAR minification
/// default, so that a default-constructed sampler on a single-level texture is complete.
struct SamplerParams {
  Filter min = Filter::kLinear;
  Filter mag = Filter::kLinear;
  Wrap s = Wrap::kRepeat;
  Wrap t = Wrap::kRepeat;
};

/// Samples `texture` at normalized coordinates `uv` (s, t), in double, texels converted as
/// k/255. `lod` is the level of detail λ the caller computed (the oracle has no derivatives):
/// λ <= c (ES2 §3.7.8: c = 0.5 for MAG=LINEAR with MIN=NEAREST_MIPMAP_*, else 0) magnifies with
/// the mag filter; otherwise the texture is minified, and minification for now reads level 0
/// with the non-mipmap part of the min filter (NEAREST for NEAREST_MIPMAP_*, LINEAR for
/// LINEAR_MIPMAP_*). Mipmapped sampling, other formats and ES3 rules: sample_2d (sampler.h).
/// An incomplete texture per ES2 §3.8.2 (no or empty level 0, NPOT with a wrap other than
/// CLAMP_TO_EDGE or a mipmapped min filter, a mipmapped min filter on an incomplete chain)
/// samples (0,0,0,1).
/// Throws std::invalid_argument for malformed data (texel count != width*height*4) and for a
/// mipmap filter given as the mag filter (GL's INVALID_ENUM).
glm::dvec4 sample_level0(const Texture2D& texture, const SamplerParams& params, glm::dvec2 uv,
                         double lod = 0.0);

}  // namespace fragcheck::reference
