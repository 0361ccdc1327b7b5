#include "texture/sample.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace fragcheck::texture {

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
/// Beyond that (and for NaN) the conversion would be undefined: the result saturates to ±2^30,
/// which leaves room for offsets and the LINEAR neighbour, and is a multiple of every
/// power-of-two size, so REPEAT reads texel 0 there, as the exact u mod 2^k does for the
/// |u| >= 2^35 where a float's spacing reaches 2^12 (the largest level side).
constexpr int kFloorSaturated = 1 << 30;
inline int floor_int(float u) {
  if (!(std::fabs(u) < 2147483648.0f)) [[unlikely]]
    return u > 0.0f ? kFloorSaturated : -kFloorSaturated;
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

/// The bilinear sum of eq. 3.16 on RGBA texels: per channel ((w00 t00 + w10 t10) + w01 t01) +
/// w11 t11 with w00 = (1 - a)(1 - b) etc., four channels at once where SSE exists (the same
/// operations in the same order as the scalar form, so the same bits).
[[gnu::always_inline]] inline void blend4(float a, float b, const float* t00, const float* t10, const float* t01,
                                          const float* t11, float* out) {
#if defined(__SSE2__)
  __m128 r = _mm_mul_ps(_mm_set1_ps((1 - a) * (1 - b)), _mm_loadu_ps(t00));
  r = _mm_add_ps(r, _mm_mul_ps(_mm_set1_ps(a * (1 - b)), _mm_loadu_ps(t10)));
  r = _mm_add_ps(r, _mm_mul_ps(_mm_set1_ps((1 - a) * b), _mm_loadu_ps(t01)));
  r = _mm_add_ps(r, _mm_mul_ps(_mm_set1_ps(a * b), _mm_loadu_ps(t11)));
  _mm_storeu_ps(out, r);
#else
  for (int k = 0; k < 4; ++k)
    out[k] = (1 - a) * (1 - b) * t00[k] + a * (1 - b) * t10[k] + (1 - a) * b * t01[k] + a * b * t11[k];
#endif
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
  blend4(a, b, t00, t10, t01, t11, out);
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

/// kFilter: 0 = the lane's k.linear decides, 1 = LINEAR, 2 = NEAREST (known for the batch when
/// the mag and min filters agree); the same arithmetic either way.
template <Wrap WS, Wrap WT, int kFilter = 0>
[[gnu::always_inline]] inline void sample_picked(const SamplePlan& p, const Pick& k, float s, float t, int ox, int oy,
                                                 float* out) {
  const Texture& tex = *p.tex;
  const bool linear = kFilter == 0 ? k.linear : kFilter == 1;
  LevelView l1 = tex.level(k.d1);
  if (linear) linear_at_level<WS, WT>(l1, s, t, ox, oy, out);
  else nearest_at<WS, WT>(l1, s, t, ox, oy, out);
  if (k.f > 0) {
    float second[4];
    LevelView l2 = tex.level(k.d2);
    if (linear) linear_at_level<WS, WT>(l2, s, t, ox, oy, second);
    else nearest_at<WS, WT>(l2, s, t, ox, oy, second);
    for (int c = 0; c < 4; ++c) out[c] = (1 - k.f) * out[c] + k.f * second[c];  // τ = [1 − frac λ]τ1 + frac λ τ2
  }
}

template <Wrap WS, Wrap WT, int kFilter>
void lod_lanes(const SamplePlan& p, const float* s, const float* t, const float* lod, int ox, int oy,
               float* const out[4]) {
  for (int l = 0; l < 64; ++l) {
    float rgba[4];
    sample_picked<WS, WT, kFilter>(p, pick_levels(p, lod[l]), s[l], t[l], ox, oy, rgba);
    for (int k = 0; k < 4; ++k) out[k][l] = rgba[k];
  }
}

#if defined(__SSE2__)
/// SSE2 has no pminsd/pmaxsd: clamp(i, 0, hi) from compares and selects.
inline __m128i clamp_epi32(__m128i i, __m128i hi) {
  i = _mm_andnot_si128(_mm_cmpgt_epi32(_mm_setzero_si128(), i), i);  // i < 0 -> 0
  __m128i over = _mm_cmpgt_epi32(i, hi);
  return _mm_or_si128(_mm_and_si128(over, hi), _mm_andnot_si128(over, i));
}

template <Wrap W>
inline __m128i wrap_vec(__m128i i, __m128i size_minus_1) {
  if constexpr (W == Wrap::kRepeat) return _mm_and_si128(i, size_minus_1);  // POT sizes only
  else return clamp_epi32(i, size_minus_1);
}

/// floor_int on four lanes: truncate, then step down where the truncation rounded up.
inline __m128i floor_vec(__m128 u) {
  __m128i i = _mm_cvttps_epi32(u);
  i = _mm_add_epi32(i, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(i), u)));
  // floor_int's saturation where |u| >= 2^31 or u is NaN (the comparison is false for NaN).
  __m128i in_range = _mm_castps_si128(_mm_cmplt_ps(_mm_andnot_ps(_mm_set1_ps(-0.0f), u), _mm_set1_ps(2147483648.0f)));
  __m128i positive = _mm_castps_si128(_mm_cmpgt_ps(u, _mm_setzero_ps()));
  __m128i sat = _mm_or_si128(_mm_and_si128(positive, _mm_set1_epi32(kFloorSaturated)),
                             _mm_andnot_si128(positive, _mm_set1_epi32(-kFloorSaturated)));
  return _mm_or_si128(_mm_and_si128(in_range, i), _mm_andnot_si128(in_range, sat));
}

