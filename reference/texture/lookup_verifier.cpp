#include "reference/texture/lookup_verifier.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "reference/texture/sampler_detail.h"

namespace fragcheck::reference {
namespace {

using namespace detail;

// Per-channel range of colours one candidate (texel or quad) can produce at one level.
struct Range {
  glm::dvec4 lo, hi;
};

// One LINEAR quad with its admissible weight box (a NEAREST texel is a quad of one texel).
struct Quad {
  glm::dvec4 t00, t10, t01, t11;
  glm::dvec2 alpha, beta;  // [lo, hi]
  Range range;             // per channel over the whole box
};

// Depth of the correlated search in one level's weight box: boxes down to 2^-8 of it.
constexpr int kSearchDepth = 8;

constexpr double kMaxCandidates = 65536.0;

double coordinate_error(double c, int bits) {
  if (c == 0.0 || !std::isfinite(c)) return 0.0;
  return std::ldexp(1.0, std::ilogb(c) + 1 - bits);
}

// [min, max] of u (or v) at a level of `size` texels, per computeNonNormalizedCoordBounds.
glm::dvec2 texel_bounds(double c, int size, const CoordPrecision& precision) {
  const double err = coordinate_error(c, precision.coord_bits);
  const double fixed = std::ldexp(1.0, -precision.uvw_bits);
  return {(c - err) * size - fixed, (c + err) * size + fixed};
}

// Weight range of a LINEAR quad starting at i0 for u in [u.x, u.y].
glm::dvec2 weight_range(double i0, glm::dvec2 u) {
  return {std::clamp(u.x - 0.5 - i0, 0.0, 1.0), std::clamp(u.y - 0.5 - i0, 0.0, 1.0)};
}

void add_corner(Range& range, glm::dvec4 value, bool& first) {
  if (first) {
    range.lo = range.hi = value;
    first = false;
    return;
  }
  range.lo = glm::min(range.lo, value);
  range.hi = glm::max(range.hi, value);
}

glm::dvec4 bilinear(const Quad& q, double a, double b) {
  return (1 - a) * (1 - b) * q.t00 + a * (1 - b) * q.t10 + (1 - a) * b * q.t01 + a * b * q.t11;
}

// Per channel, a bilinear blend over a box of (α, β) ranges between its corner values.
Range box_range(const Quad& q, glm::dvec2 alpha, glm::dvec2 beta) {
  Range range{};
  bool first = true;
  for (double a : {alpha.x, alpha.y}) {
    for (double b : {beta.x, beta.y}) add_corner(range, bilinear(q, a, b), first);
  }
  return range;
}

std::vector<Quad> level_candidates(const Lookup& lookup, const TextureLevel& level,
                                   Filter filter, glm::dvec2 coord,
                                   const CoordPrecision& precision) {
  const glm::dvec2 u = texel_bounds(coord.x, level.width, precision);
  const glm::dvec2 v = texel_bounds(coord.y, level.height, precision);
  const SamplerState& sampler = *lookup.sampler;
  std::vector<Quad> out;
  auto index = [&](double k, int size, Wrap wrap) {
    return wrap_index(k, size, wrap, Api::kGles3);  // texel-index form: see the header
  };
  const bool nearest = filter == Filter::kNearest;
  const double shift = nearest ? 0.0 : 0.5;
  const double i_lo = std::floor(u.x - shift), i_hi = std::floor(u.y - shift);
  const double j_lo = std::floor(v.x - shift), j_hi = std::floor(v.y - shift);
  if ((i_hi - i_lo + 1) * (j_hi - j_lo + 1) > kMaxCandidates) {
    throw std::invalid_argument("is_lookup_valid: coordinate precision too loose");
  }
  for (double j0 = j_lo; j0 <= j_hi; ++j0) {
    for (double i0 = i_lo; i0 <= i_hi; ++i0) {
      Quad q{};
      const int ia = index(i0, level.width, sampler.s);
      const int ja = index(j0, level.height, sampler.t);
      if (nearest) {
        q.t00 = q.t10 = q.t01 = q.t11 = fetch(lookup, level, ia, ja, 0);
        q.alpha = q.beta = glm::dvec2(0.0);
      } else {
        const int ib = index(i0 + 1, level.width, sampler.s);
        const int jb = index(j0 + 1, level.height, sampler.t);
        q.t00 = fetch(lookup, level, ia, ja, 0);
        q.t10 = fetch(lookup, level, ib, ja, 0);
        q.t01 = fetch(lookup, level, ia, jb, 0);
        q.t11 = fetch(lookup, level, ib, jb, 0);
        q.alpha = weight_range(i0, u);
        q.beta = weight_range(j0, v);
      }
      q.range = box_range(q, q.alpha, q.beta);
      out.push_back(q);
    }
  }
  return out;
}

bool matches(const Range& range, glm::dvec4 colour, glm::dvec4 threshold) {
  for (int c = 0; c < 4; ++c) {
    if (threshold[c] < 0.0) continue;
    if (colour[c] < range.lo[c] - threshold[c] || colour[c] > range.hi[c] + threshold[c]) {
      return false;
    }
  }
  return true;
}

// Whether some (α, β) in the box gives `colour` with all channels at once: a box whose
// per-channel range misses the colour is dropped, a box whose centre matches is a witness,
// other boxes are split in four down to kSearchDepth, where the per-channel test decides.
bool bilinear_search(const Quad& q, glm::dvec2 alpha, glm::dvec2 beta, int depth,
                     glm::dvec4 colour, glm::dvec4 threshold) {
  if (!matches(box_range(q, alpha, beta), colour, threshold)) return false;
  const double am = 0.5 * (alpha.x + alpha.y), bm = 0.5 * (beta.x + beta.y);
  const glm::dvec4 centre = bilinear(q, am, bm);
  if (matches(Range{centre, centre}, colour, threshold) || depth == 0) return true;
  for (glm::dvec2 a : {glm::dvec2(alpha.x, am), glm::dvec2(am, alpha.y)}) {
    for (glm::dvec2 b : {glm::dvec2(beta.x, bm), glm::dvec2(bm, beta.y)}) {
      if (bilinear_search(q, a, b, depth - 1, colour, threshold)) return true;
    }
  }
  return false;
}

bool any_matches(const std::vector<Quad>& candidates, glm::dvec4 colour, glm::dvec4 threshold) {
  return std::any_of(candidates.begin(), candidates.end(), [&](const Quad& q) {
    return bilinear_search(q, q.alpha, q.beta, kSearchDepth, colour, threshold);
  });
}

// Two levels blended with f in [f.x, f.y]: the blend is linear in each texel value and in f,
// so its per-channel range is spanned by the corners.
bool any_blend_matches(const std::vector<Quad>& first, const std::vector<Quad>& second,
                       glm::dvec2 f, glm::dvec4 colour, glm::dvec4 threshold) {
  for (const Quad& qa : first) {
    for (const Quad& qb : second) {
      const Range& a = qa.range;
      const Range& b = qb.range;
      Range range{};
      bool initial = true;
      for (double w : {f.x, f.y}) {
        for (const glm::dvec4& x : {a.lo, a.hi}) {
          for (const glm::dvec4& y : {b.lo, b.hi}) add_corner(range, (1 - w) * x + w * y, initial);
        }
      }
      // Corners mix lo/hi of all channels at once; per channel the extremes are among them.
      if (matches(range, colour, threshold)) return true;
    }
  }
  return false;
}

}  // namespace

glm::dvec2 lambda_bounds_2d(const Texture2D& texture, const SamplerState& sampler, Api api,
                            glm::dvec2 dx, glm::dvec2 dy) {
  const int base = base_level(sampler, api);
  if (static_cast<std::size_t>(base) >= texture.levels.size()) {
    throw std::invalid_argument("lambda_bounds_2d: the texture has no level_base");
  }
  const TextureLevel& level = texture.levels[static_cast<std::size_t>(base)];
  const double w = level.width, h = level.height;
  const double m_u = std::max(std::abs(dx.x * w), std::abs(dy.x * w));
  const double m_v = std::max(std::abs(dx.y * h), std::abs(dy.y * h));
  return {std::log2(std::max(m_u, m_v)), std::log2(m_u + m_v)};
}

bool is_lookup_valid(const Texture2D& texture, const SamplerState& sampler, Api api,
                     glm::dvec2 coord, const CoordPrecision& coord_precision,
                     glm::dvec2 lod_range, glm::dvec4 colour, glm::dvec4 colour_threshold,
                     double dref) {
  if (!is_complete_2d(texture, sampler, api)) {
    return matches(Range{kIncompleteTextureColor, kIncompleteTextureColor}, colour,
                   colour_threshold);
  }
  if (lod_range.x > lod_range.y || std::isnan(lod_range.x) || std::isnan(lod_range.y)) {
    throw std::invalid_argument("is_lookup_valid: empty or NaN LOD range");
  }
  // GL leaves non-finite coordinates undefined: there is nothing to verify against.
  if (!std::isfinite(coord.x) || !std::isfinite(coord.y)) {
    throw std::invalid_argument("is_lookup_valid: non-finite coordinate");
  }
  const Lookup lookup{api, &sampler, dref};
  const int base = base_level(sampler, api);
  const double c = half_threshold(sampler, api) ? 0.5 : 0.0;
  auto level = [&](int d) -> const TextureLevel& {
    return texture.levels[static_cast<std::size_t>(d)];
  };
  if (lod_range.x <= c &&
      any_matches(level_candidates(lookup, level(base), sampler.mag, coord, coord_precision),
                  colour, colour_threshold)) {
    return true;
  }
  if (lod_range.y <= c) return false;
  const Filter filter = within_level_filter(sampler.min);
  if (!is_mipmapped(sampler.min)) {
    return any_matches(level_candidates(lookup, level(base), filter, coord, coord_precision),
                       colour, colour_threshold);
  }
  const int q = last_level_2d(texture.levels, sampler, api);
  // The minified part of the range: (c, lod_hi]; select_levels is monotonic in λ.
  const double lo = std::max(lod_range.x, std::nextafter(c, 1.0));
  const double hi = lod_range.y;
  if (sampler.min == Filter::kNearestMipmapNearest || sampler.min == Filter::kLinearMipmapNearest) {
    const int d_lo = select_levels(sampler, api, base, q, lo).d1;
    int d_hi = select_levels(sampler, api, base, q, hi).d1;
    // ES3 footnote 4 also allows ⌊level_base + λ + ½⌋.
    d_hi = std::max(d_hi, std::min(q, static_cast<int>(std::floor(std::min(
                                          static_cast<double>(q), base + hi + 0.5)))));
    for (int d = d_lo; d <= d_hi; ++d) {
      if (any_matches(level_candidates(lookup, level(d), filter, coord, coord_precision), colour,
                      colour_threshold)) {
        return true;
      }
    }
    return false;
  }
  // *_MIPMAP_LINEAR: level pairs (d, d + 1) for base + λ in [d, d + 1), and q alone at λ >= q.
  const double level_lo = base + lo, level_hi = base + hi;
  if (level_hi >= q &&
      any_matches(level_candidates(lookup, level(q), filter, coord, coord_precision), colour,
                  colour_threshold)) {
    return true;
  }
  const int d_first = std::clamp(static_cast<int>(std::floor(std::min(level_lo, 1e9))), base, q);
  const int d_last = std::clamp(static_cast<int>(std::floor(std::min(level_hi, 1e9))), base, q);
  for (int d = d_first; d <= d_last && d < q; ++d) {
    const glm::dvec2 f(std::clamp(level_lo - d, 0.0, 1.0), std::clamp(level_hi - d, 0.0, 1.0));
    if (any_blend_matches(level_candidates(lookup, level(d), filter, coord, coord_precision),
                          level_candidates(lookup, level(d + 1), filter, coord, coord_precision),
                          f, colour, colour_threshold)) {
      return true;
    }
  }
  return false;
}

}  // namespace fragcheck::reference
