// Texture targets and texel formats as scenes name them, with each format's storage layout.
// Texels travel from the scene to every engine as the bytes glTexImage* would receive
// (`TexelFormatInfo` says how to read them), so the interpreter, the reference sampler and the
// Mesa renderer all start from the same numbers. Nothing here depends on the rest of interp/.
#pragma once

#include <cstdint>
#include <string>

namespace fragcheck::texture {

/// GL texture targets the ES 2.0 / 3.0 shading languages sample.
enum class TextureTarget : uint8_t { k2D, k3D, kCube, k2DArray };

/// The formats a scene may give (ES 3.0 §3.8.3 tables 3.2/3.13 for the sized ones; ES 2.0's
/// unsized LUMINANCE, LUMINANCE_ALPHA, ALPHA, RGB, RGBA).
enum class TexelFormat : uint8_t {
  kRgba8,           // 4 x uint8, k/255
  kRgb8,            // 3 x uint8, alpha 1
  kLuminance8,      // 1 x uint8 -> (L, L, L, 1)
  kLuminanceAlpha8, // 2 x uint8 -> (L, L, L, A)
  kAlpha8,          // 1 x uint8 -> (0, 0, 0, A)
  kSrgb8Alpha8,     // 4 x uint8, RGB decoded from sRGB before filtering (ES 3.0 §3.8.15)
  kRgba16f,         // 4 x binary16 (stored as their 16-bit patterns)
  kRgba32f,         // 4 x binary32 (not filterable in ES 3.0: LINEAR filters make it incomplete)
  kRgba8i,          // 4 x int8, for isampler*
  kRgba8ui,         // 4 x uint8, for usampler*
  kRgba32i,         // 4 x int32
  kRgba32ui,        // 4 x uint32
  kDepth32f,        // 1 x binary32 depth -> (D, 0, 0, 1); shadow samplers compare against it
};

/// What a sampler reads from a format: normalized/float values, or signed/unsigned integers.
enum class TexelKind : uint8_t { kFloat, kInt, kUint };

struct TexelFormatInfo {
  const char* name;          // as scenes spell it: "rgba8", "luminance_alpha", "rgba16f", ...
  int components;            // stored components per texel (1..4)
  int component_bytes;       // 1, 2 or 4
  TexelKind kind;
  bool is_float_storage;     // binary16/binary32 storage (else integers, normalized or not)
  bool normalized;           // UNORM8: k / 255
  bool srgb;
  bool depth;
  bool filterable;           // ES 3.0 table 3.13 "texture-filterable"
  int bytes_per_texel() const { return components * component_bytes; }
};

const TexelFormatInfo& format_info(TexelFormat f);
/// Parses a scene's format name (the `name` column, or the GL_ spelling); false if unknown.
bool parse_texel_format(const std::string& name, TexelFormat* out);
bool parse_texture_target(const std::string& name, TextureTarget* out);  // "2d", "3d", "cube", "2d_array"
const char* target_name(TextureTarget t);

/// Cube faces in GL's order (TEXTURE_CUBE_MAP_POSITIVE_X + i): +X, -X, +Y, -Y, +Z, -Z.
constexpr int kCubeFaces = 6;

}  // namespace fragcheck::texture
