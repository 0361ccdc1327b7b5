// GLSL-level texture lookups through the renderer: every sampler type of GLSL ES 1.00 / 3.00
// and the lookup forms on each (texture, textureProj, textureLod, textureGrad, the Offset forms,
// texelFetch, texelFetchOffset, textureSize), checked per pixel against the exact reference
// at the pixel's coordinates, plus the integer samplers, the shadow samplers, vertex-shader
// lookups at λ = 0, the ES3 bias clamp and a sampler reading a unit of another target.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

#include "reference/texture/sampler.h"
#include "reference/texture/sampler_3d.h"
#include "reference/texture/sampler_cube.h"
#include "tests/texture/texture_pair.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

using texture_testing::agrees;
using texture_testing::make_pair;
using texture_testing::Pair;
using texture_testing::ref_state;
using texture_testing::show;

constexpr int kSide = 8;

float uv(int p) { return (float(p) + 0.5f) / float(kSide); }  // v_uv at a pixel centre

testing::RenderOutput draw(const std::string& fs, std::array<const texture::Texture*, 4> textures,
                           interp::Api api = interp::Api::kGles3,
                           std::function<void(interp::UniformStore&)> uniforms = nullptr,
                           const std::string& vs = testing::kPassthroughVS300) {
  testing::DrawSpec spec;
  spec.width = spec.height = kSide;
  for (size_t i = 0; i < textures.size(); ++i) spec.textures[i] = textures[i];
  spec.state.api = api;
  spec.uniforms = std::move(uniforms);
  return testing::render(fs, spec, vs);
}

void set_units(interp::UniformStore& u, std::initializer_list<const char*> names) {
  double unit = 0;
  for (const char* n : names) u.set(n, {unit++});
}

/// Every pixel's colour agrees with `ref` at the coordinates `coord` gives for the pixel.
void expect_pixels(const testing::RenderOutput& out, const std::function<std::array<float, 3>(float, float)>& coord,
                   const std::function<glm::dvec4(double, double, double)>& ref, const char* what) {
  ASSERT_TRUE(out.ok) << out.log;
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      std::array<float, 4> px = testing::pixel(out, x, y);
      std::array<float, 3> c = coord(uv(x), uv(y));
      EXPECT_TRUE(agrees(px.data(), ref, c[0], c[1], c[2]))
          << what << " pixel " << x << "," << y << " " << show(px.data(), ref(c[0], c[1], c[2]));
    }
}

TEST(TextureGlsl, SamplerCubeSeamlessInEs3AndPerFaceInEs2) {
  std::mt19937 rng(60);
  Pair p = make_pair(texture::TextureTarget::kCube, texture::TexelFormat::kRgba8, 4, 4, 6, false, rng);
  p.tex.sampler.min_filter = p.tex.sampler.mag_filter = texture::Filter::kLinear;
  p.tex.sampler.wrap_s = p.tex.sampler.wrap_t = texture::Wrap::kClampToEdge;
  reference::TextureCube rc = p.cube();
  reference::SamplerState rs = ref_state(p.tex.sampler);
  // The direction sweeps +X and crosses into ±Y and ±Z: LINEAR reads across the edges.
  auto dir = [](float u, float v) { return std::array<float, 3>{1.0f, (u * 2.0f - 1.0f) * 1.5f, (v * 2.0f - 1.0f) * 1.5f}; };
  const char* fs3 = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform samplerCube u_cube;
out vec4 o;
void main() { o = texture(u_cube, vec3(1.0, (v_uv * 2.0 - 1.0) * 1.5)); }
)";
  expect_pixels(draw(fs3, {&p.tex}), dir,
                [&](double x, double y, double z) { return reference::sample_cube(rc, rs, reference::Api::kGles3, {x, y, z}, 0); },
                "es3 texture(samplerCube)");
  const char* fs1 = R"(#version 100
