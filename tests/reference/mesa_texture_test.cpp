// The Mesa oracle's textures: every target with every format of the contract, uploaded level by
// level, read back texel by texel (texelFetch, or a cube direction at a face centre), and the
// ES 3.0 sampler state the worker sets (LOD range, base/max level, depth comparison, the ES
// completeness rule for unfilterable formats). One renderer per driver serves every test, so
// this also runs many different requests through one persistent worker.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "reference/mesa/osmesa_renderer.h"

namespace fragcheck::reference {
namespace {

using ::testing::HasSubstr;
using Driver = OsmesaOptions::Driver;

// GL enums, spelled out: the tests include no GL header either.
constexpr uint32_t kTex2D = 0x0DE1, kTex3D = 0x806F, kTexCube = 0x8513, kTex2DArray = 0x8C1A;
constexpr uint32_t kRgba = 0x1908, kRgb = 0x1907, kLuminance = 0x1909, kLuminanceAlpha = 0x190A,
                   kAlpha = 0x1906, kRgbaInteger = 0x8D99, kDepthComponent = 0x1902;
constexpr uint32_t kUByte = 0x1401, kByte = 0x1400, kHalf = 0x140B, kFloat = 0x1406, kInt = 0x1404,
                   kUInt = 0x1405;
constexpr uint32_t kRgba8 = 0x8058, kRgb8 = 0x8051, kSrgb8Alpha8 = 0x8C43, kRgba16f = 0x881A,
                   kRgba32f = 0x8814, kRgba8i = 0x8D8E, kRgba8ui = 0x8D7C, kRgba32i = 0x8D82,
                   kRgba32ui = 0x8D70, kDepth32f = 0x8CAC;
constexpr uint32_t kNearest = 0x2600, kLinear = 0x2601, kNearestMipmapNearest = 0x2700;
constexpr uint32_t kClampToEdge = 0x812F;
constexpr uint32_t kCompareRefToTexture = 0x884E, kLequal = 0x0203, kGreater = 0x0204;

std::string driver_name(Driver d) { return d == Driver::kLlvmpipe ? "llvmpipe" : "softpipe"; }

// One renderer (one worker process) per driver for the whole file.
GlRenderer& renderer_for(Driver driver) {
  static std::map<Driver, std::unique_ptr<GlRenderer>> renderers;
  auto& r = renderers[driver];
  if (!r) {
    OsmesaOptions options;
    options.driver = driver;
    options.worker_path = FRAGCHECK_MESA_WORKER;
    r = make_osmesa_renderer(options);
  }
  return *r;
}

const std::vector<float> kQuad = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};

GlRenderRequest es3_request(const std::string& fs_body, int width, int height) {
  GlRenderRequest r;
  r.vertex_source = R"(#version 300 es
in vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); }
)";
  r.fragment_source = std::string("#version 300 es\nprecision highp float;\nprecision highp int;\n") +
                      fs_body;
  r.vertex_name = "quad.vert";
  r.fragment_name = "texture.frag";
  r.width = width;
  r.height = height;
  r.vertex_count = 6;
  r.attributes.push_back({"pos", 2, kQuad});
  return r;
}

std::array<float, 4> float_at(const GlRenderResult& r, int x, int y) {
  const size_t i = (size_t(y) * size_t(r.width) + size_t(x)) * 4;
  return {r.rgba_float[i], r.rgba_float[i + 1], r.rgba_float[i + 2], r.rgba_float[i + 3]};
}
std::array<int, 4> rgba8_at(const GlRenderResult& r, int x, int y) {
  const size_t i = (size_t(y) * size_t(r.width) + size_t(x)) * 4;
  return {r.rgba8[i], r.rgba8[i + 1], r.rgba8[i + 2], r.rgba8[i + 3]};
}