/// linear_at_level on four lanes, each on its own level of a POT chain (`k` = level relative
/// to level_base, `scale` = 2^-k): the texel addresses and weights computed across the lanes
/// with the scalar form's operations in its order, then the four texels of each lane loaded
/// and blended channel by channel (lanes across a vector), so every lane gets blend4's bits.
template <Wrap WS, Wrap WT>
[[gnu::always_inline]] inline void linear4(const float* const* data, __m128i k, __m128 scale, __m128 base_w,
                                           __m128 base_h, const float* s, const float* t, int ox, int oy,
                                           __m128 res[4]) {
  const __m128 one = _mm_set1_ps(1.0f), half = _mm_set1_ps(0.5f);
  // Level sizes of a complete POT chain: max(1, base >> k), exact as floats.
  __m128 wf = _mm_max_ps(one, _mm_mul_ps(base_w, scale)), hf = _mm_max_ps(one, _mm_mul_ps(base_h, scale));
  __m128i wm1 = _mm_sub_epi32(_mm_cvttps_epi32(wf), _mm_set1_epi32(1));
  __m128i hm1 = _mm_sub_epi32(_mm_cvttps_epi32(hf), _mm_set1_epi32(1));
  __m128 u = _mm_sub_ps(_mm_mul_ps(_mm_loadu_ps(s), wf), half);
  __m128 v = _mm_sub_ps(_mm_mul_ps(_mm_loadu_ps(t), hf), half);
  __m128i iu = floor_vec(u), iv = floor_vec(v);
  __m128 a = _mm_sub_ps(u, _mm_cvtepi32_ps(iu)), b = _mm_sub_ps(v, _mm_cvtepi32_ps(iv));
  __m128i i0 = _mm_add_epi32(iu, _mm_set1_epi32(ox)), j0 = _mm_add_epi32(iv, _mm_set1_epi32(oy));
  __m128i i1 = wrap_vec<WS>(_mm_add_epi32(i0, _mm_set1_epi32(1)), wm1);
  __m128i j1 = wrap_vec<WT>(_mm_add_epi32(j0, _mm_set1_epi32(1)), hm1);
  i0 = wrap_vec<WS>(i0, wm1);
  j0 = wrap_vec<WT>(j0, hm1);
  // Row starts j * width as floats: exact while the level holds at most 2^24 texels.
  __m128i r0 = _mm_cvttps_epi32(_mm_mul_ps(_mm_cvtepi32_ps(j0), wf));
  __m128i r1 = _mm_cvttps_epi32(_mm_mul_ps(_mm_cvtepi32_ps(j1), wf));
  alignas(16) int32_t o[4][4], kl[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(o[0]), _mm_slli_epi32(_mm_add_epi32(r0, i0), 2));
  _mm_store_si128(reinterpret_cast<__m128i*>(o[1]), _mm_slli_epi32(_mm_add_epi32(r0, i1), 2));
  _mm_store_si128(reinterpret_cast<__m128i*>(o[2]), _mm_slli_epi32(_mm_add_epi32(r1, i0), 2));
  _mm_store_si128(reinterpret_cast<__m128i*>(o[3]), _mm_slli_epi32(_mm_add_epi32(r1, i1), 2));
  _mm_store_si128(reinterpret_cast<__m128i*>(kl), k);
  __m128 na = _mm_sub_ps(one, a), nb = _mm_sub_ps(one, b);
  const __m128 w[4] = {_mm_mul_ps(na, nb), _mm_mul_ps(a, nb), _mm_mul_ps(na, b), _mm_mul_ps(a, b)};
  for (int c = 0; c < 4; ++c) {  // corner c: t00, t10, t01, t11 as blend4 adds them
    __m128 x0 = _mm_loadu_ps(data[kl[0]] + o[c][0]), x1 = _mm_loadu_ps(data[kl[1]] + o[c][1]);
    __m128 x2 = _mm_loadu_ps(data[kl[2]] + o[c][2]), x3 = _mm_loadu_ps(data[kl[3]] + o[c][3]);
    _MM_TRANSPOSE4_PS(x0, x1, x2, x3);
    __m128 ch[4] = {x0, x1, x2, x3};
    for (int n = 0; n < 4; ++n)
      res[n] = c == 0 ? _mm_mul_ps(w[0], ch[n]) : _mm_add_ps(res[n], _mm_mul_ps(w[c], ch[n]));
  }
}