precision highp float;
varying vec2 v_uv;
uniform samplerCube u_cube;
void main() { gl_FragColor = textureCube(u_cube, vec3(1.0, (v_uv * 2.0 - 1.0) * 1.5)); }
)";
  expect_pixels(draw(fs1, {&p.tex}, interp::Api::kGles2, nullptr, testing::kPassthroughVS), dir,
                [&](double x, double y, double z) { return reference::sample_cube(rc, rs, reference::Api::kGles2, {x, y, z}, 0); },
                "es2 textureCube");
}

TEST(TextureGlsl, CubeImplicitLodAndTextureLodAndGrad) {
  std::mt19937 rng(61);
  Pair p = make_pair(texture::TextureTarget::kCube, texture::TexelFormat::kRgba8, 32, 32, 6, true, rng);
  p.tex.sampler.min_filter = texture::Filter::kLinearMipmapLinear;
  reference::TextureCube rc = p.cube();
  reference::SamplerState rs = ref_state(p.tex.sampler);
  const char* fs = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform samplerCube u_cube;
uniform int u_mode;
out vec4 o;
void main() {
  vec3 d = vec3(v_uv * 2.0 - 1.0, -1.0);
  if (u_mode == 0) o = texture(u_cube, d);
  else if (u_mode == 1) o = textureLod(u_cube, d, 1.4);
  else o = textureGrad(u_cube, d, vec3(0.1, 0.0, 0.0), vec3(0.0, 0.05, 0.02));
}
)";
  auto dir = [](float u, float v) { return std::array<float, 3>{u * 2.0f - 1.0f, v * 2.0f - 1.0f, -1.0f}; };
  for (int mode = 0; mode < 3; ++mode) {
    testing::RenderOutput out = draw(fs, {&p.tex}, interp::Api::kGles3, [&](interp::UniformStore& u) {
      u.set("u_mode", {double(mode)});
    });
    expect_pixels(out, dir, [&](double x, double y, double z) {
      // d moves 2/8 per pixel in x and y: the derivatives the quad's differences give.
      glm::dvec3 ddx = mode == 2 ? glm::dvec3(0.1, 0, 0) : glm::dvec3(0.25, 0, 0);
      glm::dvec3 ddy = mode == 2 ? glm::dvec3(0, 0.05, 0.02) : glm::dvec3(0, 0.25, 0);
      double lambda = mode == 1 ? 1.4 : reference::lambda_base_cube(rc, rs, reference::Api::kGles3, {x, y, z}, ddx, ddy);
      return reference::sample_cube(rc, rs, reference::Api::kGles3, {x, y, z}, lambda);
    }, "cube lod");
  }
}

TEST(TextureGlsl, Sampler3DTextureProjLodOffset) {
  std::mt19937 rng(62);
  Pair p = make_pair(texture::TextureTarget::k3D, texture::TexelFormat::kRgba8, 8, 8, 4, true, rng);
  p.tex.sampler.min_filter = texture::Filter::kLinearMipmapLinear;
  p.tex.sampler.mag_filter = texture::Filter::kLinear;
  reference::Texture3D rt{p.ref};
  reference::SamplerState rs = ref_state(p.tex.sampler);
  const char* fs = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform highp sampler3D u_vol;
uniform int u_mode;
out vec4 o;
void main() {
  vec3 c = vec3(v_uv, 0.3);
  if (u_mode == 0) o = textureLod(u_vol, c, 0.6);
  else if (u_mode == 1) o = textureProj(u_vol, vec4(c * 2.0, 2.0));
  else if (u_mode == 2) o = textureLodOffset(u_vol, c, 0.0, ivec3(1, -2, 1));
  else o = textureGradOffset(u_vol, c, vec3(0.05, 0.0, 0.0), vec3(0.0, 0.025, 0.025), ivec3(-1, 0, 0));
}
)";
  for (int mode = 0; mode < 4; ++mode) {
    testing::RenderOutput out = draw(fs, {&p.tex}, interp::Api::kGles3, [&](interp::UniformStore& u) {
      u.set("u_mode", {double(mode)});
    });
    // The implicit λ of textureProj: c moves 1/8 per pixel in s and t: ρ = 1 texel, λ = 0.
    double lambda = mode == 0 ? 0.6 : mode == 1 ? 0.0 : mode == 2 ? 0.0
                                 : reference::lambda_base_3d(rt, rs, reference::Api::kGles3, {0.05, 0, 0}, {0, 0.025, 0.025});
    // The offsets move level 0 by whole texels: (1, -2, 1) / (8, 8, 4) and (-1, 0, 0) / 8.
    glm::dvec3 shift = mode == 2 ? glm::dvec3(1.0 / 8, -2.0 / 8, 1.0 / 4) : mode == 3 ? glm::dvec3(-1.0 / 8, 0, 0) : glm::dvec3(0);
    if (mode == 3) {
      ASSERT_LT(lambda, 0.0);  // magnified: level 0 only, where the shift is exact
    }
    expect_pixels(out, [](float u, float v) { return std::array<float, 3>{u, v, 0.3f}; },
                  [&](double s, double t, double r) {
                    return reference::sample_3d(rt, rs, reference::Api::kGles3, glm::dvec3(s, t, r) + shift, lambda);
                  },
                  "3d");
  }
}

