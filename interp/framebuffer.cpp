#include "interp/framebuffer.h"

#include <algorithm>
#include <cmath>

namespace fragcheck::interp {

uint8_t to_unorm8(float v) {
  if (!(v > 0.0f)) return 0;  // also NaN
  if (v >= 1.0f) return 255;
  float scaled = v * 255.0f;  // the product in binary32, as Mesa computes it
  return uint8_t(std::nearbyint(scaled));
}

Framebuffer::Framebuffer(int w, int h, int draw_buffers) : width(w), height(h) {
  color.assign(size_t(std::max(1, draw_buffers)), std::vector<float>(size_t(w) * h * 4, 0.0f));
  depth.assign(size_t(w) * h, 1.0f);
}

void Framebuffer::clear_color(std::array<float, 4> c) {
  for (auto& buf : color)
    for (size_t p = 0; p < buf.size(); p += 4) std::copy(c.begin(), c.end(), buf.begin() + long(p));
}

void Framebuffer::clear_depth(float d) { std::fill(depth.begin(), depth.end(), std::clamp(d, 0.0f, 1.0f)); }

std::array<uint8_t, 4> Framebuffer::rgba8(int x, int y, int buffer) const {
  const float* p = pixel(x, y, buffer);
  return {to_unorm8(p[0]), to_unorm8(p[1]), to_unorm8(p[2]), to_unorm8(p[3])};
}

std::vector<uint8_t> Framebuffer::to_rgba8(int buffer) const {
  std::vector<uint8_t> out(size_t(width) * height * 4);
  const auto& c = color[buffer];
  for (size_t k = 0; k < out.size(); ++k) out[k] = to_unorm8(c[k]);
  return out;
}

}  // namespace fragcheck::interp
