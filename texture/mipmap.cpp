#include "texture/mipmap.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "ir/semantics.h"

namespace fragcheck::texture {

namespace {

/// One axis of the blit: for each destination index, the two source indices and the weight.
struct Tap {
  int i0, i1;
  float a;
};

std::vector<Tap> taps(int src, int dst) {
  std::vector<Tap> out(static_cast<size_t>(dst));
  for (int i = 0; i < dst; ++i) {
    float s = (float(i) + 0.5f) / float(dst);  // the new level's texel centre
    float u = s * float(src) - 0.5f;
    float f = std::floor(u);
    int i0 = int(f);
    out[size_t(i)] = {std::clamp(i0, 0, src - 1), std::clamp(i0 + 1, 0, src - 1), u - f};
  }
  return out;
}

float lerp(float a, float b, float t) { return a + t * (b - a); }

// ES 3.0 eq. 3.24 (sRGB to linear) and the inverse that §4.1.8 applies when writing an sRGB
// framebuffer, in double and rounded to float once: Mesa decodes through a table of the exact
// values; its encoder is not measured here.
float srgb_to_linear(float c) {
  double cs = c;
  return float(cs <= 0.04045 ? cs / 12.92 : std::pow((cs + 0.055) / 1.055, 2.4));
}
float linear_to_srgb(float l) {
  if (!(l > 0.0f)) return 0.0f;
  if (l >= 1.0f) return 1.0f;
  double cl = l;
  return float(cl < 0.0031308 ? 12.92 * cl : 1.055 * std::pow(cl, 1.0 / 2.4) - 0.055);
}

/// Reads a stored component as the float the blit's sampler sees: UNORM8 as x * (1.0f / 255.0f)
/// (sRGB decoded to linear), float formats as stored. Levels are read in place: a float copy
/// of a 4096 x 4096 level would be 256 MiB.
class Reader {
 public:
  explicit Reader(TexelFormat f) : format_(f), fi_(format_info(f)) {
    if (!fi_.normalized) return;
    for (int b = 0; b < 256; ++b) {
      lut_[0][b] = float(b) * (1.0f / 255.0f);
      lut_[1][b] = fi_.srgb ? srgb_to_linear(lut_[0][b]) : lut_[0][b];
    }
  }
  float operator()(const uint8_t* texel, int k) const {
    if (fi_.normalized) return lut_[k < 3 ? 1 : 0][texel[k]];
    return float(load_component(format_, texel, k));
  }