/// LINEAR_MIPMAP_LINEAR with LINEAR magnification on a POT chain, four lanes at a time:
/// pick_levels and sample_picked<WS, WT, 1> per lane, the same operations in the same order.
/// The second level is read for every lane (clamped to q) and kept only where frac λ > 0, as
/// sample_picked's branch does.
template <Wrap WS, Wrap WT>
void trilinear_lanes(const SamplePlan& p, const float* s, const float* t, const float* lod, int ox, int oy,
                     float* const out[4]) {
  const Texture& tex = *p.tex;
  const int top_i = p.q - p.base;
  const float* data[32];
  for (int k = 0; k <= top_i; ++k) data[k] = tex.level(p.base + k).texels;
  const __m128 min_lod = _mm_set1_ps(p.min_lod), max_lod = _mm_set1_ps(p.max_lod), c = _mm_set1_ps(p.c);
  const __m128 top = _mm_set1_ps(float(top_i)), zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  const __m128 base_w = _mm_set1_ps(p.base_w), base_h = _mm_set1_ps(p.base_h);
  const __m128i top_v = _mm_set1_epi32(top_i), bias = _mm_set1_epi32(127);
  for (int l = 0; l < 64; l += 4) {
    // std::min(std::max(lod, min_lod), max_lod), NaN kept: maxps/minps return the 2nd operand.
    __m128 lambda = _mm_min_ps(max_lod, _mm_max_ps(min_lod, _mm_loadu_ps(lod + l)));
    __m128 minified = _mm_cmpgt_ps(lambda, c);  // false for NaN: magnified
    __m128 at_top = _mm_and_ps(minified, _mm_cmpge_ps(lambda, top));
    __m128 mid = _mm_andnot_ps(at_top, minified);
    // In (c, top) λ > 0, so the truncation is floor(λ); elsewhere λ is replaced by 0.
    __m128 lm = _mm_and_ps(mid, lambda);
    __m128i fl = _mm_cvttps_epi32(lm);
    __m128 f = _mm_sub_ps(lm, _mm_cvtepi32_ps(fl));
    __m128i at_top_i = _mm_castps_si128(at_top);
    __m128i d1 = _mm_or_si128(_mm_and_si128(at_top_i, top_v), _mm_andnot_si128(at_top_i, fl));
    __m128i d2 = _mm_add_epi32(d1, _mm_and_si128(_mm_castps_si128(mid), _mm_set1_epi32(1)));
    auto pow2_neg = [&](__m128i k) { return _mm_castsi128_ps(_mm_slli_epi32(_mm_sub_epi32(bias, k), 23)); };
    __m128 r1[4], r2[4];
    linear4<WS, WT>(data, d1, pow2_neg(d1), base_w, base_h, s + l, t + l, ox, oy, r1);
    linear4<WS, WT>(data, d2, pow2_neg(d2), base_w, base_h, s + l, t + l, ox, oy, r2);
    __m128 blend = _mm_cmpgt_ps(f, zero), nf = _mm_sub_ps(one, f);
    for (int n = 0; n < 4; ++n) {
      __m128 mixed = _mm_add_ps(_mm_mul_ps(nf, r1[n]), _mm_mul_ps(f, r2[n]));  // τ = [1 − frac λ]τ1 + frac λ τ2
      _mm_storeu_ps(out[n] + l, _mm_or_ps(_mm_and_ps(blend, mixed), _mm_andnot_ps(blend, r1[n])));
    }
  }
}
#endif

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


// ---- the general path: every target, shadow and integer textures, one lane at a time ----

/// ES 3.0 §3.8.16 table 3.20: 1 when `dref OP D_t` holds.
inline float compare_depth(CompareFunc f, float dref, float d) {
  bool r = false;
  switch (f) {
    case CompareFunc::kLequal: r = dref <= d; break;
    case CompareFunc::kGequal: r = dref >= d; break;
    case CompareFunc::kLess: r = dref < d; break;
    case CompareFunc::kGreater: r = dref > d; break;
    case CompareFunc::kEqual: r = dref == d; break;
    case CompareFunc::kNotequal: r = dref != d; break;
    case CompareFunc::kAlways: r = true; break;
    case CompareFunc::kNever: r = false; break;
  }
  return r ? 1.0f : 0.0f;
}

/// A texel as the filter sees it: the comparison result (R; G = B = 0, A = 1) when comparing,
/// else the stored words unchanged (bit patterns for integer formats: copied, never converted).
inline void texel_value(const SamplePlan& p, const float* texel, float dref, float out[4]) {
  if (p.compare) {
    out[0] = compare_depth(p.compare_func, dref, texel[0]);
    out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
  } else {
    std::memcpy(out, texel, 4 * sizeof(float));
  }
}

