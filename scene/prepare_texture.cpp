#include "scene/prepare_texture.h"

#include <algorithm>

#include "scene/image_io.h"
#include "texture/mipmap.h"

namespace fragcheck::scene {

using texture::TexelFormat;
using texture::TexelKind;
using texture::TextureTarget;

namespace {

/// Chris Wellons' "lowbias32" integer hash: a fixed, well-mixed function of 32 bits.
uint32_t mix32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

int slices_at(TextureTarget target, int depth0, int level) {
  if (target == TextureTarget::kCube) return texture::kCubeFaces;
  if (target == TextureTarget::k3D) return std::max(1, depth0 >> level);
  return depth0;  // 2d: 1; 2d_array: the layer count stays
}

/// A pattern's 8-bit code (0..255) as the value a format stores (docs/scene-format.md): UNORM8
/// and 8-bit unsigned formats the code itself, rgba8i code - 128, 32-bit integers spread over
/// their whole range, float formats code / 255 * 1.5 - 0.25 (in [-0.25, 1.25], not integers),
/// depth code / 255.
double code_value(TexelFormat f, int code) {
  const texture::TexelFormatInfo& fi = texture::format_info(f);
  if (fi.normalized) return code;
  if (fi.depth) return code / 255.0;
  if (fi.kind == TexelKind::kFloat) return code / 255.0 * 1.5 - 0.25;
  if (fi.component_bytes == 1) return fi.kind == TexelKind::kInt ? code - 128 : code;
  return fi.kind == TexelKind::kInt ? (code - 128) * 16777216.0 + code : code * 16777216.0 + code;
}

/// The `numbered` pattern: each texel's components encode (x, y, slice, level) exactly.
double numbered_value(TexelFormat f, int k, int x, int y, int z, int level, int w, int h, int d) {
  const texture::TexelFormatInfo& fi = texture::format_info(f);
  const int c[4] = {x, y, z, level};
  if (fi.depth) return ((double(z) * h + y) * w + x + 0.5) / (double(w) * h * d);
  if (fi.kind == TexelKind::kFloat && !fi.normalized) {
    static const double kFrac[4] = {0.5, 0.25, 0.125, 0.0625};
    return c[k] + kFrac[k];
  }
  if (fi.component_bytes == 1) {
    int code = k == 3 ? 255 - (level & 255) : (c[k] & 255);
    return fi.kind == TexelKind::kInt ? code - 128 : code;
  }
  double v = c[k] + 1000000.0 * (k + 1);
  return fi.kind == TexelKind::kInt ? -v : v;
}

}  // namespace

std::vector<PreparedLevel> pattern_levels(const TexturePattern& p, TextureTarget target, TexelFormat format) {
  const texture::TexelFormatInfo& fi = texture::format_info(format);
  int count = p.levels;
  if (count <= 0) {  // the full chain
    count = 1;
    for (int m = std::max({p.width, p.height, target == TextureTarget::k3D ? p.depth : 1}); m > 1; m /= 2) ++count;
  }
  const int slices0 = target == TextureTarget::k3D || target == TextureTarget::k2DArray ? p.depth : 1;
  std::vector<PreparedLevel> out;
  for (int level = 0; level < count; ++level) {
    PreparedLevel l;
    l.width = std::max(1, p.width >> level);
    l.height = std::max(1, p.height >> level);
    l.depth = slices_at(target, slices0, level);
    l.data.assign(size_t(l.width) * l.height * l.depth * size_t(fi.bytes_per_texel()), 0);
    for (int z = 0; z < l.depth; ++z)
      for (int y = 0; y < l.height; ++y)
        for (int x = 0; x < l.width; ++x) {
          uint8_t* texel = &l.data[((size_t(z) * l.height + y) * l.width + x) * size_t(fi.bytes_per_texel())];
          int code[4] = {0, 0, 0, 255};
          switch (p.kind) {
            case TexturePattern::Kind::kChecker: {
              // Texel parity (with the slice's in 3D arrays and faces too); the colour pair
              // tells every level of a chain (at most 13) and slices/faces/layers (mod 8) apart.
              int a = level % 13, q = z % 8;
              bool on = (x + y + z) % 2 == 0;
              code[0] = on ? 255 : 0;
              code[1] = on ? 19 * a : 255 - 19 * a;
              code[2] = on ? 36 * q : 255 - 36 * q;
              break;
            }
            case TexturePattern::Kind::kGradient:
              code[0] = l.width > 1 ? 255 * x / (l.width - 1) : 0;
              code[1] = l.height > 1 ? 255 * y / (l.height - 1) : 0;
              code[2] = l.depth > 1 ? 255 * z / (l.depth - 1) : 0;
              break;
            case TexturePattern::Kind::kNoise:
              for (int k = 0; k < 4; ++k) {
                uint32_t hsh = mix32(p.seed);
                for (uint32_t v : {uint32_t(level), uint32_t(z), uint32_t(x), uint32_t(y), uint32_t(k)})
                  hsh = mix32(hsh ^ v);
                code[k] = int(hsh >> 24);
              }
              break;
            case TexturePattern::Kind::kNumbered: break;
          }
          // A format with fewer components stores the pattern's first ones (luminance and
          // alpha: R; luminance_alpha: R, G; depth: R).
          for (int k = 0; k < fi.components; ++k) {
            double v = p.kind == TexturePattern::Kind::kNumbered
                           ? numbered_value(format, k, x, y, z, level, l.width, l.height, l.depth)
                           : code_value(format, code[k]);
            texture::store_component(format, texel, k, v);
          }
        }
    out.push_back(std::move(l));
  }
  return out;
}

bool texture_fits_sampler(const SamplerBinding& b, const ir::Type& type, std::string* why, std::string* key) {
  static const TextureTarget kDims[] = {TextureTarget::k2D, TextureTarget::k3D, TextureTarget::kCube,
                                        TextureTarget::k2DArray};
  TextureTarget wanted = kDims[int(type.sampler_dim)];
  const texture::TexelFormatInfo& fi = texture::format_info(b.format);
  std::string tname = type.str();
  std::string sampler = "'" + b.name + "' is " + (tname[0] == 'i' || tname[0] == 'u' ? "an " : "a ") + tname;
  if (b.target != wanted) {
    *key = "target";
    *why = sampler + ", which samples a \"target\": \"" + texture::target_name(wanted) + "\" texture, not " +
           texture::target_name(b.target);
    return false;
  }
  TexelKind kind = type.scalar == ir::ScalarType::kInt    ? TexelKind::kInt
                   : type.scalar == ir::ScalarType::kUint ? TexelKind::kUint
                                                          : TexelKind::kFloat;
  // ES 3.0 §3.8.13 / GLSL ES 3.00 §8.8: an isampler needs a signed integer format, a usampler
  // an unsigned one, a float sampler a normalized, float or depth format; anything else gives
  // undefined results.
  if (fi.kind != kind) {
    static const char* kKinds[] = {"a float, normalized or depth", "a signed integer", "an unsigned integer"};
    *key = "format";
    *why = sampler + ", which reads " + kKinds[int(kind)] + " format, not " + fi.name;
    return false;
  }
  // GLSL ES 3.00 §8.8: a shadow lookup on a texture without comparison, or a non-shadow
  // lookup on one with it, is undefined, so neither can be checked against anything.
  if (type.sampler_shadow && !fi.depth) {
    *key = "format";
    *why = sampler + ", which compares depths: it needs \"format\": \"depth32f\", not " + fi.name;
    return false;
  }
  if (type.sampler_shadow && !b.state.compare) {
    *key = "compare";
    *why = sampler + " and needs \"compare\" (lequal, gequal, less, greater, equal, notequal, always, never): "
                     "a shadow lookup without depth comparison is undefined (GLSL ES 3.00 §8.8)";
    return false;
  }
  if (!type.sampler_shadow && b.state.compare) {
    *key = "compare";
    *why = sampler + ", not a shadow sampler: a lookup with depth comparison on it is undefined (GLSL ES 3.00 §8.8)";
    return false;
  }
  return true;
}

namespace {

class TextureBuilder {
 public:
  TextureBuilder(detail::SceneErrors& err, const SamplerBinding& b, PreparedTexture* t)
      : err_(err), b_(b), t_(t) {}