uint16_t to_half(float f) {
  // Exact for the test values: small multiples of 1/8, normal in binary16.
  const uint32_t b = std::bit_cast<uint32_t>(f);
  const uint32_t sign = (b >> 16) & 0x8000u;
  if ((b & 0x7FFFFFFFu) == 0) return static_cast<uint16_t>(sign);
  const int exponent = int((b >> 23) & 0xFF) - 127 + 15;
  return static_cast<uint16_t>(sign | (uint32_t(exponent) << 10) | ((b >> 13) & 0x3FF));
}

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// ---------------------------------------------------------------------------------------------
// Every target x format: texel values in, the same values out

enum class Check { kRgba8, kFloat };

struct FormatCase {
  const char* name;
  uint32_t internal_format, format, type;
  int components;  // stored per texel
  enum class Kind { kUnorm, kSnormInt, kUint, kInt, kFloat, kHalf, kDepth } kind;
  const char* sampler_prefix;  // "", "i", "u"
};

const FormatCase kFormats[] = {
    {"rgba", kRgba, kRgba, kUByte, 4, FormatCase::Kind::kUnorm, ""},
    {"rgb", kRgb, kRgb, kUByte, 3, FormatCase::Kind::kUnorm, ""},
    {"luminance", kLuminance, kLuminance, kUByte, 1, FormatCase::Kind::kUnorm, ""},
    {"luminance_alpha", kLuminanceAlpha, kLuminanceAlpha, kUByte, 2, FormatCase::Kind::kUnorm, ""},
    {"alpha", kAlpha, kAlpha, kUByte, 1, FormatCase::Kind::kUnorm, ""},
    {"rgba8", kRgba8, kRgba, kUByte, 4, FormatCase::Kind::kUnorm, ""},
    {"rgb8", kRgb8, kRgb, kUByte, 3, FormatCase::Kind::kUnorm, ""},
    {"srgb8_alpha8", kSrgb8Alpha8, kRgba, kUByte, 4, FormatCase::Kind::kUnorm, ""},
    {"rgba16f", kRgba16f, kRgba, kHalf, 4, FormatCase::Kind::kHalf, ""},
    {"rgba32f", kRgba32f, kRgba, kFloat, 4, FormatCase::Kind::kFloat, ""},
    {"rgba8i", kRgba8i, kRgbaInteger, kByte, 4, FormatCase::Kind::kSnormInt, "i"},
    {"rgba8ui", kRgba8ui, kRgbaInteger, kUByte, 4, FormatCase::Kind::kUint, "u"},
    {"rgba32i", kRgba32i, kRgbaInteger, kInt, 4, FormatCase::Kind::kInt, "i"},
    {"rgba32ui", kRgba32ui, kRgbaInteger, kUInt, 4, FormatCase::Kind::kUint, "u"},
    {"depth32f", kDepth32f, kDepthComponent, kFloat, 1, FormatCase::Kind::kDepth, ""},
};

struct TargetCase {
  const char* name;
  uint32_t target;
  int width, height, depth;  // depth 6 for the cube
  const char* sampler;       // "sampler2D", ...
};

const TargetCase kTargets[] = {
    {"2d", kTex2D, 3, 2, 1, "sampler2D"},
    {"3d", kTex3D, 2, 2, 2, "sampler3D"},
    {"cube", kTexCube, 1, 1, 6, "samplerCube"},
    {"2d_array", kTex2DArray, 2, 1, 3, "sampler2DArray"},
};

// The stored value of component `c` of texel `i`, as the sampler should return it before the
// format's expansion to four channels (doubles hold every case exactly).
double stored_value(const FormatCase& f, int i, int c) {
  const int k = (i * 37 + c * 61 + 11) % 256;
  switch (f.kind) {
    case FormatCase::Kind::kUnorm:
    case FormatCase::Kind::kUint:
      return f.type == kUInt ? 3000000000.0 + i * 65536.0 + c * 256.0 : k;  // exact in a float
    case FormatCase::Kind::kSnormInt: return k - 128;
    case FormatCase::Kind::kInt: return -2000000 + i * 100000 + c * 7;  // exact in a float
    case FormatCase::Kind::kFloat: return (i * 4 + c) * 0.375 - 3;
    case FormatCase::Kind::kHalf: return (i * 4 + c) * 0.125 - 2;
    case FormatCase::Kind::kDepth: return 0.125 + i * 0.0625;
  }
  return 0;
}

