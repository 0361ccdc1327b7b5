#include "interp/texture_sample.h"

#include <algorithm>
#include <cmath>

namespace fragcheck::interp {

namespace {

int wrap_index(Wrap w, int i, int size) {
  switch (w) {
    case Wrap::kClampToEdge: return std::clamp(i, 0, size - 1);
    case Wrap::kRepeat: {
      int m = i % size;
      return m < 0 ? m + size : m;
    }
    case Wrap::kMirroredRepeat: {  // ES 3.0 Table 3.22: (size-1) - mirror(fmod(i, 2 size) - size)
      int two = 2 * size;
      int m = i % two;
      if (m < 0) m += two;
      int a = m - size;
      int mirrored = a >= 0 ? a : -(1 + a);
      return size - 1 - mirrored;
    }
  }
  return 0;
}

void texel(const Texture2D& tex, int x, int y, float* out) {
  const float* p = tex.texel(x, y);
  for (int k = 0; k < 4; ++k) out[k] = p[k];
}

void sample_nearest(const Texture2D& tex, const SampleRequest& r, float* out) {
  float u = r.s * float(tex.width), v = r.t * float(tex.height);
  int i = wrap_index(tex.sampler.wrap_s, int(std::floor(u)) + r.offset_x, tex.width);
  int j = wrap_index(tex.sampler.wrap_t, int(std::floor(v)) + r.offset_y, tex.height);
  texel(tex, i, j, out);
}

void sample_linear(const Texture2D& tex, const SampleRequest& r, float* out) {
  float u = r.s * float(tex.width) - 0.5f, v = r.t * float(tex.height) - 0.5f;
  float fu = std::floor(u), fv = std::floor(v);
  float a = u - fu, b = v - fv;
  int i0 = int(fu) + r.offset_x, j0 = int(fv) + r.offset_y;
  int i1 = i0 + 1, j1 = j0 + 1;
  i0 = wrap_index(tex.sampler.wrap_s, i0, tex.width);
  i1 = wrap_index(tex.sampler.wrap_s, i1, tex.width);
  j0 = wrap_index(tex.sampler.wrap_t, j0, tex.height);
  j1 = wrap_index(tex.sampler.wrap_t, j1, tex.height);
  const float* t00 = tex.texel(i0, j0);
  const float* t10 = tex.texel(i1, j0);
  const float* t01 = tex.texel(i0, j1);
  const float* t11 = tex.texel(i1, j1);
  for (int k = 0; k < 4; ++k)
    out[k] = (1 - a) * (1 - b) * t00[k] + a * (1 - b) * t10[k] + (1 - a) * b * t01[k] + a * b * t11[k];
}

bool is_mipmapped(Filter f) { return f != Filter::kNearest && f != Filter::kLinear; }
bool is_pot(int n) { return n > 0 && (n & (n - 1)) == 0; }
bool is_linear(Filter f) {
  return f == Filter::kLinear || f == Filter::kLinearMipmapNearest || f == Filter::kLinearMipmapLinear;
}

}  // namespace

float lod_from_gradients(const Texture2D& tex, float dsdx, float dtdx, float dsdy, float dtdy) {
  float dudx = dsdx * float(tex.width), dvdx = dtdx * float(tex.height);
  float dudy = dsdy * float(tex.width), dvdy = dtdy * float(tex.height);
  float rho = std::max(std::sqrt(dudx * dudx + dvdx * dvdx), std::sqrt(dudy * dudy + dvdy * dvdy));
  return std::log2(rho);
}

SamplePlan plan_sampling(const Texture2D& tex, bool es2_npot_rule) {
  const SamplerState& s = tex.sampler;
  SamplePlan p;
  // ES 2.0 §3.8.2: an NPOT texture with a non-CLAMP_TO_EDGE wrap or a mipmapped min filter
  // is incomplete and samples (0, 0, 0, 1).
  p.incomplete = tex.width <= 0 || tex.height <= 0 ||
                 (es2_npot_rule && (!is_pot(tex.width) || !is_pot(tex.height)) &&
                  (s.wrap_s != Wrap::kClampToEdge || s.wrap_t != Wrap::kClampToEdge || is_mipmapped(s.min_filter)));
  // With one level, the LOD only chooses between the mag and min filters.
  p.needs_lod = is_linear(s.mag_filter) != is_linear(s.min_filter);
  return p;
}

bool linear_at(const Texture2D& tex, float lod) {
  const SamplerState& s = tex.sampler;
  float c = (s.mag_filter == Filter::kLinear &&
             (s.min_filter == Filter::kNearestMipmapNearest || s.min_filter == Filter::kNearestMipmapLinear))
                ? 0.5f
                : 0.0f;
  bool magnify = !(lod > c);  // a NaN LOD magnifies
  return is_linear(magnify ? s.mag_filter : s.min_filter);
}

void sample_2d(const Texture2D& tex, const SampleRequest& req, float out[4]) {
  if (linear_at(tex, req.lod)) sample_linear(tex, req, out);
  else sample_nearest(tex, req, out);
}


namespace {

template <Wrap W>
inline int wrap_fixed(int i, int size) {
  if constexpr (W == Wrap::kClampToEdge) {
    return std::clamp(i, 0, size - 1);
  } else if constexpr (W == Wrap::kRepeat) {
    int m = i % size;
    return m < 0 ? m + size : m;
  } else {
    return wrap_index(Wrap::kMirroredRepeat, i, size);
  }
}

template <Wrap WS, Wrap WT, bool kLinear>
void lanes(const Texture2D& tex, const float* s, const float* t, int ox, int oy, float* const out[4]) {
  float w = float(tex.width), h = float(tex.height);
  for (int l = 0; l < 64; ++l) {
    if constexpr (kLinear) {
      // Same arithmetic as sample_linear, term for term.
      float u = s[l] * w - 0.5f, v = t[l] * h - 0.5f;
      float fu = std::floor(u), fv = std::floor(v);
      float a = u - fu, b = v - fv;
      int i0 = int(fu) + ox, j0 = int(fv) + oy;
      int i1 = wrap_fixed<WS>(i0 + 1, tex.width), j1 = wrap_fixed<WT>(j0 + 1, tex.height);
      i0 = wrap_fixed<WS>(i0, tex.width);
      j0 = wrap_fixed<WT>(j0, tex.height);
      const float* t00 = tex.texel(i0, j0);
      const float* t10 = tex.texel(i1, j0);
      const float* t01 = tex.texel(i0, j1);
      const float* t11 = tex.texel(i1, j1);
      for (int k = 0; k < 4; ++k)
        out[k][l] = (1 - a) * (1 - b) * t00[k] + a * (1 - b) * t10[k] + (1 - a) * b * t01[k] + a * b * t11[k];
    } else {
      int i = wrap_fixed<WS>(int(std::floor(s[l] * w)) + ox, tex.width);
      int j = wrap_fixed<WT>(int(std::floor(t[l] * h)) + oy, tex.height);
      const float* p = tex.texel(i, j);
      for (int k = 0; k < 4; ++k) out[k][l] = p[k];
    }
  }
}

template <Wrap WS, bool kLinear>
void lanes_t(const Texture2D& tex, const float* s, const float* t, int ox, int oy, float* const out[4]) {
  switch (tex.sampler.wrap_t) {
    case Wrap::kRepeat: return lanes<WS, Wrap::kRepeat, kLinear>(tex, s, t, ox, oy, out);
    case Wrap::kClampToEdge: return lanes<WS, Wrap::kClampToEdge, kLinear>(tex, s, t, ox, oy, out);
    case Wrap::kMirroredRepeat: return lanes<WS, Wrap::kMirroredRepeat, kLinear>(tex, s, t, ox, oy, out);
  }
}

template <bool kLinear>
void lanes_s(const Texture2D& tex, const float* s, const float* t, int ox, int oy, float* const out[4]) {
  switch (tex.sampler.wrap_s) {
    case Wrap::kRepeat: return lanes_t<Wrap::kRepeat, kLinear>(tex, s, t, ox, oy, out);
    case Wrap::kClampToEdge: return lanes_t<Wrap::kClampToEdge, kLinear>(tex, s, t, ox, oy, out);
    case Wrap::kMirroredRepeat: return lanes_t<Wrap::kMirroredRepeat, kLinear>(tex, s, t, ox, oy, out);
  }
}

}  // namespace

void sample_2d_lanes(const Texture2D& tex, const float* s, const float* t, int offset_x, int offset_y,
                     float* const out[4]) {
  // Only called when the mag and min filters agree, so the LOD cannot matter.
  if (is_linear(tex.sampler.mag_filter)) lanes_s<true>(tex, s, t, offset_x, offset_y, out);
  else lanes_s<false>(tex, s, t, offset_x, offset_y, out);
}

void fetch_texel(const Texture2D& tex, int x, int y, float out[4]) {
  if (x < 0 || y < 0 || x >= tex.width || y >= tex.height) {
    out[0] = out[1] = out[2] = out[3] = 0;
    return;
  }
  texel(tex, x, y, out);
}

}  // namespace fragcheck::interp