/// NEAREST or LINEAR on one image with the sampler's s/t wraps (2D, array layers, ES2 cube faces).
void filter_2d(const SamplePlan& p, const LevelView& lv, bool linear, float s, float t, int ox, int oy, float dref,
               float* out) {
  const SamplerState& st = p.tex->sampler;
  if (!linear) {
    int i = wrap_index(st.wrap_s, floor_int(s * float(lv.width)) + ox, lv.width);
    int j = wrap_index(st.wrap_t, floor_int(t * float(lv.height)) + oy, lv.height);
    texel_value(p, lv.texel(i, j), dref, out);
    return;
  }
  float u = s * float(lv.width) - 0.5f, v = t * float(lv.height) - 0.5f;
  int iu = floor_int(u), iv = floor_int(v);
  float a = u - float(iu), b = v - float(iv);
  int i0 = iu + ox, j0 = iv + oy;
  int i1 = wrap_index(st.wrap_s, i0 + 1, lv.width), j1 = wrap_index(st.wrap_t, j0 + 1, lv.height);
  i0 = wrap_index(st.wrap_s, i0, lv.width);
  j0 = wrap_index(st.wrap_t, j0, lv.height);
  float t00[4], t10[4], t01[4], t11[4];
  texel_value(p, lv.texel(i0, j0), dref, t00);
  texel_value(p, lv.texel(i1, j0), dref, t10);
  texel_value(p, lv.texel(i0, j1), dref, t01);
  texel_value(p, lv.texel(i1, j1), dref, t11);
  blend4(a, b, t00, t10, t01, t11, out);
}

/// NEAREST or LINEAR within one 3D level (ES 3.0 §3.8.10.2, eq. 3.23), wraps s, t, r.
void filter_3d(const SamplePlan& p, const TextureLevel& l, bool linear, float s, float t, float r, int ox, int oy,
               int oz, float* out) {
  const SamplerState& st = p.tex->sampler;
  auto at = [&](int i, int j, int k) { return l.texels.data() + ((size_t(k) * l.height + j) * l.width + i) * 4; };
  if (!linear) {
    int i = wrap_index(st.wrap_s, floor_int(s * float(l.width)) + ox, l.width);
    int j = wrap_index(st.wrap_t, floor_int(t * float(l.height)) + oy, l.height);
    int k = wrap_index(st.wrap_r, floor_int(r * float(l.depth)) + oz, l.depth);
    std::memcpy(out, at(i, j, k), 4 * sizeof(float));
    return;
  }
  float u = s * float(l.width) - 0.5f, v = t * float(l.height) - 0.5f, w = r * float(l.depth) - 0.5f;
  int iu = floor_int(u), iv = floor_int(v), iw = floor_int(w);
  float a = u - float(iu), b = v - float(iv), c = w - float(iw);
  int i[2] = {wrap_index(st.wrap_s, iu + ox, l.width), wrap_index(st.wrap_s, iu + ox + 1, l.width)};
  int j[2] = {wrap_index(st.wrap_t, iv + oy, l.height), wrap_index(st.wrap_t, iv + oy + 1, l.height)};
  int k[2] = {wrap_index(st.wrap_r, iw + oz, l.depth), wrap_index(st.wrap_r, iw + oz + 1, l.depth)};
  float lo[4], hi[4];
  blend4(a, b, at(i[0], j[0], k[0]), at(i[1], j[0], k[0]), at(i[0], j[1], k[0]), at(i[1], j[1], k[0]), lo);
  blend4(a, b, at(i[0], j[0], k[1]), at(i[1], j[0], k[1]), at(i[0], j[1], k[1]), at(i[1], j[1], k[1]), hi);
  for (int n = 0; n < 4; ++n) out[n] = (1 - c) * lo[n] + c * hi[n];
}

// Table 3.21 as linear maps: (sc, tc, m) of a vector for a face, m the major-axis component
// with the face's sign (|ma| for a direction on that face). Being linear, the same map gives
// the derivatives of sc, tc and m.
inline void face_axes(int face, const float v[3], float out[3]) {
  switch (face) {
    case 0: out[0] = -v[2], out[1] = -v[1], out[2] = v[0]; break;   // +X
    case 1: out[0] = v[2], out[1] = -v[1], out[2] = -v[0]; break;   // -X
    case 2: out[0] = v[0], out[1] = v[2], out[2] = v[1]; break;     // +Y
    case 3: out[0] = v[0], out[1] = -v[2], out[2] = -v[1]; break;   // -Y
    case 4: out[0] = v[0], out[1] = -v[1], out[2] = v[2]; break;    // +Z
    default: out[0] = -v[0], out[1] = -v[1], out[2] = -v[2]; break; // -Z
  }
}

// The inverse with |ma| = 1: the direction through (sc, tc) of a face.
inline void face_direction(int face, float sc, float tc, float out[3]) {
  switch (face) {
    case 0: out[0] = 1, out[1] = -tc, out[2] = -sc; break;
    case 1: out[0] = -1, out[1] = -tc, out[2] = sc; break;
    case 2: out[0] = sc, out[1] = 1, out[2] = tc; break;
    case 3: out[0] = sc, out[1] = -1, out[2] = -tc; break;
    case 4: out[0] = sc, out[1] = -tc, out[2] = 1; break;
    default: out[0] = -sc, out[1] = -tc, out[2] = -1; break;
  }
}

int cube_face_of(float x, float y, float z) {
  float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  if (ax >= ay && ax >= az) return x >= 0 ? 0 : 1;
  if (ay >= az) return y >= 0 ? 2 : 3;
  return z >= 0 ? 4 : 5;
}