std::vector<uint8_t> texel_bytes(const FormatCase& f, int texels) {
  std::vector<uint8_t> bytes;
  for (int i = 0; i < texels; ++i) {
    for (int c = 0; c < f.components; ++c) {
      const double v = stored_value(f, i, c);
      auto put = [&bytes](const void* p, size_t n) {
        const auto* b = static_cast<const uint8_t*>(p);
        bytes.insert(bytes.end(), b, b + n);
      };
      if (f.type == kUByte) {
        bytes.push_back(static_cast<uint8_t>(v));
      } else if (f.type == kByte) {
        bytes.push_back(static_cast<uint8_t>(static_cast<int8_t>(v)));
      } else if (f.type == kHalf) {
        const uint16_t h = to_half(static_cast<float>(v));
        put(&h, 2);
      } else if (f.type == kFloat) {
        const float x = static_cast<float>(v);
        put(&x, 4);
      } else if (f.type == kInt) {
        const int32_t x = static_cast<int32_t>(v);
        put(&x, 4);
      } else {
        const uint32_t x = static_cast<uint32_t>(v);
        put(&x, 4);
      }
    }
  }
  return bytes;
}

// What a lookup returns for texel `i` (ES 3.0 §3.8.15 table 3.24 for the unsized formats,
// (D, 0, 0, 1) for depth, sRGB decoded), in the units the check uses: bytes for kRgba8.
std::array<double, 4> expected_texel(const FormatCase& f, int i) {
  auto v = [&](int c) { return stored_value(f, i, c); };
  const double one = f.kind == FormatCase::Kind::kUnorm ? 255 : 1;
  switch (f.format) {
    case kRgb: return {v(0), v(1), v(2), one};
    case kLuminance: return {v(0), v(0), v(0), one};
    case kLuminanceAlpha: return {v(0), v(0), v(0), v(1)};
    case kAlpha: return {0, 0, 0, v(0)};
    case kDepthComponent: return {v(0), 0, 0, 1};
    default: break;
  }
  if (f.internal_format == kSrgb8Alpha8) {
    auto decode = [](double k) { return std::nearbyint(srgb_to_linear(k / 255) * 255); };
    return {decode(v(0)), decode(v(1)), decode(v(2)), v(3)};
  }
  return {v(0), v(1), v(2), v(3)};
}

// Pixel (x, y) of the image reads texel (x, y % height, y / height) of a 2D, 3D or array
// texture, or face x of a cube: the image is width x (height * depth), or 6 x 1 for a cube.
GlRenderRequest sweep_request(const TargetCase& t, const FormatCase& f) {
  const bool cube = t.target == kTexCube;
  const int width = cube ? 6 : t.width;
  const int height = cube ? 1 : t.height * t.depth;
  const std::string sampler = std::string("highp ") + f.sampler_prefix + t.sampler;
  std::string lookup;
  if (cube) {
    // Face centres in GL's face order +X, -X, +Y, -Y, +Z, -Z.
    lookup = R"(
  const vec3 dirs[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0),
                               vec3(0, 0, 1), vec3(0, 0, -1));
  color = vec4(texture(s, dirs[p.x]));)";
  } else if (t.target == kTex2D) {
    lookup = "\n  color = vec4(texelFetch(s, p, 0));";
  } else {
    lookup = "\n  color = vec4(texelFetch(s, ivec3(p.x, p.y % " + std::to_string(t.height) +
             ", p.y / " + std::to_string(t.height) + "), 0));";
  }
  GlRenderRequest request =
      es3_request("uniform " + sampler + " s;\nout vec4 color;\nvoid main() {\n" +
                      "  ivec2 p = ivec2(gl_FragCoord.xy);" + lookup + "\n}\n",
                  width, height);
  GlTexture texture;
  texture.unit = 1;
  texture.target = t.target;
  texture.internal_format = f.internal_format;
  texture.format = f.format;
  texture.type = f.type;
  texture.min_filter = texture.mag_filter = kNearest;
  texture.wrap_s = texture.wrap_t = texture.wrap_r = kClampToEdge;
  texture.levels.push_back({t.width, t.height, texel_bytes(f, t.width * t.height * t.depth),
                            t.depth});
  request.textures.push_back(texture);
  request.uniforms.push_back({"s", {1}});
  return request;
}

