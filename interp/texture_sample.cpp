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

template <Wrap W>
inline int wrap_fixed(int i, int size) {
  if constexpr (W == Wrap::kClampToEdge) {
    return std::clamp(i, 0, size - 1);
  } else if constexpr (W == Wrap::kRepeat) {
    // Power-of-two sizes (every level of a POT chain): the same value as the modulo below,
    // negative i included (two's complement), without an integer division per texel.
    if ((size & (size - 1)) == 0) return i & (size - 1);
    int m = i % size;
    return m < 0 ? m + size : m;
  } else {
    return wrap_index(Wrap::kMirroredRepeat, i, size);
  }
}

/// floor(u) as an int without a libm call or SSE4.1 roundss: truncate, then step down for
/// negative non-integers. Equal to int(std::floor(u)) wherever that is defined (|u| < 2^31).
inline int floor_int(float u) {
  int i = int(u);
  return i - (float(i) > u);
}

// NEAREST and LINEAR on one level (ES 2.0 eq. 3.14-3.16). Every path (scalar, lanes, mipmapped
// lanes) goes through these two, so they agree bit for bit.
template <Wrap WS, Wrap WT>
[[gnu::always_inline]] inline void nearest_at(const LevelView& lv, float s, float t, int ox, int oy, float* out) {
  int i = wrap_fixed<WS>(floor_int(s * float(lv.width)) + ox, lv.width);
  int j = wrap_fixed<WT>(floor_int(t * float(lv.height)) + oy, lv.height);
  const float* p = lv.texel(i, j);
  for (int k = 0; k < 4; ++k) out[k] = p[k];
}

template <Wrap WS, Wrap WT>
[[gnu::always_inline]] inline void linear_at_level(const LevelView& lv, float s, float t, int ox, int oy, float* out) {
  float u = s * float(lv.width) - 0.5f, v = t * float(lv.height) - 0.5f;
  int iu = floor_int(u), iv = floor_int(v);
  float a = u - float(iu), b = v - float(iv);  // float(iu) == floor(u) exactly: above 2^24 u is integral
  int i0 = iu + ox, j0 = iv + oy;
  int i1 = wrap_fixed<WS>(i0 + 1, lv.width), j1 = wrap_fixed<WT>(j0 + 1, lv.height);
  i0 = wrap_fixed<WS>(i0, lv.width);
  j0 = wrap_fixed<WT>(j0, lv.height);
  const float* t00 = lv.texel(i0, j0);
  const float* t10 = lv.texel(i1, j0);
  const float* t01 = lv.texel(i0, j1);
  const float* t11 = lv.texel(i1, j1);
  for (int k = 0; k < 4; ++k)
    out[k] = (1 - a) * (1 - b) * t00[k] + a * (1 - b) * t10[k] + (1 - a) * b * t01[k] + a * b * t11[k];
}

bool is_mipmapped(Filter f) { return f != Filter::kNearest && f != Filter::kLinear; }
bool is_pot(int n) { return n > 0 && (n & (n - 1)) == 0; }
bool is_linear(Filter f) {
  return f == Filter::kLinear || f == Filter::kLinearMipmapNearest || f == Filter::kLinearMipmapLinear;
}
int floor_log2(int n) {
  int r = 0;
  while (n > 1) {
    n >>= 1;
    ++r;
  }
  return r;
}

/// The levels and weight one lane reads: level d1 (and d2 with weight f when f > 0).
struct Pick {
  int d1, d2;
  float f;
  bool linear;
};

inline Pick pick_levels(const SamplePlan& p, float lod) {
  // ES 3.0 eq. 3.18; written with min/max so a NaN λ stays NaN and then magnifies.
  float lambda = std::min(std::max(lod, p.min_lod), p.max_lod);
  if (!(lambda > p.c)) return {p.base, p.base, 0.0f, p.mag_linear};  // magnified: level_base
  if (!p.mipmapped) return {p.base, p.base, 0.0f, p.min_linear};
  float top = float(p.q - p.base);
  if (!p.mip_linear) {
    // ES 2.0 eq. 3.17 / ES 3.0 eq. 3.20 (relative to level_base)
    int d = lambda <= 0.5f ? p.base : lambda <= top + 0.5f ? p.base + int(std::ceil(lambda + 0.5f)) - 1 : p.q;
    return {d, d, 0.0f, p.min_linear};
  }
  // ES 2.0 eq. 3.18-3.19 / ES 3.0 eq. 3.21-3.22
  if (lambda >= top) return {p.q, p.q, 0.0f, p.min_linear};
  float fl = std::floor(lambda);
  int d1 = p.base + int(fl);
  return {d1, d1 + 1, lambda - fl, p.min_linear};
}