TEST(TextureGlsl, Sampler2DArrayLayersAndOffsets) {
  std::mt19937 rng(63);
  Pair p = make_pair(texture::TextureTarget::k2DArray, texture::TexelFormat::kRgba8, 8, 8, 3, false, rng);
  p.tex.sampler.min_filter = p.tex.sampler.mag_filter = texture::Filter::kNearest;
  reference::Texture2DArray rt{p.ref};
  reference::SamplerState rs = ref_state(p.tex.sampler);
  const char* fs = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform highp sampler2DArray u_arr;
uniform int u_mode;
out vec4 o;
void main() {
  float layer = v_uv.x * 4.0 - 0.7;  // -0.6 .. 3.2: clamped at both ends
  if (u_mode == 0) o = texture(u_arr, vec3(v_uv.yx, layer));
  else if (u_mode == 1) o = textureOffset(u_arr, vec3(v_uv.yx, layer), ivec2(3, -1));
  else o = texelFetchOffset(u_arr, ivec3(ivec2(gl_FragCoord.xy) / 2, 1), 0, ivec2(1, 2));
}
)";
  for (int mode = 0; mode < 3; ++mode) {
    testing::RenderOutput out = draw(fs, {&p.tex}, interp::Api::kGles3, [&](interp::UniformStore& u) {
      u.set("u_mode", {double(mode)});
    });
    ASSERT_TRUE(out.ok) << out.log;
    if (mode == 2) {
      // texelFetchOffset: texel (x/2 + 1, y/2 + 2) of layer 1, exactly; beyond the level: 0.
      for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
          int i = x / 2 + 1, j = y / 2 + 2;
          std::array<float, 4> px = testing::pixel(out, x, y);
          for (int k = 0; k < 4; ++k) {
            float want = i < 8 && j < 8 ? p.tex.levels[0].texels[((size_t(1) * 8 + j) * 8 + i) * 4 + k] : 0.0f;
            EXPECT_EQ(px[size_t(k)], want) << x << "," << y;
          }
        }
      continue;
    }
    glm::dvec2 shift = mode == 1 ? glm::dvec2(3.0 / 8, -1.0 / 8) : glm::dvec2(0);
    expect_pixels(out, [](float u, float v) { return std::array<float, 3>{v, u, u * 4.0f - 0.7f}; },
                  [&](double s, double t, double r) {
                    return reference::sample_2d_array(rt, rs, reference::Api::kGles3, {s + shift.x, t + shift.y, r}, 0);
                  },
                  "2d array");
  }
}