struct SweepParam {
  Driver driver;
  TargetCase target;
};

// One test per driver and target, every format in it: ctest runs each test in a process of
// its own, and a worker start costs more than the fifteen renders that follow it.
class MesaTextureSweepTest : public ::testing::TestWithParam<SweepParam> {};

void check_sweep(Driver driver, const TargetCase& t, const FormatCase& f) {
  const GlRenderResult r = renderer_for(driver).render(sweep_request(t, f));
  ASSERT_TRUE(r.ok) << r.error;
  const bool cube = t.target == kTexCube;
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const int texel = cube ? x : y * t.width + x;  // layers follow each other in y
      const std::array<double, 4> want = expected_texel(f, texel);
      if (f.kind == FormatCase::Kind::kUnorm) {
        // llvmpipe decodes sRGB with an approximation (up to 0.3 steps off; softpipe is exact):
        // 30 of the 256 bytes read back one step away (170 -> 102, not 103). docs/oracles.md.
        const int tolerance =
            driver == Driver::kLlvmpipe && f.internal_format == kSrgb8Alpha8 ? 1 : 0;
        const std::array<int, 4> got = rgba8_at(r, x, y);
        for (int c = 0; c < 4; ++c) {
          EXPECT_NEAR(got[c], int(want[c]), tolerance)
              << "pixel " << x << "," << y << " channel " << c;
        }
      } else {
        const std::array<float, 4> got = float_at(r, x, y);
        for (int c = 0; c < 4; ++c) {
          EXPECT_EQ(got[c], static_cast<float>(want[c]))
              << "pixel " << x << "," << y << " channel " << c;
        }
      }
    }
  }
}

TEST_P(MesaTextureSweepTest, EveryFormatReadsBackEveryTexel) {
  const auto& [driver, t] = GetParam();
  for (const FormatCase& f : kFormats) {
    if (f.kind == FormatCase::Kind::kDepth && t.target == kTex3D) continue;  // ES 3.0 §3.8.3
    SCOPED_TRACE(f.name);
    check_sweep(driver, t, f);
  }
}

std::vector<SweepParam> sweep_params() {
  std::vector<SweepParam> params;
  for (Driver d : {Driver::kLlvmpipe, Driver::kSoftpipe}) {
    for (const TargetCase& t : kTargets) params.push_back({d, t});
  }
  return params;
}

INSTANTIATE_TEST_SUITE_P(Mesa, MesaTextureSweepTest, ::testing::ValuesIn(sweep_params()),
                         [](const auto& info) {
                           return driver_name(info.param.driver) + "_" + info.param.target.name;
                         });

// ---------------------------------------------------------------------------------------------
// Sampler state, per driver

class MesaTextureStateTest : public ::testing::TestWithParam<Driver> {
 protected:
  GlRenderResult render(const GlRenderRequest& request) {
    return renderer_for(GetParam()).render(request);
  }
};

// A 4x4 RGBA8 texture with all three levels, each one colour: level L is (10 + 80 L, 200 - 50 L,
// 7, 255), so the red byte names the level that was sampled.
GlTexture three_level_texture() {
  GlTexture t;
  t.min_filter = kNearestMipmapNearest;
  t.mag_filter = kNearest;
  for (int level = 0, side = 4; level < 3; ++level, side /= 2) {
    std::vector<uint8_t> texels;
    for (int i = 0; i < side * side; ++i) {
      texels.insert(texels.end(), {uint8_t(10 + 80 * level), uint8_t(200 - 50 * level), 7, 255});
    }
    t.levels.push_back({side, side, texels});
  }
  return t;
}

