// The translation into reference/texture's types (reference_texture.h).
#include "engines/reference_texture.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "base/check.h"
#include "texture/texel_convert.h"
#include "texture/texel_format.h"

namespace fragcheck::engines {

reference::Filter to_reference(texture::Filter f) {
  switch (f) {
    case texture::Filter::kNearest: return reference::Filter::kNearest;
    case texture::Filter::kLinear: return reference::Filter::kLinear;
    case texture::Filter::kNearestMipmapNearest: return reference::Filter::kNearestMipmapNearest;
    case texture::Filter::kLinearMipmapNearest: return reference::Filter::kLinearMipmapNearest;
    case texture::Filter::kNearestMipmapLinear: return reference::Filter::kNearestMipmapLinear;
    case texture::Filter::kLinearMipmapLinear: return reference::Filter::kLinearMipmapLinear;
  }
  FC_CHECK_FAIL("unknown texture filter");
}

reference::Wrap to_reference(texture::Wrap w) {
  switch (w) {
    case texture::Wrap::kRepeat: return reference::Wrap::kRepeat;
    case texture::Wrap::kClampToEdge: return reference::Wrap::kClampToEdge;
    case texture::Wrap::kMirroredRepeat: return reference::Wrap::kMirroredRepeat;
  }
  FC_CHECK_FAIL("unknown wrap mode");
}

reference::CompareFunc to_reference(texture::CompareFunc f) {
  switch (f) {
    case texture::CompareFunc::kLequal: return reference::CompareFunc::kLequal;
    case texture::CompareFunc::kGequal: return reference::CompareFunc::kGequal;
    case texture::CompareFunc::kLess: return reference::CompareFunc::kLess;
    case texture::CompareFunc::kGreater: return reference::CompareFunc::kGreater;
    case texture::CompareFunc::kEqual: return reference::CompareFunc::kEqual;
    case texture::CompareFunc::kNotequal: return reference::CompareFunc::kNotequal;
    case texture::CompareFunc::kAlways: return reference::CompareFunc::kAlways;
    case texture::CompareFunc::kNever: return reference::CompareFunc::kNever;
  }
  FC_CHECK_FAIL("unknown compare function");
}

reference::TextureLevel to_reference_level(const scene::PreparedLevel& l, texture::TexelFormat format,
                                           size_t first, int w, int h, int depth) {
  reference::TextureLevel r;
  r.width = w;
  r.height = h;
  r.depth = depth;
  const texture::TexelFormatInfo& info = texture::format_info(format);
  const size_t n = size_t(w) * h * depth, bpt = size_t(info.bytes_per_texel());
  if ((first + n) * bpt > l.data.size())
    throw std::invalid_argument("a prepared level holds fewer texels than its size says");
  const uint8_t* src = l.data.data() + first * bpt;
  switch (format) {
    case texture::TexelFormat::kRgba8: r.format = reference::Format::kRgba8; break;
    case texture::TexelFormat::kRgb8: r.format = reference::Format::kRgb8; break;
    case texture::TexelFormat::kLuminance8: r.format = reference::Format::kLuminance8; break;
    case texture::TexelFormat::kLuminanceAlpha8: r.format = reference::Format::kLuminanceAlpha8; break;
    case texture::TexelFormat::kAlpha8: r.format = reference::Format::kAlpha8; break;
    case texture::TexelFormat::kSrgb8Alpha8: r.format = reference::Format::kSrgb8Alpha8; break;
    case texture::TexelFormat::kRgba16f: {
      r.format = reference::Format::kRgba16f;
      r.floats.resize(n * 4);
      for (size_t i = 0; i < n * 4; ++i) {
        uint16_t h16;
        std::memcpy(&h16, src + i * 2, 2);
        r.floats[i] = texture::half_to_float(h16);
      }
      return r;
    }
    case texture::TexelFormat::kRgba32f:
    case texture::TexelFormat::kDepth32f:
      r.format = format == texture::TexelFormat::kRgba32f ? reference::Format::kRgba32f : reference::Format::kDepth32f;
      r.floats.resize(n * size_t(info.components));
      std::memcpy(r.floats.data(), src, r.floats.size() * 4);
      return r;
    default:
      throw std::invalid_argument(std::string("the reference sampler has no integer formats (") + info.name + ")");
  }
  r.rgba8.assign(src, src + n * bpt);
  return r;
}

}  // namespace fragcheck::engines
