#include "interp/texture_mipmap.h"

#include <algorithm>
#include <cmath>

namespace fragcheck::interp {

namespace {

/// One axis of the blit: for each destination index, the two source indices and the weight.
struct Tap {
  int i0, i1;
  float a;
};

std::vector<Tap> taps(int src, int dst) {
  std::vector<Tap> out(static_cast<size_t>(dst));
  for (int i = 0; i < dst; ++i) {
    float s = (float(i) + 0.5f) / float(dst);  // the new level's texel centre
    float u = s * float(src) - 0.5f;
    float f = std::floor(u);
    int i0 = int(f);
    out[size_t(i)] = {std::clamp(i0, 0, src - 1), std::clamp(i0 + 1, 0, src - 1), u - f};
  }
  return out;
}

MipImage8 halve(const MipImage8& src) {
  MipImage8 d;
  d.width = std::max(1, src.width / 2);
  d.height = std::max(1, src.height / 2);
  d.rgba8.resize(size_t(d.width) * d.height * 4);
  std::vector<Tap> tx = taps(src.width, d.width), ty = taps(src.height, d.height);
  auto at = [&](int x, int y, int k) { return float(src.rgba8[(size_t(y) * src.width + x) * 4 + k]) * (1.0f / 255.0f); };
  for (int y = 0; y < d.height; ++y) {
    const Tap& v = ty[size_t(y)];
    for (int x = 0; x < d.width; ++x) {
      const Tap& u = tx[size_t(x)];
      for (int k = 0; k < 4; ++k) {
        float a0 = at(u.i0, v.i0, k), a1 = at(u.i1, v.i0, k);
        float b0 = at(u.i0, v.i1, k), b1 = at(u.i1, v.i1, k);
        float top = a0 + u.a * (a1 - a0);  // x first ...
        float bottom = b0 + u.a * (b1 - b0);
        float val = top + v.a * (bottom - top);  // ... then y
        float scaled = val * 255.0f;
        // nearbyint rounds half to even in the default rounding mode
        d.rgba8[(size_t(y) * d.width + x) * 4 + k] = uint8_t(std::clamp(std::nearbyint(scaled), 0.0f, 255.0f));
      }
    }
  }
  return d;
}

}  // namespace

std::vector<MipImage8> generate_mipmaps(const uint8_t* rgba8, int w, int h) {
  std::vector<MipImage8> out;
  if (w <= 0 || h <= 0 || (w == 1 && h == 1)) return out;
  MipImage8 prev{w, h, std::vector<uint8_t>(rgba8, rgba8 + size_t(w) * h * 4)};
  while (prev.width > 1 || prev.height > 1) {
    out.push_back(halve(prev));
    prev = out.back();
  }
  return out;
}

}  // namespace fragcheck::interp
