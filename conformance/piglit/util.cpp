// piglit-util pieces; see piglit_util.h.
#include "conformance/piglit/util.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fragcheck::conformance::piglit {

Mat4 identity4() {
  Mat4 m{};
  m[0] = m[5] = m[10] = m[15] = 1.0f;
  return m;
}

Mat4 ortho_matrix(float l, float r, float b, float t, float n, float f) {
  Mat4 m{};
  m[0] = 2.0f / (r - l);
  m[5] = 2.0f / (t - b);
  m[10] = -2.0f / (f - n);
  m[12] = -(r + l) / (r - l);
  m[13] = -(t + b) / (t - b);
  m[14] = -(f + n) / (f - n);
  m[15] = 1.0f;
  return m;
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + r] * b[c * 4 + k];
      m[c * 4 + r] = s;
    }
  return m;
}

Mat4 transpose(const Mat4& a) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[r * 4 + c] = a[c * 4 + r];
  return m;
}

Mat4 inverse(const Mat4& a) {
  double m[4][8];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      m[r][c] = a[c * 4 + r];
      m[r][c + 4] = r == c ? 1.0 : 0.0;
    }
  for (int col = 0; col < 4; ++col) {
    int piv = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::fabs(m[r][col]) > std::fabs(m[piv][col])) piv = r;
    if (m[piv][col] == 0.0) return Mat4{};
    std::swap(m[piv], m[col]);
    const double d = m[col][col];
    for (double& x : m[col]) x /= d;
    for (int r = 0; r < 4; ++r) {
      if (r == col) continue;
      const double f = m[r][col];
      for (int c = 0; c < 8; ++c) m[r][c] -= f * m[col][c];
    }
  }
  Mat4 out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c * 4 + r] = static_cast<float>(m[r][c + 4]);
  return out;
}

std::vector<uint8_t> rgbw_image(int w, int h, bool keep_g, bool keep_b) {
  std::vector<uint8_t> bytes(static_cast<size_t>(std::max(w, 0)) * std::max(h, 0) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool left = x < w / 2, bottom = y < h / 2;
      bool r = false, g = false, b = false;
      if (left && bottom)
        r = true;
      else if (bottom)
        g = true;
      else if (left)
        b = true;
      else
        r = g = b = true;
      uint8_t* p = &bytes[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = r ? 255 : 0;
      p[1] = keep_g && g ? 255 : 0;
      p[2] = keep_b && b ? 255 : 0;
      p[3] = 255;
    }
  return bytes;
}

std::vector<uint8_t> checkerboard_image(int w, int h, const std::array<uint8_t, 4>& c1,
                                        const std::array<uint8_t, 4>& c2) {
  std::vector<uint8_t> bytes;
  if (w < 2 || h < 2) return bytes;
  bytes.resize(static_cast<size_t>(w) * h * 4);
  const int tw = w / 2, th = h / 2;
  for (int i = 0; i < h; ++i)
    for (int j = 0; j < w; ++j) {
      const auto& col = ((i / th) + (j / tw)) % 2 == 0 ? c1 : c2;
      std::copy(col.begin(), col.end(), &bytes[(static_cast<size_t>(i) * w + j) * 4]);
    }
  return bytes;
}

uint8_t c_ubyte_cast(double v) {
  if (!(v > -2147483648.0 && v < 2147483648.0)) return 0;
  return static_cast<uint8_t>(static_cast<uint32_t>(static_cast<int32_t>(v)));
}

int c_int_cast(float v) {
  if (!(v > -2147483648.0f && v < 2147483648.0f)) return INT32_MIN;
  return static_cast<int>(v);
}

}  // namespace fragcheck::conformance::piglit