template <Wrap WS, Wrap WT>
inline void sample_picked(const SamplePlan& p, const Pick& k, float s, float t, int ox, int oy, float* out) {
  const Texture2D& tex = *p.tex;
  LevelView l1 = tex.level(k.d1);
  if (k.linear) linear_at_level<WS, WT>(l1, s, t, ox, oy, out);
  else nearest_at<WS, WT>(l1, s, t, ox, oy, out);
  if (k.f > 0) {
    float second[4];
    LevelView l2 = tex.level(k.d2);
    if (k.linear) linear_at_level<WS, WT>(l2, s, t, ox, oy, second);
    else nearest_at<WS, WT>(l2, s, t, ox, oy, second);
    for (int c = 0; c < 4; ++c) out[c] = (1 - k.f) * out[c] + k.f * second[c];  // τ = [1 − frac λ]τ1 + frac λ τ2
  }
}

template <Wrap WS, Wrap WT>
void lod_lanes(const SamplePlan& p, const float* s, const float* t, const float* lod, int ox, int oy,
               float* const out[4]) {
  for (int l = 0; l < 64; ++l) {
    float rgba[4];
    sample_picked<WS, WT>(p, pick_levels(p, lod[l]), s[l], t[l], ox, oy, rgba);
    for (int k = 0; k < 4; ++k) out[k][l] = rgba[k];
  }
}

template <Wrap WS, Wrap WT, bool kLinear>
void lanes(const LevelView& lv, const float* s, const float* t, int ox, int oy, float* const out[4]) {
  for (int l = 0; l < 64; ++l) {
    float rgba[4];
    if constexpr (kLinear) linear_at_level<WS, WT>(lv, s[l], t[l], ox, oy, rgba);
    else nearest_at<WS, WT>(lv, s[l], t[l], ox, oy, rgba);
    for (int k = 0; k < 4; ++k) out[k][l] = rgba[k];
  }
}

/// Calls f.template operator()<WS, WT>() with the sampler's wrap modes as template arguments.
template <class F>
void with_wraps(const SamplerState& st, F&& f) {
  auto inner = [&]<Wrap WS>() {
    switch (st.wrap_t) {
      case Wrap::kRepeat: return f.template operator()<WS, Wrap::kRepeat>();
      case Wrap::kClampToEdge: return f.template operator()<WS, Wrap::kClampToEdge>();
      case Wrap::kMirroredRepeat: return f.template operator()<WS, Wrap::kMirroredRepeat>();
    }
  };
  switch (st.wrap_s) {
    case Wrap::kRepeat: return inner.template operator()<Wrap::kRepeat>();
    case Wrap::kClampToEdge: return inner.template operator()<Wrap::kClampToEdge>();
    case Wrap::kMirroredRepeat: return inner.template operator()<Wrap::kMirroredRepeat>();
  }
}

int clamped_base(const Texture2D& tex) { return std::clamp(tex.sampler.base_level, 0, tex.level_count() - 1); }

}  // namespace

float lod_from_gradients(const Texture2D& tex, float dsdx, float dtdx, float dsdy, float dtdy) {
  LevelView b = tex.level(clamped_base(tex));
  return lod_from_texel_gradients(dsdx * float(b.width), dtdx * float(b.height), dsdy * float(b.width),
                                  dtdy * float(b.height));
}

