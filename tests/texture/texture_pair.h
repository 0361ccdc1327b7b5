// Test support for the texture tests: a texture built with the same random texels for the
// interpreter (texture::Texture, through texture/texel_convert.h) and for the exact reference
// sampler, and the agreement rule the cross-checks use.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "texture/texture.h"
#include "texture/texel_convert.h"
#include "texture/sample.h"
#include "reference/texture/sampler.h"
#include "reference/texture/sampler_cube.h"

namespace fragcheck::texture_testing {

using texture::Filter;
using texture::TexelFormat;
using texture::TextureTarget;
using texture::Wrap;

// ---- textures built for both samplers from the same bytes ---------------------------------

inline reference::Format ref_format(TexelFormat f) {
  switch (f) {
    case TexelFormat::kRgba8: return reference::Format::kRgba8;
    case TexelFormat::kRgb8: return reference::Format::kRgb8;
    case TexelFormat::kLuminance8: return reference::Format::kLuminance8;
    case TexelFormat::kLuminanceAlpha8: return reference::Format::kLuminanceAlpha8;
    case TexelFormat::kAlpha8: return reference::Format::kAlpha8;
    case TexelFormat::kSrgb8Alpha8: return reference::Format::kSrgb8Alpha8;
    case TexelFormat::kRgba16f: return reference::Format::kRgba16f;
    case TexelFormat::kRgba32f: return reference::Format::kRgba32f;
    case TexelFormat::kDepth32f: return reference::Format::kDepth32f;
    default: break;
  }
  return reference::Format::kRgba8;  // integer formats: the reference has none (never sampled there)
}

struct Pair {
  texture::Texture tex;
  std::vector<reference::TextureLevel> ref;  // per level, all slices (cube: faces as slices)
  reference::TextureCube cube() const {
    reference::TextureCube c;
    for (const reference::TextureLevel& l : ref)
      for (int f = 0; f < 6; ++f) {
        reference::TextureLevel face{l.width, l.height, {}, l.format};
        size_t n = size_t(l.width) * l.height;
        if (!l.rgba8.empty()) {
          size_t bpt = l.rgba8.size() / (n * 6);
          face.rgba8.assign(l.rgba8.begin() + long(f * n * bpt), l.rgba8.begin() + long((f + 1) * n * bpt));
        } else {
          size_t fpt = l.floats.size() / (n * 6);
          face.floats.assign(l.floats.begin() + long(f * n * fpt), l.floats.begin() + long((f + 1) * n * fpt));
        }
        c.faces[size_t(f)].push_back(face);
      }
    return c;
  }
};

inline uint16_t random_half(std::mt19937& rng) {
  // finite values of magnitude below 4, subnormals included
  uint16_t sign = uint16_t(rng() & 1) << 15;
  uint16_t exp = uint16_t(rng() % 17);
  return uint16_t(sign | (exp << 10) | (rng() & 0x3ff));
}

/// A texture with random texels: level 0 is w x h x d (cube: d = 6), the chain to 1x1 when
/// `mip` (3D halves d too).
inline Pair make_pair(TextureTarget target, TexelFormat format, int w, int h, int d, bool mip, std::mt19937& rng) {
  Pair p;
  p.tex.target = target;
  p.tex.format = format;
  const texture::TexelFormatInfo& info = texture::format_info(format);
  for (int n = 0;; ++n) {
    int lw = std::max(1, w >> n), lh = std::max(1, h >> n);
    int ld = target == TextureTarget::k3D ? std::max(1, d >> n) : d;
    size_t count = size_t(lw) * lh * ld;
    std::vector<uint8_t> bytes(count * size_t(info.bytes_per_texel()));
    reference::TextureLevel r{lw, lh, {}, ref_format(format), {}, ld};
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), wide(-2.0f, 2.0f);
    for (size_t i = 0; i < count * size_t(info.components); ++i) {
      if (format == TexelFormat::kRgba16f) {
        uint16_t hv = random_half(rng);
        std::memcpy(&bytes[i * 2], &hv, 2);
        r.floats.push_back(texture::half_to_float(hv));
      } else if (info.is_float_storage) {
        float fv = format == TexelFormat::kDepth32f ? unit(rng) : wide(rng);
        std::memcpy(&bytes[i * 4], &fv, 4);
        r.floats.push_back(fv);
      } else {
        bytes[i] = uint8_t(rng());
      }
    }
    if (!info.is_float_storage) r.rgba8 = bytes;
    std::string why;
    EXPECT_TRUE(texture::convert_level(format, lw, lh, ld, bytes.data(), bytes.size(), &p.tex.levels.emplace_back(), &why))
        << why;
    p.ref.push_back(std::move(r));
    bool last = lw == 1 && lh == 1 && (target != TextureTarget::k3D || ld == 1);
    if (!mip || last) break;
  }
  return p;
}

inline reference::SamplerState ref_state(const texture::SamplerState& s) {
  reference::SamplerState r;
  r.min = reference::Filter(int(s.min_filter));
  r.mag = reference::Filter(int(s.mag_filter));
  r.s = reference::Wrap(int(s.wrap_s));
  r.t = reference::Wrap(int(s.wrap_t));
  r.r = reference::Wrap(int(s.wrap_r));
  r.min_lod = s.min_lod;
  r.max_lod = s.max_lod;
  r.base_level = s.base_level;
  r.max_level = s.max_level;
  r.compare = s.compare;
  r.compare_func = reference::CompareFunc(int(s.compare_func));
  return r;
}

/// The reference samples at the final λ (clamped to [min_lod, max_lod], ES 3.0 eq. 3.18); the
/// interpreter clamps λ' itself.
inline double final_lod(float lod, const reference::SamplerState& rs) { return std::clamp(double(lod), rs.min_lod, rs.max_lod); }

inline const Filter kFilters[] = {Filter::kNearest,           Filter::kLinear,
                           Filter::kNearestMipmapNearest, Filter::kLinearMipmapNearest,
                           Filter::kNearestMipmapLinear,  Filter::kLinearMipmapLinear};
inline const Wrap kWraps[] = {Wrap::kRepeat, Wrap::kClampToEdge, Wrap::kMirroredRepeat};

/// Within 1e-5 (relative for large values) of `ref` at the same coordinates or at coordinates
/// one float step (a few ulps of the texel position) away in s, t, r.
inline bool agrees(const float got[4], const std::function<glm::dvec4(double, double, double)>& ref, float s, float t,
            float r) {
  auto close = [&](glm::dvec4 want) {
    for (int k = 0; k < 4; ++k) {
      double tol = 1e-5 * std::max(1.0, std::fabs(want[k]));
      if (!(std::fabs(double(got[k]) - want[k]) <= tol)) return false;
    }
    return true;
  };
  if (close(ref(s, t, r))) return true;
  const double e[3] = {-4e-6, 0.0, 4e-6};
  for (double a : e)
    for (double b : e)
      for (double c : e)
        if (close(ref(s + a * std::max(1.0f, std::fabs(s)), t + b * std::max(1.0f, std::fabs(t)),
                      r + c * std::max(1.0f, std::fabs(r)))))
          return true;
  return false;
}

inline std::string show(const float got[4], glm::dvec4 want) {
  char b[200];
  std::snprintf(b, sizeof b, "got (%.7g %.7g %.7g %.7g) want (%.7g %.7g %.7g %.7g)", got[0], got[1], got[2], got[3],
                want[0], want[1], want[2], want[3]);
  return b;
}


}  // namespace fragcheck::texture_testing