TEST(TextureGlsl, ShadowSamplersCompareBeforeFiltering) {
  std::mt19937 rng(64);
  Pair t2 = make_pair(texture::TextureTarget::k2D, texture::TexelFormat::kDepth32f, 4, 4, 1, false, rng);
  Pair tc = make_pair(texture::TextureTarget::kCube, texture::TexelFormat::kDepth32f, 4, 4, 6, false, rng);
  Pair ta = make_pair(texture::TextureTarget::k2DArray, texture::TexelFormat::kDepth32f, 4, 4, 2, false, rng);
  for (Pair* p : {&t2, &tc, &ta}) {
    p->tex.sampler.min_filter = p->tex.sampler.mag_filter = texture::Filter::kLinear;
    p->tex.sampler.wrap_s = p->tex.sampler.wrap_t = texture::Wrap::kClampToEdge;
    p->tex.sampler.compare = true;
    p->tex.sampler.compare_func = texture::CompareFunc::kLess;
  }
  const char* fs = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform highp sampler2DShadow u_2d;
uniform highp samplerCubeShadow u_cube;
uniform highp sampler2DArrayShadow u_arr;
uniform int u_mode;
out vec4 o;
void main() {
  float dref = 0.5;
  float r;
  if (u_mode == 0) r = texture(u_2d, vec3(v_uv, dref));
  else if (u_mode == 1) r = textureProj(u_2d, vec4(v_uv * 4.0, dref * 4.0, 4.0));
  else if (u_mode == 2) r = texture(u_cube, vec4(v_uv * 2.0 - 1.0, 1.0, dref));
  else r = texture(u_arr, vec4(v_uv, 1.0, dref));
  o = vec4(r, 0.0, 0.0, 1.0);
}
)";
  reference::SamplerState rs = ref_state(t2.tex.sampler);
  reference::TextureCube rc = tc.cube();
  for (int mode = 0; mode < 4; ++mode) {
    testing::RenderOutput out = draw(fs, {&t2.tex, &tc.tex, &ta.tex}, interp::Api::kGles3, [&](interp::UniformStore& u) {
      set_units(u, {"u_2d", "u_cube", "u_arr"});
      u.set("u_mode", {double(mode)});
    });
    auto coord = [mode](float u, float v) {
      return mode == 2 ? std::array<float, 3>{u * 2.0f - 1.0f, v * 2.0f - 1.0f, 1.0f} : std::array<float, 3>{u, v, 0};
    };
    expect_pixels(out, coord, [&](double s, double t, double r) {
      if (mode <= 1) return reference::sample_2d(reference::Texture2D{t2.ref}, rs, reference::Api::kGles3, {s, t}, 0, 0.5);
      if (mode == 2) return reference::sample_cube(rc, rs, reference::Api::kGles3, {s, t, r}, 0, 0.5);
      return reference::sample_2d_array(reference::Texture2DArray{ta.ref}, rs, reference::Api::kGles3, {s, t, 1.0}, 0, 0.5);
    }, "shadow");
  }
}