SamplePlan plan_sampling(const Texture2D& tex, bool es2_npot_rule) {
  const SamplerState& s = tex.sampler;
  SamplePlan p;
  p.tex = &tex;
  p.mipmapped = is_mipmapped(s.min_filter);
  p.mag_linear = is_linear(s.mag_filter);
  p.min_linear = is_linear(s.min_filter);
  p.mip_linear = s.min_filter == Filter::kNearestMipmapLinear || s.min_filter == Filter::kLinearMipmapLinear;
  // ES 2.0 §3.7.8: c = 0.5 for MAG LINEAR with a NEAREST_MIPMAP_* min filter, so that
  // magnification and the first mipmap level do not both filter the same way at λ just above 0.
  p.c = (s.mag_filter == Filter::kLinear &&
         (s.min_filter == Filter::kNearestMipmapNearest || s.min_filter == Filter::kNearestMipmapLinear))
            ? 0.5f
            : 0.0f;
  p.min_lod = s.min_lod;
  p.max_lod = s.max_lod;
  p.base = s.base_level;
  // level_base must exist and be positive (ES 3.0 §3.8.13); ES 2.0's level 0 likewise (§3.8.2 (b)).
  if (p.base < 0 || p.base >= tex.level_count()) {
    p.incomplete = true;
    return p;
  }
  LevelView b = tex.level(p.base);
  p.base_w = float(b.width);
  p.base_h = float(b.height);
  p.q = p.base;
  p.incomplete = b.width <= 0 || b.height <= 0 ||
                 // ES 2.0 §3.8.2 (c): an NPOT texture with a non-CLAMP_TO_EDGE wrap or a
                 // mipmapped min filter samples (0, 0, 0, 1).
                 (es2_npot_rule && (!is_pot(tex.width) || !is_pot(tex.height)) &&
                  (s.wrap_s != Wrap::kClampToEdge || s.wrap_t != Wrap::kClampToEdge || p.mipmapped));
  if (!p.incomplete && p.mipmapped) {
    // Mipmap completeness (ES 2.0 §3.7.10, ES 3.0 §3.8.13): levels base..q with
    // q = min(base + floor(log2(max(w_b, h_b))), max_level) exist with the halving sizes, and
    // level_base <= level_max.
    if (s.max_level < p.base) {
      p.incomplete = true;
    } else {
      p.q = std::min(p.base + floor_log2(std::max(b.width, b.height)), s.max_level);
      for (int i = p.base + 1; i <= p.q && !p.incomplete; ++i) {
        int n = i - p.base;
        p.incomplete = i >= tex.level_count() || tex.level(i).width != std::max(1, b.width >> n) ||
                       tex.level(i).height != std::max(1, b.height >> n);
      }
    }
  }
  // With level_base only, the LOD only chooses between the mag and min filters.
  p.needs_lod = p.mipmapped || p.mag_linear != p.min_linear;
  return p;
}

bool linear_at(const Texture2D& tex, float lod) {
  return pick_levels(plan_sampling(tex, false), lod).linear;
}

void sample_2d(const SamplePlan& plan, const SampleRequest& req, float out[4]) {
  if (plan.incomplete) {
    out[0] = out[1] = out[2] = 0;
    out[3] = 1;
    return;
  }
  Pick k = pick_levels(plan, req.lod);
  with_wraps(plan.tex->sampler, [&]<Wrap WS, Wrap WT>() {
    sample_picked<WS, WT>(plan, k, req.s, req.t, req.offset_x, req.offset_y, out);
  });
}

void sample_2d(const Texture2D& tex, const SampleRequest& req, float out[4]) {
  sample_2d(plan_sampling(tex, false), req, out);
}

void sample_2d_lanes(const Texture2D& tex, const float* s, const float* t, int offset_x, int offset_y,
                     float* const out[4]) {
  // Only called when the mag and min filters agree and no mipmap is read: the LOD cannot matter.
  LevelView lv = tex.level(clamped_base(tex));
  bool linear = is_linear(tex.sampler.mag_filter);
  with_wraps(tex.sampler, [&]<Wrap WS, Wrap WT>() {
    if (linear) lanes<WS, WT, true>(lv, s, t, offset_x, offset_y, out);
    else lanes<WS, WT, false>(lv, s, t, offset_x, offset_y, out);
  });
}

void sample_2d_lod_lanes(const SamplePlan& plan, const float* s, const float* t, const float* lod, int offset_x,
                         int offset_y, float* const out[4]) {
  with_wraps(plan.tex->sampler,
             [&]<Wrap WS, Wrap WT>() { lod_lanes<WS, WT>(plan, s, t, lod, offset_x, offset_y, out); });
}

void fetch_texel(const Texture2D& tex, int x, int y, float out[4]) {
  if (x < 0 || y < 0 || x >= tex.width || y >= tex.height) {
    out[0] = out[1] = out[2] = out[3] = 0;
    return;
  }
  const float* p = tex.texel(x, y);
  for (int k = 0; k < 4; ++k) out[k] = p[k];
}

}  // namespace fragcheck::interp