int level_of(const std::array<int, 4>& px) { return (px[0] - 10) / 80; }

// Pixel x samples with textureLod at LOD x (0..3); pixel 4 is texelFetch of level 0.
GlRenderRequest lod_request(const GlTexture& t) {
  GlRenderRequest request = es3_request(R"(
uniform highp sampler2D s;
out vec4 color;
void main() {
  int x = int(gl_FragCoord.x);
  color = x < 4 ? textureLod(s, vec2(0.5), float(x)) : texelFetch(s, ivec2(0), 0);
}
)",
                                        5, 1);
  request.textures.push_back(t);
  request.uniforms.push_back({"s", {0}});
  return request;
}

std::vector<int> levels_sampled(const GlRenderResult& r) {
  std::vector<int> levels;
  for (int x = 0; x < r.width; ++x) levels.push_back(level_of(rgba8_at(r, x, 0)));
  return levels;
}

TEST_P(MesaTextureStateTest, LodStateSelectsTheLevel) {
  // ES 3.0.6 §3.8.10.4 (eq. 3.22): NEAREST_MIPMAP_NEAREST takes level base + ceil(λ + 1/2) - 1
  // for λ > 1/2, clamped to the last level; λ is clamped to [min_lod, max_lod] first. texelFetch
  // reads level base + lod (§3.8.13... 2.11.9.4 of the shading language's texelFetch).
  GlTexture t = three_level_texture();
  GlRenderResult r = render(lod_request(t));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_THAT(levels_sampled(r), ::testing::ElementsAre(0, 1, 2, 2, 0));

  t = three_level_texture();
  t.base_level = 1;
  r = render(lod_request(t));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_THAT(levels_sampled(r), ::testing::ElementsAre(1, 2, 2, 2, 1));

  t = three_level_texture();
  t.max_level = 1;
  r = render(lod_request(t));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_THAT(levels_sampled(r), ::testing::ElementsAre(0, 1, 1, 1, 0));

  t = three_level_texture();
  t.max_lod = 1.0f;
  r = render(lod_request(t));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_THAT(levels_sampled(r), ::testing::ElementsAre(0, 1, 1, 1, 0));

  t = three_level_texture();
  t.min_lod = 1.0f;
  r = render(lod_request(t));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_THAT(levels_sampled(r), ::testing::ElementsAre(1, 1, 2, 2, 0));
}

TEST_P(MesaTextureStateTest, DepthComparisonWithAShadowSampler) {
  // Two depths, 0.25 and 0.75, compared with the reference 0.5 (ES 3.0.6 §3.8.16).
  GlRenderRequest request = es3_request(R"(
uniform highp sampler2DShadow s;
uniform float ref;
out vec4 color;
void main() { color = vec4(texture(s, vec3((gl_FragCoord.x) / 2.0, 0.5, ref))); }
)",
                                        2, 1);
  GlTexture t;
  t.internal_format = kDepth32f;
  t.format = kDepthComponent;
  t.type = kFloat;
  const float depths[2] = {0.25f, 0.75f};
  std::vector<uint8_t> bytes(sizeof depths);
  std::memcpy(bytes.data(), depths, sizeof depths);
  t.levels.push_back({2, 1, bytes});
  t.min_filter = t.mag_filter = kNearest;
  t.compare_mode = kCompareRefToTexture;
  request.textures.push_back(t);
  request.uniforms = {{"s", {0}}, {"ref", {0.5}}};
  GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0)[0], 0.0f);  // LEQUAL: 0.5 <= 0.25 fails
  EXPECT_EQ(float_at(r, 1, 0)[0], 1.0f);
  request.textures[0].compare_func = kGreater;
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0)[0], 1.0f);
  EXPECT_EQ(float_at(r, 1, 0)[0], 0.0f);
  // LINEAR with comparison (ES 3.0.6 §3.8.16: "implementation-dependent", r "proportional to
  // the number of comparison passes"). Halfway between the texels, with references 0.4 and 0.6:
  // llvmpipe compares each texel and filters the results (0.5, 0.5); softpipe filters the
  // depths to 0.5 and compares that once (1, 0). docs/oracles.md.
  request.textures[0].compare_func = kLequal;
  request.textures[0].min_filter = request.textures[0].mag_filter = kLinear;
  request.fragment_source = R"(#version 300 es
