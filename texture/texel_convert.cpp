#include "texture/texel_convert.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>

namespace fragcheck::texture {

float half_to_float(uint16_t h) {
  uint32_t sign = uint32_t(h & 0x8000u) << 16;
  uint32_t exp = (h >> 10) & 0x1fu, mant = h & 0x3ffu;
  uint32_t bits;
  if (exp == 0x1f) {
    bits = sign | 0x7f800000u | (mant << 13);  // infinity, NaN (payload kept)
  } else if (exp != 0) {
    bits = sign | ((exp + 112) << 23) | (mant << 13);  // rebias 15 -> 127
  } else if (mant == 0) {
    bits = sign;  // ±0
  } else {
    // subnormal: mant * 2^-24, a normal binary32
    int shift = 0;
    while (!(mant & 0x400u)) {
      mant <<= 1;
      ++shift;
    }
    bits = sign | (uint32_t(113 - shift) << 23) | ((mant & 0x3ffu) << 13);
  }
  return std::bit_cast<float>(bits);
}

float srgb8_to_linear(uint8_t k) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      double c = i / 255.0;
      t[size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table[k];
}

bool convert_level(TexelFormat format, int width, int height, int depth, const uint8_t* data, size_t size,
                   TextureLevel* out, std::string* error) {
  const TexelFormatInfo& info = format_info(format);
  if (width <= 0 || height <= 0 || depth <= 0) {
    *error = "level size " + std::to_string(width) + "x" + std::to_string(height) + "x" + std::to_string(depth) +
             " is not positive";
    return false;
  }
  size_t count = size_t(width) * size_t(height) * size_t(depth);
  size_t expect = count * size_t(info.bytes_per_texel());
  if (size != expect) {
    *error = std::string(info.name) + " level " + std::to_string(width) + "x" + std::to_string(height) + "x" +
             std::to_string(depth) + " needs " + std::to_string(expect) + " bytes, got " + std::to_string(size);
    return false;
  }
  out->width = width;
  out->height = height;
  out->depth = depth;
  out->texels.assign(count * 4, 0.0f);
  float* o = out->texels.data();
  auto unorm = [](uint8_t k) { return float(k) / 255.0f; };
  auto word = [](const uint8_t* p) {
    uint32_t w;
    std::memcpy(&w, p, 4);
    return w;
  };
  auto put_bits = [](float* dst, uint32_t bits) { std::memcpy(dst, &bits, 4); };
  for (size_t i = 0; i < count; ++i, o += 4) {
    const uint8_t* p = data + i * size_t(info.bytes_per_texel());
    switch (format) {
      case TexelFormat::kRgba8:
        for (int k = 0; k < 4; ++k) o[k] = unorm(p[k]);
        break;
      case TexelFormat::kRgb8:
        for (int k = 0; k < 3; ++k) o[k] = unorm(p[k]);
        o[3] = 1.0f;
        break;
      case TexelFormat::kLuminance8:
        o[0] = o[1] = o[2] = unorm(p[0]);
        o[3] = 1.0f;
        break;
      case TexelFormat::kLuminanceAlpha8:
        o[0] = o[1] = o[2] = unorm(p[0]);
        o[3] = unorm(p[1]);
        break;
      case TexelFormat::kAlpha8:
        o[3] = unorm(p[0]);
        break;
      case TexelFormat::kSrgb8Alpha8:
        for (int k = 0; k < 3; ++k) o[k] = srgb8_to_linear(p[k]);
        o[3] = unorm(p[3]);
        break;
      case TexelFormat::kRgba16f:
        for (int k = 0; k < 4; ++k) {
          uint16_t h;
          std::memcpy(&h, p + 2 * k, 2);
          o[k] = half_to_float(h);
        }
        break;
      case TexelFormat::kRgba32f:
        std::memcpy(o, p, 16);
        break;
      case TexelFormat::kRgba8i:
        for (int k = 0; k < 4; ++k) put_bits(o + k, uint32_t(int32_t(int8_t(p[k]))));
        break;
      case TexelFormat::kRgba8ui:
        for (int k = 0; k < 4; ++k) put_bits(o + k, uint32_t(p[k]));
        break;
      case TexelFormat::kRgba32i:
      case TexelFormat::kRgba32ui:
        for (int k = 0; k < 4; ++k) put_bits(o + k, word(p + 4 * k));
        break;
      case TexelFormat::kDepth32f:
        std::memcpy(o, p, 4);
        o[3] = 1.0f;
        break;
    }
  }
  return true;
}

}  // namespace fragcheck::texture