TEST(TextureGlsl, IntegerSamplersReturnTheStoredIntegers) {
  std::mt19937 rng(65);
  Pair ti = make_pair(texture::TextureTarget::k2D, texture::TexelFormat::kRgba8i, 8, 8, 1, false, rng);
  Pair tu = make_pair(texture::TextureTarget::k3D, texture::TexelFormat::kRgba32ui, 8, 8, 2, false, rng);
  for (Pair* p : {&ti, &tu}) p->tex.sampler.min_filter = p->tex.sampler.mag_filter = texture::Filter::kNearest;
  const char* fs = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform highp isampler2D u_i;
uniform highp usampler3D u_u;
uniform int u_mode;
layout(location = 0) out vec4 o0;
layout(location = 1) out vec4 o1;
void main() {
  if (u_mode == 0) {
    ivec4 v = texture(u_i, v_uv);
    o0 = vec4(v);
    o1 = vec4(texelFetch(u_i, ivec2(gl_FragCoord.xy), 0) - v);  // the same texel: 0
  } else {
    uvec4 v = u_mode == 1 ? texture(u_u, vec3(v_uv, 0.75)) : texelFetch(u_u, ivec3(ivec2(gl_FragCoord.xy), 1), 0);
    o0 = vec4(v >> 16u);
    o1 = vec4(v & 0xffffu);
  }
}
)";
  for (int mode = 0; mode < 3; ++mode) {
    testing::RenderOutput out = draw(fs, {&ti.tex, &tu.tex}, interp::Api::kGles3, [&](interp::UniformStore& u) {
      set_units(u, {"u_i", "u_u"});
      u.set("u_mode", {double(mode)});
    });
    ASSERT_TRUE(out.ok) << out.log;
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x) {
        std::array<float, 4> a = testing::pixel(out, x, y, 0), b = testing::pixel(out, x, y, 1);
        for (int k = 0; k < 4; ++k) {
          if (mode == 0) {
            int32_t want = std::bit_cast<int32_t>(ti.tex.levels[0].texels[(size_t(y) * 8 + x) * 4 + size_t(k)]);
            EXPECT_EQ(a[size_t(k)], float(want)) << x << "," << y;
            EXPECT_EQ(b[size_t(k)], 0.0f);
          } else {
            // slice 1 of 2 (r = 0.75 -> floor(1.5) = 1)
            uint32_t want = std::bit_cast<uint32_t>(tu.tex.levels[0].texels[((size_t(1) * 8 + y) * 8 + x) * 4 + size_t(k)]);
            EXPECT_EQ(a[size_t(k)], float(want >> 16)) << mode << " " << x << "," << y;
            EXPECT_EQ(b[size_t(k)], float(want & 0xffff)) << mode << " " << x << "," << y;
          }
        }
      }
  }
  // LINEAR makes an integer texture incomplete: the integers (0, 0, 0, 1).
  ti.tex.sampler.mag_filter = texture::Filter::kLinear;
  testing::RenderOutput out = draw(fs, {&ti.tex, &tu.tex}, interp::Api::kGles3, [&](interp::UniformStore& u) {
    set_units(u, {"u_i", "u_u"});
    u.set("u_mode", {0.0});
  });
  ASSERT_TRUE(out.ok) << out.log;
  EXPECT_EQ(testing::pixel(out, 3, 3, 0), (std::array<float, 4>{0, 0, 0, 1}));
}

TEST(TextureGlsl, TextureSizeForEveryTarget) {
  std::mt19937 rng(66);
  Pair t2 = make_pair(texture::TextureTarget::k2D, texture::TexelFormat::kRgba8, 16, 4, 1, true, rng);
  Pair t3 = make_pair(texture::TextureTarget::k3D, texture::TexelFormat::kRgba8, 8, 4, 16, true, rng);
  Pair tc = make_pair(texture::TextureTarget::kCube, texture::TexelFormat::kRgba8, 8, 8, 6, true, rng);
  Pair ta = make_pair(texture::TextureTarget::k2DArray, texture::TexelFormat::kRgba8, 4, 8, 5, true, rng);
  t2.tex.sampler.base_level = 1;  // sizes are relative to level_base
  const char* fs = R"(#version 300 es
precision highp float;
uniform sampler2D u_2d;
uniform highp sampler3D u_3d;
uniform samplerCube u_cube;
uniform highp sampler2DArray u_arr;
layout(location = 0) out vec4 o0;
layout(location = 1) out vec4 o1;
void main() {
  o0 = vec4(textureSize(u_2d, 1), textureSize(u_cube, 2));
  o1 = vec4(textureSize(u_3d, 2), textureSize(u_arr, 1).z);
  if (textureSize(u_arr, 1).xy != ivec2(2, 4)) o1.w = -1.0;
}
)";
  testing::RenderOutput out = draw(fs, {&t2.tex, &t3.tex, &tc.tex, &ta.tex}, interp::Api::kGles3,
                                   [&](interp::UniformStore& u) { set_units(u, {"u_2d", "u_3d", "u_cube", "u_arr"}); });
  ASSERT_TRUE(out.ok) << out.log;
  EXPECT_EQ(testing::pixel(out, 1, 1, 0), (std::array<float, 4>{4, 1, 2, 2}));  // 16x4 base 1 -> 8x2, lod 1 -> 4x1
  EXPECT_EQ(testing::pixel(out, 1, 1, 1), (std::array<float, 4>{2, 1, 4, 5}));
}