  bool build() {
    bool explicit_levels = false;
    if (b_.source == SamplerBinding::Source::kPattern) {
      t_->levels = pattern_levels(b_.pattern, b_.target, b_.format);
      explicit_levels = b_.pattern.levels_given;
    } else if (!load_files(&explicit_levels)) {
      return false;
    }
    if (!check_chain()) return false;
    const texture::Filter min = b_.state.min_filter;
    bool mipmapped = min != texture::Filter::kNearest && min != texture::Filter::kLinear;
    if (mipmapped && !explicit_levels) {
      // ES 3.0 §3.8.9: GenerateMipmap on an integer format is INVALID_OPERATION.
      if (!texture::can_generate_mipmaps(b_.format)) {
        error("min_filter", std::string("the mipmapped min filter needs levels, and ") +
                                texture::format_info(b_.format).name +
                                " levels cannot be generated (ES 3.0 §3.8.9); give \"levels\" (or a pattern's "
                                "\"levels\") or a non-mipmapped min filter");
        return false;
      }
      const PreparedLevel& l0 = t_->levels[0];
      for (texture::MipLevel& m : texture::generate_mipmaps(b_.format, b_.target, l0.width, l0.height, l0.depth, l0.data.data()))
        t_->levels.push_back({m.width, m.height, std::move(m.data), m.depth});
    }
    return true;
  }