/// ES3 seamless: texel (i, j) of `face` on a level of side n, at most one of i, j one texel
/// outside the face: such a texel comes from the adjacent face (the texel centre turned back
/// into a direction and selected again).
const float* seamless_texel(const Texture& tex, int level, int face, int n, int i, int j) {
  if (i >= 0 && i < n && j >= 0 && j < n) return tex.level(level, face).texel(i, j);
  float sc = 2.0f * (float(i) + 0.5f) / float(n) - 1.0f, tc = 2.0f * (float(j) + 0.5f) / float(n) - 1.0f;
  float d[3];
  face_direction(face, sc, tc, d);
  CubeCoord o = select_cube_face(d[0], d[1], d[2]);
  int oi = std::clamp(floor_int(o.s * float(n)), 0, n - 1), oj = std::clamp(floor_int(o.t * float(n)), 0, n - 1);
  return tex.level(level, o.face).texel(oi, oj);
}

void filter_cube(const SamplePlan& p, int level, bool linear, const CubeCoord& c, float dref, float* out) {
  LevelView face = p.tex->level(level, c.face);
  if (!p.seamless) {
    // ES 2.0 §3.7.5: the selected face is then sampled as a 2D texture, its wraps included.
    filter_2d(p, face, linear, c.s, c.t, 0, 0, dref, out);
    return;
  }
  // ES 3.0 §3.8.10.1: the wraps are ignored; NEAREST stays on the face.
  int n = face.width;
  if (!linear) {
    int i = std::clamp(floor_int(c.s * float(n)), 0, n - 1), j = std::clamp(floor_int(c.t * float(n)), 0, n - 1);
    texel_value(p, face.texel(i, j), dref, out);
    return;
  }
  float u = c.s * float(n) - 0.5f, v = c.t * float(n) - 0.5f;
  // s, t lie in [0, 1] (|sc| <= |ma|), so i0 lies in [-1, n - 1]; the clamp only keeps a NaN
  // direction (undefined in GL) to one texel beyond the face.
  int iu = std::clamp(floor_int(u), -1, n - 1), iv = std::clamp(floor_int(v), -1, n - 1);
  float a = u - float(iu), b = v - float(iv);
  int is[2] = {iu, iu + 1}, js[2] = {iv, iv + 1};
  auto outside = [n](int k) { return k < 0 || k >= n; };
  float texels[2][2][4];
  int cx = -1, cy = -1;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      if (outside(is[x]) && outside(js[y])) {
        cx = x, cy = y;
        continue;
      }
      texel_value(p, seamless_texel(*p.tex, level, c.face, n, is[x], js[y]), dref, texels[y][x]);
    }
  if (cx >= 0) {
    // The corner texel the spec recommends: the mean of the three that exist.
    for (int k = 0; k < 4; ++k)
      texels[cy][cx][k] = (texels[cy][1 - cx][k] + texels[1 - cy][cx][k] + texels[1 - cy][1 - cx][k]) / 3.0f;
  }
  blend4(a, b, texels[0][0], texels[0][1], texels[1][0], texels[1][1], out);
}

/// One level of any target at the lane's coordinates.
void filter_level(const SamplePlan& p, int level, bool linear, const SampleRequest& r, const CubeCoord& cube,
                  int layer, float* out) {
  switch (p.target) {
    case TextureTarget::k2D:
      filter_2d(p, p.tex->level(level), linear, r.s, r.t, r.offset_x, r.offset_y, r.dref, out);
      return;
    case TextureTarget::k2DArray:
      filter_2d(p, p.tex->level(level, layer), linear, r.s, r.t, r.offset_x, r.offset_y, r.dref, out);
      return;
    case TextureTarget::k3D:
      filter_3d(p, p.tex->levels[size_t(level)], linear, r.s, r.t, r.r, r.offset_x, r.offset_y, r.offset_z, out);
      return;
    case TextureTarget::kCube: filter_cube(p, level, linear, cube, r.dref, out); return;
  }
}

/// Completeness of one level chain (ES 2.0 §3.7.10, ES 3.0 §3.8.13): levels base..q exist and
/// halve in width/height (and depth for 3D; 2D arrays keep their layer count, cube maps 6
/// square faces). Also checks that each level holds its texels (a malformed texture is
/// incomplete, never read out of bounds).
bool level_ok(const TextureLevel& l, TextureTarget target) {
  if (l.width <= 0 || l.height <= 0 || l.depth <= 0) return false;
  if (l.texels.size() != size_t(l.width) * size_t(l.height) * size_t(l.depth) * 4) return false;
  if (target == TextureTarget::k2D) return l.depth == 1;
  if (target == TextureTarget::kCube) return l.depth == kCubeFaces && l.width == l.height;
  return true;
}

}  // namespace

TextureRules es2_rules() {
  TextureRules r;
  r.es2_npot = true;
  r.half_threshold = true;
  return r;
}

TextureRules es3_rules() {
  TextureRules r;
  r.half_threshold = false;
  r.seamless_cube = true;
  r.float_depth_unfilterable = true;
  r.max_lod_bias = kMaxTextureLodBias;
  return r;
}

TextureRules desktop_rules() {
  TextureRules r;
  r.max_lod_bias = kMaxTextureLodBias;  // GL 2.1 eq. 3.18 clamps the bias as well
  return r;
}