TEST(TextureGlsl, VertexShaderLookupsUseLevelBase) {
  // Level L is the grey L * 40 / 255; NEAREST_MIPMAP_NEAREST with MAG NEAREST: λ = 0 reads
  // level 0 whatever the vertices' spacing.
  std::vector<uint8_t> bytes(64 * 64 * 4, 0);
  texture::Texture tex = texture::Texture::from_unorm8(64, 64, 4, bytes.data());
  int level = 1;
  for (int s = 32; s >= 1; s /= 2, ++level) tex.add_level_unorm8(s, s, std::vector<uint8_t>(size_t(s) * s * 4, uint8_t(level * 40)).data());
  tex.sampler.min_filter = texture::Filter::kNearestMipmapNearest;
  tex.sampler.mag_filter = texture::Filter::kNearest;
  const char* vs = R"(#version 300 es
in vec4 position;
in vec2 texcoord;
uniform sampler2D u_tex;
out vec4 v_col;
void main() { v_col = texture(u_tex, texcoord * 37.0); gl_Position = position; }
)";
  const char* fs = R"(#version 300 es
precision highp float;
in vec4 v_col;
out vec4 o;
void main() { o = v_col; }
)";
  testing::RenderOutput out = draw(fs, {&tex}, interp::Api::kGles3, nullptr, vs);
  ASSERT_TRUE(out.ok) << out.log;
  EXPECT_EQ(testing::pixel(out, 4, 4)[0], 0.0f);
  tex.sampler.min_lod = 2.0f;  // λ = 0 is still clamped to [min_lod, max_lod]: level 2
  out = draw(fs, {&tex}, interp::Api::kGles3, nullptr, vs);
  ASSERT_TRUE(out.ok) << out.log;
  EXPECT_FLOAT_EQ(testing::pixel(out, 4, 4)[0], 80.0f / 255.0f);
}

TEST(TextureGlsl, Es3ClampsTheBiasEs2DoesNot) {
  // A 64x64 chain with level L the grey L * 40 / 255, sampled at nearly constant coordinates:
  // λ_base = log2(64 * 1e-6 / 8) = -16.93. A bias of 18 gives λ = 1.07 (level 1) unclamped,
  // -0.93 (magnified, level 0) with ES3's clamp to ±16.
  std::vector<uint8_t> bytes(64 * 64 * 4, 0);
  texture::Texture tex = texture::Texture::from_unorm8(64, 64, 4, bytes.data());
  int level = 1;
  for (int s = 32; s >= 1; s /= 2, ++level) tex.add_level_unorm8(s, s, std::vector<uint8_t>(size_t(s) * s * 4, uint8_t(level * 40)).data());
  tex.sampler.min_filter = texture::Filter::kNearestMipmapNearest;
  tex.sampler.mag_filter = texture::Filter::kNearest;
  const char* fs1 = R"(#version 100
precision highp float;
varying vec2 v_uv;
uniform sampler2D u_tex;
void main() { gl_FragColor = texture2D(u_tex, v_uv * 1e-6, 18.0); }
)";
  const char* fs3 = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform sampler2D u_tex;
out vec4 o;
void main() { o = texture(u_tex, v_uv * 1e-6, 18.0); }
)";
  testing::RenderOutput es2 = draw(fs1, {&tex}, interp::Api::kGles2, nullptr, testing::kPassthroughVS);
  testing::RenderOutput es3 = draw(fs3, {&tex}, interp::Api::kGles3);
  ASSERT_TRUE(es2.ok) << es2.log;
  ASSERT_TRUE(es3.ok) << es3.log;
  EXPECT_FLOAT_EQ(testing::pixel(es2, 3, 3)[0], 40.0f / 255.0f);
  EXPECT_EQ(testing::pixel(es3, 3, 3)[0], 0.0f);
}