 private:
  void error(const std::string& key, const std::string& msg) {
    err_.error({"samplers", b_.name, key}, b_.field + "." + key + ": " + msg);
  }
  /// `file`: the scene's spelling of the file concerned, so the line is that file's.
  void error_at(const std::string& key, const std::string& field, const std::string& msg,
                const std::string& file = "") {
    err_.error({"samplers", b_.name, key, file}, field + ": " + msg);
  }
  static std::string size_str(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

  bool load_files(bool* explicit_levels) {
    const char* key = b_.source == SamplerBinding::Source::kImage   ? "image"
                      : b_.source == SamplerBinding::Source::kFaces ? "faces"
                      : b_.source == SamplerBinding::Source::kLayers ? "layers"
                                                                     : "levels";
    static const char* kFaceNames[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    const bool cube = b_.target == TextureTarget::kCube;
    uint64_t texels = 0;
    for (const TextureLevelFiles& lf : b_.levels) {
      PreparedLevel level;
      level.depth = int(lf.files.size());
      for (size_t f = 0; f < lf.files.size(); ++f) {
        std::vector<ImageLevel> got;
        std::string why;
        // Only a lone 2D image file may carry the whole chain.
        bool all = b_.source == SamplerBinding::Source::kImage;
        const std::string& name = lf.names[f];
        if (!load_image_levels(lf.files[f], b_.format, all, &got, &why)) {
          error_at(key, lf.field, why, name);
          return false;
        }
        std::string which = cube ? std::string("face ") + std::to_string(f) + " (" + kFaceNames[f] + ")"
                                 : "layer " + std::to_string(f);
        const ImageLevel& g = got[0];
        if (cube && g.width != g.height) {
          error_at(key, lf.field, which + " '" + lf.files[f] + "' is " + size_str(g.width, g.height) +
                                      "; cube faces must be square", name);
          return false;
        }
        if (f == 0) {
          level.width = g.width;
          level.height = g.height;
        } else if (g.width != level.width || g.height != level.height) {
          error_at(key, lf.field, which + " '" + lf.files[f] + "' is " + size_str(g.width, g.height) + ", not " +
                                      size_str(level.width, level.height) + " as the first", name);
          return false;
        }
        texels += uint64_t(g.width) * uint64_t(g.height);
        if (t_->levels.empty() && texels > detail::kMaxTexels) {
          error_at(key, lf.field, "level 0 has more than " + std::to_string(detail::kMaxTexels) + " texels");
          return false;
        }
        level.data.insert(level.data.end(), g.data.begin(), g.data.end());
        if (got.size() > 1) {  // a multi-level file: its levels are the scene's own
          *explicit_levels = true;
          t_->levels.push_back(std::move(level));
          for (size_t i = 1; i < got.size(); ++i) t_->levels.push_back({got[i].width, got[i].height, std::move(got[i].data), 1});
          return true;
        }
      }
      t_->levels.push_back(std::move(level));
    }
    if (b_.source == SamplerBinding::Source::kLevels) *explicit_levels = true;
    return true;
  }

  /// Every level at its size in the chain (ES 3.0 §3.8.13 completeness; a scene's own level of
  /// another size is an error rather than a texture no lookup could use). A short chain is fine.
  bool check_chain() {
    const PreparedLevel& l0 = t_->levels[0];
    const bool is_3d = b_.target == TextureTarget::k3D;
    for (size_t i = 1; i < t_->levels.size(); ++i) {
      const PreparedLevel& l = t_->levels[i];
      int w = std::max(1, l0.width >> i), h = std::max(1, l0.height >> i);
      int d = is_3d ? std::max(1, l0.depth >> i) : l0.depth;
      if (l.width == w && l.height == h && l.depth == d) continue;
      std::string got = size_str(l.width, l.height), want = size_str(w, h);
      if (b_.target != TextureTarget::k2D && b_.target != TextureTarget::kCube) {
        got += "x" + std::to_string(l.depth);
        want += "x" + std::to_string(d);
      }
      if (b_.source == SamplerBinding::Source::kLevels)
        error_at("levels", b_.levels[i].field, "level " + std::to_string(i) + " is " + got + "; level " +
                                                   std::to_string(i) + " of a " + size_str(l0.width, l0.height) +
                                                   " texture must be " + want, b_.levels[i].names[0]);
      else
        error("image", "level " + std::to_string(i) + " of the file is " + got + ", not " + want);
      return false;
    }
    // The chain ends at 1x1(x1): a further level is no level of this texture.
    size_t most = 1;
    for (int m = std::max({l0.width, l0.height, is_3d ? l0.depth : 1}); m > 1; m /= 2) ++most;
    if (t_->levels.size() > most) {
      std::string f = b_.source == SamplerBinding::Source::kLevels ? b_.levels[most].field : b_.field + ".image";
      bool lv = b_.source == SamplerBinding::Source::kLevels;
      error_at(lv ? "levels" : "image", f,
               "a " + size_str(l0.width, l0.height) + " texture has " + std::to_string(most) + " levels; level " +
                   std::to_string(most) + " is one too many",
               lv ? b_.levels[most].names[0] : "");
      return false;
    }
    return true;
  }

  detail::SceneErrors& err_;
  const SamplerBinding& b_;
  PreparedTexture* t_;
};

}  // namespace

bool prepare_texture(detail::SceneErrors& err, const SamplerBinding& b, const ir::Type& type,
                     PreparedTexture* t) {
  std::string why, key;
  if (!texture_fits_sampler(b, type, &why, &key)) {
    err.error({"samplers", b.name, key}, b.field + "." + key + ": " + why);
    return false;
  }
  t->target = b.target;
  t->format = b.format;
  t->state = b.state;
  return TextureBuilder(err, b, t).build();
}

}  // namespace fragcheck::scene