CubeCoord select_cube_face(float rx, float ry, float rz) {
  CubeCoord c;
  c.face = cube_face_of(rx, ry, rz);
  float v[3] = {rx, ry, rz}, a[3];
  face_axes(c.face, v, a);
  c.s = 0.5f * (a[0] / a[2] + 1.0f);
  c.t = 0.5f * (a[1] / a[2] + 1.0f);
  return c;
}

float lod_from_gradients(const Texture& tex, float dsdx, float dtdx, float dsdy, float dtdy) {
  return lod_from_gradients(plan_sampling(tex, false), dsdx, dtdx, dsdy, dtdy);
}

float lod_from_gradients_3d(const SamplePlan& p, const float dx[3], const float dy[3]) {
  float x0 = dx[0] * p.base_w, x1 = dx[1] * p.base_h, x2 = dx[2] * p.base_d;
  float y0 = dy[0] * p.base_w, y1 = dy[1] * p.base_h, y2 = dy[2] * p.base_d;
  return std::log2(std::max(std::sqrt(x0 * x0 + x1 * x1 + x2 * x2), std::sqrt(y0 * y0 + y1 * y1 + y2 * y2)));
}

float lod_from_gradients_cube(const SamplePlan& p, const float dir[3], const float dx[3], const float dy[3]) {
  int face = cube_face_of(dir[0], dir[1], dir[2]);
  float a[3], qx[3], qy[3];
  face_axes(face, dir, a);
  face_axes(face, dx, qx);
  face_axes(face, dy, qy);
  // s = ½(sc/m + 1): ∂s = ½(∂sc · m - sc · ∂m) / m², likewise t; in texels of the face side.
  float m2 = a[2] * a[2], n = p.base_w;
  float dsx = 0.5f * (qx[0] * a[2] - a[0] * qx[2]) / m2 * n, dtx = 0.5f * (qx[1] * a[2] - a[1] * qx[2]) / m2 * n;
  float dsy = 0.5f * (qy[0] * a[2] - a[0] * qy[2]) / m2 * n, dty = 0.5f * (qy[1] * a[2] - a[1] * qy[2]) / m2 * n;
  return lod_from_texel_gradients(dsx, dtx, dsy, dty);
}

SamplePlan plan_sampling(const Texture& tex, bool es2) { return plan_sampling(tex, es2 ? es2_rules() : desktop_rules()); }

SamplePlan plan_sampling(const Texture& tex, const TextureRules& rules) {
  const SamplerState& s = tex.sampler;
  const TexelFormatInfo& info = format_info(tex.format);
  SamplePlan p;
  p.tex = &tex;
  p.target = tex.target;
  p.kind = info.kind;
  p.mipmapped = is_mipmapped(s.min_filter);
  p.mag_linear = is_linear(s.mag_filter);
  p.min_linear = is_linear(s.min_filter);
  p.mip_linear = s.min_filter == Filter::kNearestMipmapLinear || s.min_filter == Filter::kLinearMipmapLinear;
  // ES 2.0 §3.7.8: c = 0.5 for MAG LINEAR with a NEAREST_MIPMAP_* min filter, so that
  // magnification and the first mipmap level do not both filter the same way at λ just above 0.
  p.c = (rules.half_threshold && s.mag_filter == Filter::kLinear &&
         (s.min_filter == Filter::kNearestMipmapNearest || s.min_filter == Filter::kNearestMipmapLinear))
            ? 0.5f
            : 0.0f;
  p.min_lod = s.min_lod;
  p.max_lod = s.max_lod;
  p.max_lod_bias = rules.max_lod_bias;
  // §3.8.16: comparison applies to depth formats only (the scene rejects it on others).
  p.compare = s.compare && info.depth;
  p.compare_func = s.compare_func;
  p.seamless = rules.seamless_cube && tex.target == TextureTarget::kCube;
  p.base = s.base_level;
  // level_base must exist and be positive (ES 3.0 §3.8.13); ES 2.0's level 0 likewise (§3.8.2 (b)).
  if (p.base < 0 || p.base >= tex.level_count() || !level_ok(tex.levels[size_t(p.base)], tex.target)) {
    p.incomplete = true;
    return p;
  }
  const TextureLevel& b = tex.levels[size_t(p.base)];
  p.base_w = float(b.width);
  p.base_h = float(b.height);
  p.base_d = float(b.depth);
  p.q = p.base;
  // NEAREST / NEAREST_MIPMAP_NEAREST only: ES 3.0 §3.8.13 for formats that are not
  // texture-filterable (table 3.13): integer formats always, RGBA32F and depth textures read
  // without comparison under ES 3.0 rules.
  bool nearest_only = s.mag_filter == Filter::kNearest &&
                      (s.min_filter == Filter::kNearest || s.min_filter == Filter::kNearestMipmapNearest);
  bool unfilterable = info.kind != TexelKind::kFloat ||
                      (rules.float_depth_unfilterable && !info.filterable && !(info.depth && p.compare));
  bool npot = !is_pot(b.width) || !is_pot(b.height) || (tex.target == TextureTarget::k3D && !is_pot(b.depth));
  p.incomplete = (unfilterable && !nearest_only) ||
                 // ES 2.0 §3.8.2 (c)/(e): an NPOT texture (or cube map) with a non-CLAMP_TO_EDGE wrap
                 // or a mipmapped min filter samples (0, 0, 0, 1).
                 (rules.es2_npot && npot &&
                  (s.wrap_s != Wrap::kClampToEdge || s.wrap_t != Wrap::kClampToEdge || p.mipmapped));
  if (!p.incomplete && p.mipmapped) {
    // Mipmap completeness (ES 2.0 §3.7.10, ES 3.0 §3.8.13): levels base..q with
    // q = min(base + floor(log2(max size)), max_level) exist with the halving sizes (3D: depth
    // too), and level_base <= level_max.
    if (s.max_level < p.base) {
      p.incomplete = true;
    } else {
      bool is3d = tex.target == TextureTarget::k3D;
      int largest = std::max(b.width, b.height);
      if (is3d) largest = std::max(largest, b.depth);
      p.q = std::min(p.base + floor_log2(largest), s.max_level);
      for (int i = p.base + 1; i <= p.q && !p.incomplete; ++i) {
        int n = i - p.base;
        if (i >= tex.level_count()) {
          p.incomplete = true;
          break;
        }
        const TextureLevel& l = tex.levels[size_t(i)];
        int want_depth = is3d ? std::max(1, b.depth >> n) : b.depth;
        p.incomplete = !level_ok(l, tex.target) || l.width != std::max(1, b.width >> n) ||
                       l.height != std::max(1, b.height >> n) || l.depth != want_depth;
      }
    }
  }
  // With level_base only, the LOD only chooses between the mag and min filters.
  p.needs_lod = p.mipmapped || p.mag_linear != p.min_linear;
  return p;
}