TEST(TextureGlsl, ASamplerOfAnotherTargetReadsAnEmptyBinding) {
  // GL binds per target: a samplerCube on a unit holding a 2D texture reads the unit's cube
  // binding, which is empty (incomplete): (0, 0, 0, 1).
  std::vector<uint8_t> bytes(4 * 4 * 4, 200);
  texture::Texture tex = texture::Texture::from_unorm8(4, 4, 4, bytes.data());
  tex.sampler.min_filter = texture::Filter::kLinear;
  const char* fs = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform samplerCube u_cube;
out vec4 o;
void main() { o = texture(u_cube, vec3(v_uv, 1.0)); }
)";
  testing::RenderOutput out = draw(fs, {&tex});
  ASSERT_TRUE(out.ok) << out.log;
  EXPECT_EQ(testing::pixel(out, 2, 2), (std::array<float, 4>{0, 0, 0, 1}));
}

}  // namespace
}  // namespace fragcheck

namespace fragcheck {
namespace {

TEST(TextureGlsl, ProjectiveAndExplicitForms) {
  // Each form against the exact reference at the divided coordinates and the LOD it names
  // (level 0 shifted by whole texels where there is an offset, magnified so that is exact).
  std::mt19937 rng(67);
  Pair t2 = make_pair(texture::TextureTarget::k2D, texture::TexelFormat::kRgba8, 8, 8, 1, true, rng);
  Pair t3 = make_pair(texture::TextureTarget::k3D, texture::TexelFormat::kRgba8, 8, 8, 8, true, rng);
  for (Pair* p : {&t2, &t3}) {
    p->tex.sampler.min_filter = texture::Filter::kLinearMipmapLinear;
    p->tex.sampler.mag_filter = texture::Filter::kLinear;
  }
  const char* fs = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform sampler2D u_2d;
uniform highp sampler3D u_3d;
uniform int u_mode;
out vec4 o;
void main() {
  float w = 1.0 + v_uv.x;
  if (u_mode == 0) o = textureProjLod(u_2d, vec3(v_uv * w, w), 1.25);
  else if (u_mode == 1) o = textureProjLodOffset(u_3d, vec4(v_uv * w, 0.4 * w, w), 0.7, ivec3(1, 0, -1));
  else if (u_mode == 2) o = textureProjGrad(u_2d, vec4(v_uv * w, 9.0, w), vec2(0.25, 0.0), vec2(0.0, 0.25));
  else if (u_mode == 3) o = textureProjGradOffset(u_2d, vec3(v_uv * w, w), vec2(0.02, 0.0), vec2(0.0, 0.02), ivec2(-2, 3));
  else o = textureProjOffset(u_2d, vec3(v_uv * 0.1 * w, w), ivec2(1, 1));  // λ = log2(0.1) < 0
}
)";
  reference::SamplerState rs = ref_state(t2.tex.sampler);
  for (int mode = 0; mode < 5; ++mode) {
    testing::RenderOutput out = draw(fs, {&t2.tex, &t3.tex}, interp::Api::kGles3, [&](interp::UniformStore& u) {
      set_units(u, {"u_2d", "u_3d"});
      u.set("u_mode", {double(mode)});
    });
    auto coord = [mode](float u, float v) {
      float w = 1.0f + u;
      float s = (mode == 4 ? u * 0.1f * w : u * w) / w, t = (mode == 4 ? v * 0.1f * w : v * w) / w;
      return std::array<float, 3>{s, t, mode == 1 ? 0.4f * w / w : 0.0f};
    };
    expect_pixels(out, coord, [&](double s, double t, double r) {
      switch (mode) {
        case 0: return reference::sample_2d(reference::Texture2D{t2.ref}, rs, reference::Api::kGles3, {s, t}, 1.25);
        case 1:
          // λ = 0.7 blends levels 0 and 1: the offset is one texel of each level.
          return 0.3 * reference::sample_3d(reference::Texture3D{t3.ref}, rs, reference::Api::kGles3,
                                            {s + 1.0 / 8, t, r - 1.0 / 8}, 0.0) +
                 0.7 * reference::sample_3d(reference::Texture3D{t3.ref}, rs, reference::Api::kGles3,
                                            {s + 1.0 / 4, t, r - 1.0 / 4}, 1.0);
        case 2: return reference::sample_2d(reference::Texture2D{t2.ref}, rs, reference::Api::kGles3, {s, t}, 1.0);
        case 3:
          return reference::sample_2d(reference::Texture2D{t2.ref}, rs, reference::Api::kGles3,
                                      {s - 2.0 / 8, t + 3.0 / 8}, std::log2(0.16));
        default:
          return reference::sample_2d(reference::Texture2D{t2.ref}, rs, reference::Api::kGles3, {s + 1.0 / 8, t + 1.0 / 8},
                                      -1.0);
      }
    }, "proj/explicit");
  }
}

TEST(TextureGlsl, Es100VertexLodAndProjForms) {
  // texture2DLod / texture2DProjLod / textureCubeLod in a vertex shader, texture2DProj (vec3 and
  // vec4) in a fragment shader, on constant-per-level textures: the level read shows.
  auto grey_levels = [](texture::TextureTarget target) {
    texture::Texture t;
    t.target = target;
    int depth = target == texture::TextureTarget::kCube ? 6 : 1;
    for (int side = 8, level = 0; side >= 1; side /= 2, ++level) {
      texture::TextureLevel& l = t.levels.emplace_back();
      l.width = l.height = side;
      l.depth = depth;
      l.texels.assign(size_t(side) * side * depth * 4, float(level * 40) / 255.0f);
    }
    t.sampler.min_filter = texture::Filter::kNearestMipmapNearest;
    t.sampler.mag_filter = texture::Filter::kNearest;
    return t;
  };
  texture::Texture t2 = grey_levels(texture::TextureTarget::k2D), tc = grey_levels(texture::TextureTarget::kCube);
  const char* vs = R"(#version 100
attribute vec4 position;
attribute vec2 texcoord;
uniform sampler2D u_2d;
uniform samplerCube u_cube;
varying vec4 v_a;
varying vec2 v_uv;
void main() {
  v_a = vec4(texture2DLod(u_2d, texcoord, 1.2).r, texture2DProjLod(u_2d, vec4(texcoord, 0.0, 2.0), 2.2).r,
             textureCubeLod(u_cube, vec3(1.0, texcoord), 3.0).r, 1.0);
  v_uv = texcoord;
  gl_Position = position;
}
)";
  const char* fs = R"(#version 100
precision highp float;
uniform sampler2D u_2d;
varying vec4 v_a;
varying vec2 v_uv;
uniform int u_mode;
void main() {
  if (u_mode == 0) gl_FragColor = v_a;
  else if (u_mode == 1) gl_FragColor = texture2DProj(u_2d, vec3(v_uv * 0.5, 0.5));
  else gl_FragColor = texture2DProj(u_2d, vec4(v_uv * 0.5, 7.0, 0.5), 2.0);  // λ = 0 + 2 -> level 2
}
)";
  for (int mode = 0; mode < 3; ++mode) {
    testing::RenderOutput out = draw(fs, {&t2, &tc}, interp::Api::kGles2, [&](interp::UniformStore& u) {
      set_units(u, {"u_2d", "u_cube"});
      u.set("u_mode", {double(mode)});
    }, vs);
    ASSERT_TRUE(out.ok) << out.log;
    std::array<float, 4> px = testing::pixel(out, 4, 4);
    if (mode == 0) {
      EXPECT_FLOAT_EQ(px[0], 40.0f / 255.0f);   // λ 1.2: ceil(1.7) - 1 = 1
      EXPECT_FLOAT_EQ(px[1], 80.0f / 255.0f);   // λ 2.2: level 2
      EXPECT_FLOAT_EQ(px[2], 120.0f / 255.0f);  // λ 3: level 3 (q)
    } else {
      // v_uv moves 1/8 per pixel on an 8x8 level 0: λ = 0, magnified (NEAREST), plus the bias.
      EXPECT_FLOAT_EQ(px[0], mode == 1 ? 0.0f : 80.0f / 255.0f) << mode;
    }
  }
}

}  // namespace
}  // namespace fragcheck