precision highp float;
uniform highp sampler2DShadow s;
out vec4 color;
void main() { color = vec4(texture(s, vec3(0.5, 0.5, gl_FragCoord.x < 1.0 ? 0.4 : 0.6))); }
)";
  request.uniforms = {{"s", {0}}};
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  if (GetParam() == Driver::kLlvmpipe) {
    EXPECT_NEAR(float_at(r, 0, 0)[0], 0.5f, 1.0f / 256);
    EXPECT_NEAR(float_at(r, 1, 0)[0], 0.5f, 1.0f / 256);
  } else {
    EXPECT_EQ(float_at(r, 0, 0)[0], 1.0f);
    EXPECT_EQ(float_at(r, 1, 0)[0], 0.0f);
  }
}

TEST_P(MesaTextureStateTest, ShadowSamplersOfArraysAndCubes) {
  auto depth_texture = [](uint32_t target, std::vector<float> depths, int layers) {
    GlTexture t;
    t.target = target;
    t.internal_format = kDepth32f;
    t.format = kDepthComponent;
    t.type = kFloat;
    std::vector<uint8_t> bytes(depths.size() * 4);
    std::memcpy(bytes.data(), depths.data(), bytes.size());
    t.levels.push_back({1, 1, bytes, layers});
    t.min_filter = t.mag_filter = kNearest;
    t.compare_mode = kCompareRefToTexture;
    return t;
  };
  // Layer 0 holds 0.25, layer 1 0.75; the reference 0.5 passes LEQUAL on layer 1 only.
  GlRenderRequest array = es3_request(R"(
uniform highp sampler2DArrayShadow s;
out vec4 color;
void main() { color = vec4(texture(s, vec4(0.5, 0.5, floor(gl_FragCoord.x), 0.5))); }
)",
                                      2, 1);
  array.textures.push_back(depth_texture(kTex2DArray, {0.25f, 0.75f}, 2));
  array.uniforms = {{"s", {0}}};
  GlRenderResult r = render(array);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0)[0], 0.0f);
  EXPECT_EQ(float_at(r, 1, 0)[0], 1.0f);

  // Face f holds 0.1 + 0.125 f; the reference 0.3 passes LEQUAL from face 2 (+Y) on.
  GlRenderRequest cube = es3_request(R"(
uniform highp samplerCubeShadow s;
out vec4 color;
void main() {
  const vec3 dirs[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0),
                               vec3(0, 0, 1), vec3(0, 0, -1));
  color = vec4(texture(s, vec4(dirs[int(gl_FragCoord.x)], 0.3)));
}
)",
                                     6, 1);
  std::vector<float> faces;
  for (int f = 0; f < 6; ++f) faces.push_back(0.1f + 0.125f * float(f));
  cube.textures.push_back(depth_texture(kTexCube, faces, 6));
  cube.uniforms = {{"s", {0}}};
  r = render(cube);
  ASSERT_TRUE(r.ok) << r.error;
  for (int f = 0; f < 6; ++f) EXPECT_EQ(float_at(r, f, 0)[0], f >= 2 ? 1.0f : 0.0f) << "face " << f;
}

