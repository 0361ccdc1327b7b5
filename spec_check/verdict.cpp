// judge (verdict.h).
#include "spec_check/verdict.h"

#include "interp/framebuffer.h"

namespace fragcheck::spec_check {

EngineVerdict judge(const PixelBounds& b, const compare::EngineImage& image, std::vector<PixelVerdict>* per_pixel) {
  EngineVerdict v;
  if (image.width != b.width || image.height != b.height) return v;
  const size_t pixels = size_t(b.width) * b.height;
  std::vector<PixelVerdict> scratch;
  std::vector<PixelVerdict>& map = per_pixel ? *per_pixel : scratch;
  map.assign(per_pixel ? pixels : 0, PixelVerdict::kNotCovered);
  auto mark = [&](size_t p, PixelVerdict pv) {
    if (per_pixel) map[p] = pv;
  };
  for (size_t p = 0; p < pixels; ++p) {
    const bool engine_covers = image.covered.empty() || image.covered[p];
    const PixelStatus s = b.status[p];
    if (s == PixelStatus::kNotCovered) {
      if (engine_covers && !image.covered.empty()) {
        ++v.coverage_differs;
        mark(p, PixelVerdict::kCoverageDiffers);
      }
      continue;
    }
    if (!engine_covers) {
      ++v.coverage_differs;
      mark(p, PixelVerdict::kCoverageDiffers);
      continue;
    }
    if (s == PixelStatus::kEdge) {
      ++v.edge;
      mark(p, PixelVerdict::kEdge);
      continue;
    }
    if (s == PixelStatus::kUnbounded) {
      ++v.unbounded;
      mark(p, PixelVerdict::kUnbounded);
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
    mark(p, in ? PixelVerdict::kInside : PixelVerdict::kOutside);
  }
  return v;
}

std::vector<uint8_t> verdict_map_rgb(const std::vector<PixelVerdict>& per_pixel) {
  static constexpr uint8_t kColours[6][3] = {
      {0, 0, 0}, {0, 96, 0}, {255, 0, 0}, {255, 0, 255}, {96, 96, 96}, {255, 255, 0}};
  std::vector<uint8_t> rgb(per_pixel.size() * 3);
  for (size_t p = 0; p < per_pixel.size(); ++p)
    for (int k = 0; k < 3; ++k) rgb[p * 3 + size_t(k)] = kColours[size_t(per_pixel[p])][k];
  return rgb;
}

}  // namespace fragcheck::spec_check