bool linear_at(const Texture& tex, float lod) { return pick_levels(plan_sampling(tex, false), lod).linear; }

void incomplete_value(TexelKind kind, float out[4]) {
  if (kind == TexelKind::kFloat) {
    out[0] = out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
    return;
  }
  uint32_t bits[4] = {0, 0, 0, 1};
  std::memcpy(out, bits, sizeof bits);
}

void sample_2d(const SamplePlan& plan, const SampleRequest& req, float out[4]) {
  if (plan.incomplete) {
    incomplete_value(plan.kind, out);
    return;
  }
  Pick k = pick_levels(plan, req.lod);
  with_wraps(plan.tex->sampler, [&]<Wrap WS, Wrap WT>() {
    sample_picked<WS, WT>(plan, k, req.s, req.t, req.offset_x, req.offset_y, out);
  });
}

void sample_2d(const Texture& tex, const SampleRequest& req, float out[4]) {
  sample_2d(plan_sampling(tex, false), req, out);
}

void sample(const SamplePlan& plan, const SampleRequest& req, float out[4]) {
  if (plan.incomplete) {
    incomplete_value(plan.kind, out);
    return;
  }
  if (plan.target == TextureTarget::k2D && !plan.compare && plan.kind == TexelKind::kFloat) {
    sample_2d(plan, req, out);  // the optimized 2D path: the same arithmetic
    return;
  }
  Pick k = pick_levels(plan, req.lod);
  CubeCoord cube;
  int layer = 0;
  if (plan.target == TextureTarget::kCube) cube = select_cube_face(req.s, req.t, req.r);
  if (plan.target == TextureTarget::k2DArray) {
    // ES 3.0 §3.8.10: l = clamp(⌊r + 1/2⌋, 0, d - 1); written so NaN picks layer 0.
    float l = std::floor(req.r + 0.5f);
    layer = l >= float(plan.base_d - 1) ? int(plan.base_d) - 1 : l > 0 ? int(l) : 0;
  }
  filter_level(plan, k.d1, k.linear, req, cube, layer, out);
  if (k.f > 0) {
    float second[4];
    filter_level(plan, k.d2, k.linear, req, cube, layer, second);
    for (int c = 0; c < 4; ++c) out[c] = (1 - k.f) * out[c] + k.f * second[c];
  }
}

#if defined(__SSE2__)
/// LINEAR on one level, four lanes at a time: linear4 on level 0 of a one-level "chain"
/// (k = 0, scale 1, so its sizes are the level's), the scalar form's operations in its order.
template <Wrap WS, Wrap WT>
void linear_lanes4(const LevelView& lv, const float* s, const float* t, int ox, int oy, float* const out[4]) {
  const float* data[1] = {lv.texels};
  const __m128i level0 = _mm_setzero_si128();
  const __m128 unit = _mm_set1_ps(1.0f), w = _mm_set1_ps(float(lv.width)), h = _mm_set1_ps(float(lv.height));
  for (int l = 0; l < 64; l += 4) {
    __m128 r[4];
    linear4<WS, WT>(data, level0, unit, w, h, s + l, t + l, ox, oy, r);
    for (int n = 0; n < 4; ++n) _mm_storeu_ps(out[n] + l, r[n]);
  }
}
#endif