TEST_P(MesaTextureStateTest, CubeFacesAndTheirOrientation) {
  // 2x2 faces; every texel distinct. Direction per texel centre from ES 3.0.6 table 3.21
  // (face: sc, tc, ma) inverted: s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2.
  GlTexture t;
  t.target = kTexCube;
  t.min_filter = t.mag_filter = kNearest;
  std::vector<uint8_t> texels;
  std::vector<double> dirs;
  for (int face = 0; face < 6; ++face) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        texels.insert(texels.end(), {uint8_t(face * 40 + i * 10 + j * 20 + 5), uint8_t(face), 0, 255});
        const double sc = i - 0.5, tc = j - 0.5;
        double x = 0, y = 0, z = 0;
        switch (face) {
          case 0: x = 1, z = -sc, y = -tc; break;   // +X: sc = -rz, tc = -ry
          case 1: x = -1, z = sc, y = -tc; break;   // -X: sc = +rz, tc = -ry
          case 2: y = 1, x = sc, z = tc; break;     // +Y: sc = +rx, tc = +rz
          case 3: y = -1, x = sc, z = -tc; break;   // -Y: sc = +rx, tc = -rz
          case 4: z = 1, x = sc, y = -tc; break;    // +Z: sc = +rx, tc = -ry
          default: z = -1, x = -sc, y = -tc; break; // -Z: sc = -rx, tc = -ry
        }
        dirs.insert(dirs.end(), {x, y, z});
      }
    }
  }
  t.levels.push_back({2, 2, texels, 6});
  GlRenderRequest request = es3_request(R"(
uniform highp samplerCube s;
uniform vec3 dirs[24];
out vec4 color;
void main() { color = texture(s, dirs[int(gl_FragCoord.x)]); }
)",
                                        24, 1);
  request.textures.push_back(t);
  request.uniforms = {{"s", {0}}, {"dirs", dirs}};
  const GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  for (int k = 0; k < 24; ++k) {
    const int face = k / 4, j = (k / 2) % 2, i = k % 2;
    EXPECT_EQ(rgba8_at(r, k, 0), (std::array<int, 4>{face * 40 + i * 10 + j * 20 + 5, face, 0, 255}))
        << "face " << face << " texel " << i << "," << j;
  }
}

TEST_P(MesaTextureStateTest, SeamlessCubeFilteringIsPerRequest) {
  // 1x1 faces, +X white and the rest black: LINEAR at a direction near the +X/+Y edge sees only
  // +X without seamless filtering (CLAMP_TO_EDGE inside the face), and +Y too with it.
  GlTexture t;
  t.target = kTexCube;
  t.min_filter = t.mag_filter = kLinear;
  t.wrap_s = t.wrap_t = kClampToEdge;
  std::vector<uint8_t> texels(6 * 4, 0);
  for (int c = 0; c < 4; ++c) texels[c] = 255;
  for (int f = 0; f < 6; ++f) texels[f * 4 + 3] = 255;
  t.levels.push_back({1, 1, texels, 6});
  GlRenderRequest request = es3_request(R"(
uniform highp samplerCube s;
out vec4 color;
void main() { color = texture(s, vec3(1.0, 0.99, 0.0)); }
)",
                                        1, 1);
  request.textures.push_back(t);
  request.uniforms = {{"s", {0}}};
  GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 0, 0), (std::array<int, 4>{255, 255, 255, 255}));
  request.seamless_cube = true;
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_LT(rgba8_at(r, 0, 0)[0], 250);
  EXPECT_GT(rgba8_at(r, 0, 0)[0], 5);
  request.seamless_cube = false;  // and off again in the same worker
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 0, 0)[0], 255);
}

