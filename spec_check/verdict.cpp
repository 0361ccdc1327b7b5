// judge (verdict.h).
#include "spec_check/verdict.h"

#include "interp/framebuffer.h"

namespace fragcheck::spec_check {

EngineVerdict judge(const PixelBounds& b, const compare::EngineImage& image) {
  EngineVerdict v;
  if (image.width != b.width || image.height != b.height) return v;
  const size_t pixels = size_t(b.width) * b.height;
  for (size_t p = 0; p < pixels; ++p) {
    const bool engine_covers = image.covered.empty() || image.covered[p];
    const PixelStatus s = b.status[p];
    if (s == PixelStatus::kNotCovered) {
      if (engine_covers && !image.covered.empty()) ++v.coverage_differs;
      continue;
    }
    if (!engine_covers) {
      ++v.coverage_differs;
      continue;
    }
    if (s == PixelStatus::kEdge) {
      ++v.edge;
      continue;
    }
    if (s == PixelStatus::kUnbounded) {
      ++v.unbounded;
      continue;
    }
    ++v.judged;
    bool in = true;
    for (int k = 0; k < b.channels; ++k) {
      const uint8_t got = image.rgba8.empty() ? interp::to_unorm8(image.rgba[p * 4 + size_t(k)]) : image.rgba8[p * 4 + size_t(k)];
      const uint8_t lo = b.lo[p * 4 + size_t(k)], hi = b.hi[p * 4 + size_t(k)];
      if (got >= lo && got <= hi) continue;
      if (in && v.first_outside.size() < 10)
        v.first_outside.push_back({int(p % size_t(b.width)), int(p / size_t(b.width)), k, got, lo, hi});
      in = false;
    }
    if (in) ++v.inside;
    else ++v.outside;
  }
  return v;
}

}  // namespace fragcheck::spec_check