void sample_2d_lanes(const Texture& tex, const float* s, const float* t, int offset_x, int offset_y,
                     float* const out[4]) {
  // Only called when the mag and min filters agree and no mipmap is read: the LOD cannot matter.
  LevelView lv = tex.level(std::clamp(tex.sampler.base_level, 0, tex.level_count() - 1));
  bool linear = is_linear(tex.sampler.mag_filter);
  with_wraps(tex.sampler, [&]<Wrap WS, Wrap WT>() {
#if defined(__SSE2__)
    // The four-lane form where its address arithmetic is the scalar one: REPEAT as a mask
    // needs a POT side, and j * width stays exact in floats up to 2^24 texels.
    if constexpr (WS != Wrap::kMirroredRepeat && WT != Wrap::kMirroredRepeat) {
      if (linear && (WS != Wrap::kRepeat || is_pot(lv.width)) && (WT != Wrap::kRepeat || is_pot(lv.height)) &&
          double(lv.width) * double(lv.height) <= double(1 << 24)) {
        linear_lanes4<WS, WT>(lv, s, t, offset_x, offset_y, out);
        return;
      }
    }
#endif
    if (linear) lanes<WS, WT, true>(lv, s, t, offset_x, offset_y, out);
    else lanes<WS, WT, false>(lv, s, t, offset_x, offset_y, out);
  });
}

void sample_2d_lod_lanes(const SamplePlan& plan, const float* s, const float* t, const float* lod, int offset_x,
                         int offset_y, float* const out[4]) {
  with_wraps(plan.tex->sampler,
             [&]<Wrap WS, Wrap WT>() {
#if defined(__SSE2__)
               // Trilinear on a POT chain with REPEAT/CLAMP_TO_EDGE: the four-lane form. POT keeps
               // REPEAT a mask and the level sizes base >> k; <= 2^24 texels keeps j * width exact
               // in floats; at most 32 levels fit the table.
               if constexpr (WS != Wrap::kMirroredRepeat && WT != Wrap::kMirroredRepeat) {
                 if (plan.mag_linear && plan.min_linear && plan.mipmapped && plan.mip_linear &&
                     is_pot(int(plan.base_w)) && is_pot(int(plan.base_h)) &&
                     double(plan.base_w) * double(plan.base_h) <= double(1 << 24) && plan.q - plan.base < 32) {
                   trilinear_lanes<WS, WT>(plan, s, t, lod, offset_x, offset_y, out);
                   return;
                 }
               }
#endif
               if (plan.mag_linear && plan.min_linear) lod_lanes<WS, WT, 1>(plan, s, t, lod, offset_x, offset_y, out);
               else if (!plan.mag_linear && !plan.min_linear)
                 lod_lanes<WS, WT, 2>(plan, s, t, lod, offset_x, offset_y, out);
               else lod_lanes<WS, WT, 0>(plan, s, t, lod, offset_x, offset_y, out);
             });
}

void fetch_texel(const SamplePlan& plan, int x, int y, int z, int lod, float out[4]) {
  if (plan.incomplete) {
    incomplete_value(plan.kind, out);
    return;
  }
  std::memset(out, 0, 4 * sizeof(float));
  // Levels level_base..q with q = min(level_base + ⌊log2 max size⌋, level_max) (§3.8.10.4,
  // whatever the min filter), and only a level present at its chain size: the rest is
  // undefined in the spec and reads 0 here.
  const Texture& tex = *plan.tex;
  const TextureLevel& b = tex.levels[size_t(plan.base)];
  bool is3d = plan.target == TextureTarget::k3D;
  int largest = std::max(b.width, b.height);
  if (is3d) largest = std::max(largest, b.depth);
  int q = std::min(plan.base + floor_log2(largest), tex.sampler.max_level);
  if (lod < 0 || lod > q - plan.base || plan.base + lod >= tex.level_count()) return;
  const TextureLevel& l = tex.levels[size_t(plan.base + lod)];
  if (!level_ok(l, plan.target) || l.width != std::max(1, b.width >> lod) || l.height != std::max(1, b.height >> lod) ||
      l.depth != (is3d ? std::max(1, b.depth >> lod) : b.depth))
    return;
  int slices = plan.target == TextureTarget::k3D || plan.target == TextureTarget::k2DArray ? l.depth : 1;
  if (x < 0 || y < 0 || z < 0 || x >= l.width || y >= l.height || z >= slices) return;
  std::memcpy(out, l.texels.data() + ((size_t(z) * l.height + y) * l.width + x) * 4, 4 * sizeof(float));
}

void texture_size(const Texture& tex, int lod, int out[3]) {
  out[0] = out[1] = out[2] = 0;
  int base = tex.sampler.base_level;
  if (base < 0 || base >= tex.level_count()) return;
  const TextureLevel& b = tex.levels[size_t(base)];
  int n = std::clamp(lod, 0, 30);
  out[0] = std::max(1, b.width >> n);
  out[1] = std::max(1, b.height >> n);
  if (tex.target == TextureTarget::k3D) out[2] = std::max(1, b.depth >> n);
  else if (tex.target == TextureTarget::k2DArray) out[2] = b.depth;  // layers do not shrink
}

}  // namespace fragcheck::texture