TEST_P(MesaTextureStateTest, UnfilterableFormatsWithLinearFiltersAreIncomplete) {
  // ES 3.0.6 §3.8.13: RGBA32F (not texture-filterable, table 3.13) and a depth format without
  // comparison are incomplete with a LINEAR filter and sample (0, 0, 0, 1); NEAREST reads them.
  // Desktop GL would filter both, so the worker applies the ES rule itself.
  const float texel[4] = {0.5f, 2.0f, -1.0f, 0.25f};
  GlTexture t;
  t.internal_format = kRgba32f;
  t.type = kFloat;
  std::vector<uint8_t> bytes(sizeof texel);
  std::memcpy(bytes.data(), texel, sizeof texel);
  t.levels.push_back({1, 1, bytes});
  t.min_filter = kNearest;
  t.mag_filter = kLinear;
  GlRenderRequest request = es3_request(R"(
uniform highp sampler2D s;
out vec4 color;
void main() { color = texture(s, vec2(0.5)); }
)",
                                        1, 1);
  request.textures.push_back(t);
  request.uniforms = {{"s", {0}}};
  GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0), (std::array<float, 4>{0, 0, 0, 1}));
  request.textures[0].mag_filter = kNearest;
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0), (std::array<float, 4>{0.5f, 2.0f, -1.0f, 0.25f}));

  // The depth texture: (D, 0, 0, 1) with NEAREST, incomplete with LINEAR.
  request.textures[0].internal_format = kDepth32f;
  request.textures[0].format = kDepthComponent;
  request.textures[0].levels[0].data.resize(4);
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0), (std::array<float, 4>{0.5f, 0, 0, 1}));
  request.textures[0].min_filter = kLinear;
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0), (std::array<float, 4>{0, 0, 0, 1}));

  // Integer formats: desktop GL has the same rule, the driver applies it.
  GlRenderRequest integer = es3_request(R"(
uniform highp isampler2D s;
out vec4 color;
void main() { color = vec4(texture(s, vec2(0.5))); }
)",
                                        1, 1);
  GlTexture it;
  it.internal_format = kRgba8i;
  it.format = kRgbaInteger;
  it.type = kByte;
  it.levels.push_back({1, 1, {5, 0xFB, 7, 9}});
  it.min_filter = kNearest;
  it.mag_filter = kLinear;
  integer.textures.push_back(it);
  integer.uniforms = {{"s", {0}}};
  r = render(integer);
  ASSERT_TRUE(r.ok) << r.error;
  // ES 3.0 says (0, 0, 0, 1); Mesa 22.3's fallback texture gives the integer 0x3F800000, the
  // bits of 1.0f, in alpha (docs/oracles.md).
  EXPECT_EQ(float_at(r, 0, 0), (std::array<float, 4>{0, 0, 0, float(0x3F800000)}));
  integer.textures[0].mag_filter = kNearest;
  r = render(integer);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0), (std::array<float, 4>{5, -5, 7, 9}));
}

TEST_P(MesaTextureStateTest, DriverLimitsAreReportedPerTexture) {
  // softpipe has 256 array layers, llvmpipe 2048 (docs/oracles.md): 300 passes the protocol's
  // own limit and is checked against the driver's.
  GlRenderRequest request = es3_request(R"(
uniform highp sampler2DArray s;
out vec4 color;
void main() { color = texelFetch(s, ivec3(0, 0, 299), 0); }
)",
                                        1, 1);
  GlTexture t;
  t.target = kTex2DArray;
  t.min_filter = t.mag_filter = kNearest;
  std::vector<uint8_t> texels(300 * 4, 0);
  texels[299 * 4] = 77;
  texels[299 * 4 + 3] = 255;
  t.levels.push_back({1, 1, texels, 300});
  t.unit = 4;
  request.textures.push_back(t);
  request.uniforms = {{"s", {4}}};
  const GlRenderResult r = render(request);
  if (GetParam() == Driver::kSoftpipe) {
    ASSERT_FALSE(r.ok);
    EXPECT_THAT(r.error, HasSubstr("texture on unit 4 (GL_TEXTURE_2D_ARRAY, GL_RGBA from GL_RGBA / "
                                   "GL_UNSIGNED_BYTE): level 0 is 1x1x300, beyond this driver's "
                                   "limit of 16384 per side and 256 deep"));
  } else {
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(rgba8_at(r, 0, 0), (std::array<int, 4>{77, 0, 0, 255}));
  }
}

INSTANTIATE_TEST_SUITE_P(Mesa, MesaTextureStateTest,
                         ::testing::Values(Driver::kLlvmpipe, Driver::kSoftpipe),
                         [](const auto& info) { return driver_name(info.param); });

}  // namespace
}  // namespace fragcheck::reference
