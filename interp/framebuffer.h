// The render target: float32 RGBA per draw buffer kept unclamped for analysis, a float depth
// buffer, and the RGBA8 view every comparison with a GL implementation uses.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fragcheck::interp {

/// GL's float -> UNORM8 rule: round(clamp(v, 0, 1) * 255) with the product in binary32 and
/// ties to even (what Mesa does, and what dEQP's readback expects). NaN becomes 0.
uint8_t to_unorm8(float v);

struct Framebuffer {
  int width = 0, height = 0;
  std::vector<std::vector<float>> color;  // per draw buffer: width*height*4, row 0 = bottom
  std::vector<float> depth;               // width*height, window z in [0,1]

  Framebuffer() = default;
  Framebuffer(int w, int h, int draw_buffers = 1);

  void clear_color(std::array<float, 4> c);
  void clear_depth(float d);
  const float* pixel(int x, int y, int buffer = 0) const {
    return &color[buffer][(size_t(y) * width + x) * 4];
  }
  float* pixel(int x, int y, int buffer = 0) { return &color[buffer][(size_t(y) * width + x) * 4]; }
  std::array<uint8_t, 4> rgba8(int x, int y, int buffer = 0) const;
  /// Whole buffer as RGBA8, row 0 = bottom.
  std::vector<uint8_t> to_rgba8(int buffer = 0) const;
};

}  // namespace fragcheck::interp
