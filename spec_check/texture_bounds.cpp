// lookup_bounds (texture_bounds.h).
#include "spec_check/texture_bounds.h"

#include <algorithm>
#include <cmath>

#include "reference/spec_bounds/primitives.h"

namespace fragcheck::spec_check {

namespace sb = reference::spec_bounds;

namespace {

/// Footprints larger than this many texels take the whole level's hull instead of a scan.
constexpr double kScanLimit = 4096;

/// The texel columns (or rows) wrap mode `w` maps index i to, for a level of `size` texels.
int wrap_index(texture::Wrap w, int i, int size) {
  switch (w) {
    case texture::Wrap::kClampToEdge: return std::clamp(i, 0, size - 1);
    case texture::Wrap::kRepeat: return ((i % size) + size) % size;
    case texture::Wrap::kMirroredRepeat: {
      const int period = 2 * size;
      const int k = ((i % period) + period) % period;
      return k < size ? k : period - 1 - k;
    }
  }
  return 0;
}

/// The texel indices a coordinate interval in [lo, hi] (normalized) may read on an axis of
/// `size` texels: nearest's floor(u) and linear's floor(u - 1/2) and the one after, for every u.
/// False: the whole axis (the span covers it, or a bound is not finite).
bool axis_span(const Interval& c, int size, double* first, double* last) {
  if (c.nan || !c.has_numbers() || !std::isfinite(c.lo) || !std::isfinite(c.hi)) return false;
  *first = std::floor(c.lo * size - 0.5) - 1;  // one more on each side: the coordinate's own
  *last = std::floor(c.hi * size - 0.5) + 2;   // scaling rounds in the implementation too
  return *last - *first + 1 < size;
}

struct Hull {
  double lo[4], hi[4];
  Hull() {
    for (int k = 0; k < 4; ++k) {
      lo[k] = std::numeric_limits<double>::infinity();
      hi[k] = -std::numeric_limits<double>::infinity();
    }
  }
  void add(const float* t) {
    for (int k = 0; k < 4; ++k) {
      lo[k] = std::min(lo[k], double(t[k]));
      hi[k] = std::max(hi[k], double(t[k]));
    }
  }
};

void add_level(const texture::Texture& tex, int level, const Interval& s, const Interval& t, Hull* hull) {
  const texture::LevelView v = tex.level(level);
  double s0, s1, t0, t1;
  const bool s_part = axis_span(s, v.width, &s0, &s1), t_part = axis_span(t, v.height, &t0, &t1);
  const double cols = s_part ? s1 - s0 + 1 : v.width, rows = t_part ? t1 - t0 + 1 : v.height;
  if (cols * rows > kScanLimit || (!s_part && !t_part)) {
    for (int y = 0; y < v.height; ++y)
      for (int x = 0; x < v.width; ++x) hull->add(v.texel(x, y));
    return;
  }
  for (double yy = t_part ? t0 : 0; yy <= (t_part ? t1 : v.height - 1); ++yy)
    for (double xx = s_part ? s0 : 0; xx <= (s_part ? s1 : v.width - 1); ++xx) {
      const int x = s_part ? wrap_index(tex.sampler.wrap_s, int(xx), v.width) : int(xx);
      const int y = t_part ? wrap_index(tex.sampler.wrap_t, int(yy), v.height) : int(yy);
      hull->add(v.texel(x, y));
    }
}

}  // namespace

bool lookup_bounds(const texture::Texture* tex, const texture::TextureRules& rules, const ir::TexOp& op,
                   const LookupOperands& in, Interval out[4], std::string* why) {
  if (op.dim != ir::SamplerDim::k2D || op.shadow) {
    *why = "a lookup other than 2D without comparison (not bounded yet)";
    return false;
  }
  texture::SamplePlan plan;
  if (tex && tex->target == texture::TextureTarget::k2D) plan = texture::plan_sampling(*tex, rules);
  if (!tex || tex->target != texture::TextureTarget::k2D || plan.incomplete) {
    float v[4];
    texture::incomplete_value(tex ? plan.kind : texture::TexelKind::kFloat, v);
    if (op.kind == ir::TexKind::kSize) {
      for (int k = 0; k < 4; ++k) out[k] = Interval::point(0);
      return true;
    }
    for (int k = 0; k < 4; ++k) out[k] = Interval::point(op.result == ir::ScalarType::kFloat ? double(v[k]) : 0.0);
    if (op.result != ir::ScalarType::kFloat) out[3] = Interval::point(1);
    return true;
  }
  if (op.kind == ir::TexKind::kSize) {
    const Interval& lod = in.lod_or_bias;
    if (lod.nan || !lod.has_numbers() || lod.lo != lod.hi) {
      *why = "textureSize of an uncertain level";
      return false;
    }
    int size[3];
    texture::texture_size(*tex, int(lod.lo), size);
    for (int k = 0; k < 4; ++k) out[k] = Interval::point(k < 3 ? double(size[k]) : 0.0);
    return true;
  }

  Interval s = in.coord[0], t = in.coord[1];
  if (op.projective) {
    const Interval& q = in.coord[op.coord_count - 1];
    s = sb::div(s, q, sb::Precision::kHigh);
    t = sb::div(t, q, sb::Precision::kHigh);
  }
  Hull hull;
  if (op.kind == ir::TexKind::kFetch) {
    // Integer texel coordinates on level_base + lod; outside the level the spec leaves the
    // value undefined, so an uncertain coordinate that may leave it has no bound.
    const Interval& lod = in.lod_or_bias;
    if (!lod.has_numbers() || lod.nan || lod.lo != lod.hi) {
      *why = "texelFetch on an uncertain level";
      return false;
    }
    const int level = plan.base + int(lod.lo);
    if (level < plan.base || level > plan.q || level >= tex->level_count()) {
      *why = "texelFetch outside the texture's levels (undefined)";
      return false;
    }
    const texture::LevelView v = tex->level(level);
    const double x0 = in.coord[0].lo + op.offset[0], x1 = in.coord[0].hi + op.offset[0];
    const double y0 = in.coord[1].lo + op.offset[1], y1 = in.coord[1].hi + op.offset[1];
    if (!(x0 >= 0 && y0 >= 0 && x1 < v.width && y1 < v.height) || (x1 - x0 + 1) * (y1 - y0 + 1) > kScanLimit) {
      *why = "texelFetch that may read outside the level (undefined)";
      return false;
    }
    for (double y = y0; y <= y1; ++y)
      for (double x = x0; x <= x1; ++x) hull.add(v.texel(int(x), int(y)));
  } else {
    // Offsets move the footprint by whole texels of the level read: widen by them.
    const int last = plan.mipmapped ? std::min(plan.q, tex->level_count() - 1) : plan.base;
    for (int level = plan.base; level <= last; ++level) {
      const texture::LevelView v = tex->level(level);
      Interval sl = s, tl = t;
      if (op.offset[0] && sl.has_numbers()) {
        sl.lo += double(std::min(0, op.offset[0])) / v.width;
        sl.hi += double(std::max(0, op.offset[0])) / v.width;
      }
      if (op.offset[1] && tl.has_numbers()) {
        tl.lo += double(std::min(0, op.offset[1])) / v.height;
        tl.hi += double(std::max(0, op.offset[1])) / v.height;
      }
      add_level(*tex, level, sl, tl, &hull);
    }
  }
  for (int k = 0; k < 4; ++k) {
    Interval r = Interval::of(hull.lo[k], hull.hi[k]);
    // Integer texels are their bit patterns in the float storage.
    if (op.result == ir::ScalarType::kFloat) {
      // The texel's own conversion to float (c / 255 for UNORM8) is correctly rounded at
      // most: one binary32 ULP either way.
      r = sb::format_of(sb::Precision::kHigh).round_out(
          Interval::of(std::nextafter(r.lo, -INFINITY), std::nextafter(r.hi, INFINITY)));
    }
    out[k] = r;
  }
  if (op.result != ir::ScalarType::kFloat) {
    *why = "integer texture lookups (not bounded yet)";
    return false;
  }
  return true;
}

}  // namespace fragcheck::spec_check