 private:
  TexelFormat format_;
  const TexelFormatInfo& fi_;
  float lut_[2][256] = {};
};

/// One component as stored: UNORM8 as round_half_even(v * 255) saturated (sRGB encoded
/// first), float formats rounded to their storage.
void encode(TexelFormat format, const TexelFormatInfo& fi, uint8_t* texel, int k, float x) {
  if (fi.srgb && k < 3) x = linear_to_srgb(x);
  if (fi.normalized) {
    // nearbyint rounds half to even in the default rounding mode
    texel[k] = uint8_t(std::clamp(std::nearbyint(x * 255.0f), 0.0f, 255.0f));
  } else if (fi.component_bytes == 2) {
    // Mesa's blit writes binary16 rounding toward zero (measured, see the header).
    uint16_t h = uint16_t(ir::sem::f2half(x));
    if (std::fabs(ir::sem::half2f(h)) > std::fabs(x)) --h;  // one step back toward zero (sign-magnitude)
    std::memcpy(texel + size_t(k) * 2, &h, 2);
  } else {
    store_component(format, texel, k, double(x));
  }
}

/// A level read in place.
struct Source {
  int width, height, depth;
  const uint8_t* data;
};

/// One blit step: `src` to `dst` (whose size is set), component by component.
void halve(TexelFormat format, const Source& src, bool is_3d, MipLevel* dst) {
  const TexelFormatInfo& fi = format_info(format);
  const Reader read(format);
  const size_t bpt = size_t(fi.bytes_per_texel());
  const int w = src.width, h = src.height;
  std::vector<Tap> tx = taps(w, dst->width), ty = taps(h, dst->height);
  std::vector<Tap> tz;
  if (is_3d) tz = taps(src.depth, dst->depth);
  dst->data.resize(size_t(dst->width) * dst->height * dst->depth * bpt);
  auto at = [&](int x, int y, int z, int k) {
    return read(&src.data[((size_t(z) * h + size_t(y)) * w + size_t(x)) * bpt], k);
  };
  for (int z = 0; z < dst->depth; ++z)
    for (int y = 0; y < dst->height; ++y) {
      const Tap& v = ty[size_t(y)];
      for (int x = 0; x < dst->width; ++x) {
        const Tap& u = tx[size_t(x)];
        uint8_t* out = &dst->data[((size_t(z) * dst->height + size_t(y)) * dst->width + size_t(x)) * bpt];
        for (int k = 0; k < fi.components; ++k) {
          // x first (both rows), then y, within a slice; slices of a layered target stay apart
          auto bilinear = [&](int zs) {
            float a0 = at(u.i0, v.i0, zs, k), a1 = at(u.i1, v.i0, zs, k);
            float b0 = at(u.i0, v.i1, zs, k), b1 = at(u.i1, v.i1, zs, k);
            return lerp(lerp(a0, a1, u.a), lerp(b0, b1, u.a), v.a);
          };
          float val;
          if (is_3d) {
            const Tap& r = tz[size_t(z)];
            val = lerp(bilinear(r.i0), bilinear(r.i1), r.a);  // ... then z
          } else {
            val = bilinear(z);
          }
          encode(format, fi, out, k, val);
        }
      }
    }
}

}  // namespace

double load_component(TexelFormat format, const uint8_t* texel, int k) {
  const TexelFormatInfo& fi = format_info(format);
  const uint8_t* p = texel + size_t(k) * size_t(fi.component_bytes);
  if (fi.component_bytes == 1) return fi.kind == TexelKind::kInt ? double(int8_t(*p)) : double(*p);
  if (fi.component_bytes == 2) {
    uint16_t h;
    std::memcpy(&h, p, 2);
    return double(ir::sem::half2f(h));
  }
  if (fi.is_float_storage) {
    float f;
    std::memcpy(&f, p, 4);
    return double(f);
  }
  if (fi.kind == TexelKind::kInt) {
    int32_t i;
    std::memcpy(&i, p, 4);
    return double(i);
  }
  uint32_t u;
  std::memcpy(&u, p, 4);
  return double(u);
}

void store_component(TexelFormat format, uint8_t* texel, int k, double value) {
  const TexelFormatInfo& fi = format_info(format);
  uint8_t* p = texel + size_t(k) * size_t(fi.component_bytes);
  auto saturate = [&](double lo, double hi) { return std::isnan(value) ? 0.0 : std::clamp(std::nearbyint(value), lo, hi); };
  if (fi.component_bytes == 1) {
    *p = fi.kind == TexelKind::kInt ? uint8_t(int8_t(saturate(-128, 127))) : uint8_t(saturate(0, 255));
  } else if (fi.component_bytes == 2) {
    uint16_t h = uint16_t(ir::sem::f2half(float(value)));
    std::memcpy(p, &h, 2);
  } else if (fi.is_float_storage) {
    float f = float(value);
    std::memcpy(p, &f, 4);
  } else if (fi.kind == TexelKind::kInt) {
    int32_t i = int32_t(saturate(-2147483648.0, 2147483647.0));
    std::memcpy(p, &i, 4);
  } else {
    uint32_t u = uint32_t(saturate(0, 4294967295.0));
    std::memcpy(p, &u, 4);
  }
}

bool can_generate_mipmaps(TexelFormat format) { return format_info(format).kind == TexelKind::kFloat; }

std::vector<MipLevel> generate_mipmaps(TexelFormat format, TextureTarget target, int width, int height, int depth,
                                       const uint8_t* level0) {
  std::vector<MipLevel> out;
  const bool is_3d = target == TextureTarget::k3D;
  if (!can_generate_mipmaps(format) || width <= 0 || height <= 0 || depth <= 0) return out;
  Source prev{width, height, depth, level0};  // read in place, never copied
  while (prev.width > 1 || prev.height > 1 || (is_3d && prev.depth > 1)) {
    MipLevel next;
    next.width = std::max(1, prev.width / 2);
    next.height = std::max(1, prev.height / 2);
    next.depth = is_3d ? std::max(1, prev.depth / 2) : prev.depth;
    // Each level from the previous level's stored (rounded) texels, as repeated blits do.
    halve(format, prev, is_3d, &next);
    out.push_back(std::move(next));
    prev = {out.back().width, out.back().height, out.back().depth, out.back().data.data()};  // until the next push_back
  }
  return out;
}

std::vector<MipLevel> generate_mipmaps(TexelFormat format, TextureTarget target, const MipLevel& level0) {
  return generate_mipmaps(format, target, level0.width, level0.height, level0.depth, level0.data.data());
}

std::vector<MipImage8> generate_mipmaps(const uint8_t* rgba8, int w, int h) {
  std::vector<MipImage8> out;
  for (MipLevel& l : generate_mipmaps(TexelFormat::kRgba8, TextureTarget::k2D, w, h, 1, rgba8))
    out.push_back({l.width, l.height, std::move(l.data)});
  return out;
}

}  // namespace fragcheck::texture
