// Mipmapping: glGenerateMipmap's arithmetic (MESA-NOTES C.9), level selection for the four
// mipmapped min filters (ES 2.0 eq. 3.17-3.19, ES 3.0 §3.8.10.4), the c = 0.5 threshold, bias,
// the LOD range and base/max level, completeness (ES 2.0 §3.7.10/§3.8.2, ES 3.0 §3.8.13),
// a minified quad through the renderer, the harness chain and agreement with Mesa softpipe.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "compare/metrics.h"
#include "engines/evaluator_engine.h"
#include "engines/gl_engine.h"
#include "engines/phong_engine.h"
#include "scene/image_io.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "texture/texture.h"
#include "texture/mipmap.h"
#include "texture/sample.h"
#include "reference/mesa/osmesa_renderer.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

using texture::Filter;
using texture::Texture;

uint8_t channel(const texture::MipImage8& m, int x, int y, int k) { return m.rgba8[(size_t(y) * m.width + x) * 4 + k]; }

TEST(TextureMip, GenerateMipmapsPotIsTheBoxExactly) {
  // Each 2x2 block sums to 4 S + 1, so the exact mean S + 0.25 is no rounding tie.
  std::vector<uint8_t> l0(4 * 4 * 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int k = 0; k < 4; ++k)
        l0[(size_t(y) * 4 + x) * 4 + k] = uint8_t(4 * ((x * 7 + y * 13 + k * 29) % 60) + (x % 2 == 0 && y % 2 == 0));
  std::vector<texture::MipImage8> mips = texture::generate_mipmaps(l0.data(), 4, 4);
  ASSERT_EQ(mips.size(), 2u);
  ASSERT_EQ(mips[0].width, 2);
  ASSERT_EQ(mips[0].height, 2);
  ASSERT_EQ(mips[1].width, 1);
  ASSERT_EQ(mips[1].height, 1);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      for (int k = 0; k < 4; ++k) {
        int sum = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) sum += l0[(size_t(2 * y + dy) * 4 + 2 * x + dx) * 4 + k];
        EXPECT_EQ(channel(mips[0], x, y, k), (sum - 1) / 4) << x << "," << y << "," << k;
      }
  for (int k = 0; k < 4; ++k) {
    double mean = 0;
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) mean += channel(mips[0], x, y, k) / 4.0;
    EXPECT_LE(std::fabs(channel(mips[1], 0, 0, k) - mean), 0.5) << k;
  }
}

TEST(TextureMip, GenerateMipmapsNpotIsTheBilinearBlit) {
  // r = 60 x, g = 60 y. 5 -> 2 samples u = 0.75 (texels 0,1, a = 0.75) and u = 3.25 (texels
  // 3,4, a = 0.25): 45 and 195, where a 2x2 box would give 30 and 150.
  std::vector<uint8_t> l0(5 * 5 * 4);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) {
      uint8_t* p = &l0[(size_t(y) * 5 + x) * 4];
      p[0] = uint8_t(60 * x);
      p[1] = uint8_t(60 * y);
      p[2] = 7;
      p[3] = 255;
    }
  std::vector<texture::MipImage8> mips = texture::generate_mipmaps(l0.data(), 5, 5);
  ASSERT_EQ(mips.size(), 2u);
  ASSERT_EQ(mips[0].width, 2);
  ASSERT_EQ(mips[0].height, 2);
  const int expect[2] = {45, 195};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      EXPECT_EQ(channel(mips[0], x, y, 0), expect[x]);
      EXPECT_EQ(channel(mips[0], x, y, 1), expect[y]);
      EXPECT_EQ(channel(mips[0], x, y, 2), 7);
      EXPECT_EQ(channel(mips[0], x, y, 3), 255);
    }
  EXPECT_EQ(channel(mips[1], 0, 0, 0), 120);  // 2 -> 1 is a box again
  EXPECT_EQ(channel(mips[1], 0, 0, 1), 120);
}

TEST(TextureMip, GenerateMipmapsSizesFloorDownToOne) {
  std::vector<uint8_t> l0(7 * 3 * 4, 100);
  std::vector<texture::MipImage8> a = texture::generate_mipmaps(l0.data(), 7, 3);
  ASSERT_EQ(a.size(), 2u);  // 7x3 -> 3x1 -> 1x1
  EXPECT_EQ(a[0].width, 3);
  EXPECT_EQ(a[0].height, 1);
  EXPECT_EQ(a[1].width, 1);
  EXPECT_EQ(a[1].height, 1);
  EXPECT_EQ(channel(a[0], 1, 0, 2), 100);  // constant stays constant
  std::vector<uint8_t> wide(8 * 2 * 4, 9);
  std::vector<texture::MipImage8> b = texture::generate_mipmaps(wide.data(), 8, 2);
  ASSERT_EQ(b.size(), 3u);  // 4x1, 2x1, 1x1
  EXPECT_EQ(b[0].width, 4);
  EXPECT_EQ(b[0].height, 1);
  EXPECT_EQ(b[2].width, 1);
  uint8_t one[4] = {1, 2, 3, 4};
  EXPECT_TRUE(texture::generate_mipmaps(one, 1, 1).empty());
}

/// side x side with level L a constant L*40/255 grey (alpha 1), so the level read shows.
Texture numbered_levels(int side, Filter min, Filter mag = Filter::kLinear) {
  std::vector<uint8_t> bytes(size_t(side) * side * 4, 0);
  for (size_t i = 3; i < bytes.size(); i += 4) bytes[i] = 255;
  Texture t = Texture::from_unorm8(side, side, 4, bytes.data());
  int level = 1;
  for (int s = side / 2; s >= 1; s /= 2, ++level) {
    std::vector<uint8_t> b(size_t(s) * s * 4, uint8_t(level * 40));
    for (size_t i = 3; i < b.size(); i += 4) b[i] = 255;
    t.add_level_unorm8(s, s, b.data());
  }
  t.sampler.min_filter = min;
  t.sampler.mag_filter = mag;
  return t;
}

float sample_red(const Texture& t, float lod, bool es2 = true) {
  texture::SampleRequest r;
  r.s = 0.3f;
  r.t = 0.6f;
  r.lod = lod;
  float out[4];
  texture::sample_2d(texture::plan_sampling(t, es2), r, out);
  return out[0];
}

float grey(float level) { return level * 40.0f / 255.0f; }

TEST(TextureMip, MipmapNearestPicksCeilLambdaPlusHalfMinusOne) {
  for (Filter f : {Filter::kNearestMipmapNearest, Filter::kLinearMipmapNearest}) {
    Texture t = numbered_levels(8, f, Filter::kNearest);  // c = 0: q = 3
    EXPECT_FLOAT_EQ(sample_red(t, 0.3f), grey(0)) << filter_name(f);   // λ <= 1/2: level_base
    EXPECT_FLOAT_EQ(sample_red(t, 0.7f), grey(1)) << filter_name(f);   // ceil(1.2) - 1
    EXPECT_FLOAT_EQ(sample_red(t, 1.5f), grey(1)) << filter_name(f);   // ceil(2.0) - 1
    EXPECT_FLOAT_EQ(sample_red(t, 1.51f), grey(2)) << filter_name(f);  // ceil(2.01) - 1
    EXPECT_FLOAT_EQ(sample_red(t, 3.4f), grey(3)) << filter_name(f);
    EXPECT_FLOAT_EQ(sample_red(t, 40.0f), grey(3)) << filter_name(f);  // beyond q + 1/2: q
    EXPECT_FLOAT_EQ(sample_red(t, -2.0f), grey(0)) << filter_name(f);  // magnified
  }
}

TEST(TextureMip, MipmapLinearBlendsFloorLambdaPairWithFrac) {
  for (Filter f : {Filter::kNearestMipmapLinear, Filter::kLinearMipmapLinear}) {
    Texture t = numbered_levels(8, f, Filter::kNearest);
    EXPECT_NEAR(sample_red(t, 1.25f), 0.75f * grey(1) + 0.25f * grey(2), 1e-6) << filter_name(f);
    EXPECT_NEAR(sample_red(t, 0.5f), 0.5f * grey(0) + 0.5f * grey(1), 1e-6) << filter_name(f);
    EXPECT_NEAR(sample_red(t, 2.9f), 0.1f * grey(2) + 0.9f * grey(3), 1e-6) << filter_name(f);
    EXPECT_FLOAT_EQ(sample_red(t, 3.0f), grey(3)) << filter_name(f);  // λ >= q: d1 = d2 = q
    EXPECT_FLOAT_EQ(sample_red(t, 9.0f), grey(3)) << filter_name(f);
  }
}

TEST(TextureMip, TrilinearWeightIsExactlyOneMinusFracAndFrac) {
  // NEAREST within a level reads the texel as stored, so the blend is visible bit for bit.
  Texture t = numbered_levels(8, Filter::kNearestMipmapLinear, Filter::kNearest);
  for (float lod : {0.125f, 1.75f, 2.0625f}) {
    float f = lod - std::floor(lod);
    int d1 = int(std::floor(lod));
    float expect = (1 - f) * grey(float(d1)) + f * grey(float(d1 + 1));
    EXPECT_EQ(sample_red(t, lod), expect) << lod;
  }
}

TEST(TextureMip, HalfThresholdForLinearMagWithNearestMipmapMin) {
  // MAG LINEAR with NEAREST_MIPMAP_LINEAR: c = 0.5, so λ = 0.4 is magnified (level 0 alone).
  Texture t = numbered_levels(8, Filter::kNearestMipmapLinear, Filter::kLinear);
  EXPECT_FLOAT_EQ(sample_red(t, 0.4f), grey(0));
  EXPECT_NEAR(sample_red(t, 0.6f), 0.4f * grey(0) + 0.6f * grey(1), 1e-6);
  EXPECT_TRUE(texture::linear_at(t, 0.4f));
  EXPECT_FALSE(texture::linear_at(t, 0.6f));
  // MAG NEAREST: c = 0, λ = 0.4 minifies and blends.
  t.sampler.mag_filter = Filter::kNearest;
  EXPECT_NEAR(sample_red(t, 0.4f), 0.6f * grey(0) + 0.4f * grey(1), 1e-6);
  // LINEAR_MIPMAP_LINEAR with MAG LINEAR: c = 0.
  Texture u = numbered_levels(8, Filter::kLinearMipmapLinear, Filter::kLinear);
  EXPECT_NEAR(sample_red(u, 0.4f), 0.6f * grey(0) + 0.4f * grey(1), 1e-6);
}

TEST(TextureMip, LodRangeClampsLambda) {
  Texture t = numbered_levels(8, Filter::kLinearMipmapNearest, Filter::kNearest);
  t.sampler.min_lod = 2.0f;
  EXPECT_FLOAT_EQ(sample_red(t, 0.7f), grey(2));
  EXPECT_FLOAT_EQ(sample_red(t, -5.0f), grey(2));  // clamped up to 2: minified
  t.sampler.min_lod = -1000;
  t.sampler.max_lod = 1.2f;
  EXPECT_FLOAT_EQ(sample_red(t, 5.0f), grey(1));
  Texture l = numbered_levels(8, Filter::kLinearMipmapLinear, Filter::kNearest);
  l.sampler.max_lod = 1.2f;
  EXPECT_NEAR(sample_red(l, 5.0f), 0.8f * grey(1) + 0.2f * grey(2), 1e-6);
}

TEST(TextureMip, BaseAndMaxLevelLimitTheChain) {
  Texture t = numbered_levels(8, Filter::kLinearMipmapNearest, Filter::kNearest);
  t.sampler.base_level = 1;  // 4x4 base: q = 1 + 2 = 3
  EXPECT_FLOAT_EQ(sample_red(t, -1.0f), grey(1));  // magnified: level_base
  EXPECT_FLOAT_EQ(sample_red(t, 0.7f), grey(2));   // base + ceil(1.2) - 1
  EXPECT_FLOAT_EQ(sample_red(t, 9.0f), grey(3));
  // λ is measured in level_base texels: 1/8 per pixel on a 4x4 base is half a texel.
  EXPECT_FLOAT_EQ(texture::lod_from_gradients(t, 0.125f, 0, 0, 0.125f), -1.0f);
  t.sampler.base_level = 0;
  t.sampler.max_level = 2;
  EXPECT_FLOAT_EQ(sample_red(t, 9.0f), grey(2));
  Texture l = numbered_levels(8, Filter::kLinearMipmapLinear, Filter::kNearest);
  l.sampler.max_level = 1;
  EXPECT_FLOAT_EQ(sample_red(l, 1.5f), grey(1));  // λ >= q - base: level q only
  l.sampler.max_level = 0;
  EXPECT_FLOAT_EQ(sample_red(l, 5.0f), grey(0));
}

TEST(TextureMip, Es2NpotWithMipmapFilterIsIncomplete) {
  std::vector<uint8_t> bytes(6 * 6 * 4, 200);
  Texture t = Texture::from_unorm8(6, 6, 4, bytes.data());
  for (const texture::MipImage8& m : texture::generate_mipmaps(bytes.data(), 6, 6))
    t.add_level_unorm8(m.width, m.height, m.rgba8.data());  // 3x3, 1x1: a complete chain
  t.sampler.min_filter = Filter::kLinearMipmapLinear;
  t.sampler.wrap_s = t.sampler.wrap_t = texture::Wrap::kClampToEdge;
  float out[4];
  texture::SampleRequest r;
  r.lod = 1.0f;
  texture::sample_2d(texture::plan_sampling(t, true), r, out);
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(out[3], 1.0f);
  // ES3 / desktop: NPOT mipmaps are fine.
  EXPECT_FALSE(texture::plan_sampling(t, false).incomplete);
  EXPECT_NEAR(sample_red(t, 1.0f, false), 200.0f / 255.0f, 1e-6);
  // ES2 with a non-mipmapped filter and CLAMP_TO_EDGE: complete.
  t.sampler.min_filter = Filter::kLinear;
  EXPECT_FALSE(texture::plan_sampling(t, true).incomplete);
}

TEST(TextureMip, MissingOrWrongSizedLevelIsIncomplete) {
  Texture t = numbered_levels(8, Filter::kNearestMipmapNearest);
  EXPECT_FALSE(texture::plan_sampling(t, true).incomplete);
  Texture wrong = t;
  std::vector<uint8_t> b(3 * 3 * 4, 1);
  wrong.levels.resize(2);
  wrong.add_level_unorm8(3, 3, b.data());  // level 2 must be 2x2
  wrong.add_level_unorm8(1, 1, b.data());
  EXPECT_TRUE(texture::plan_sampling(wrong, true).incomplete);
  EXPECT_TRUE(texture::plan_sampling(wrong, false).incomplete);
  EXPECT_FLOAT_EQ(sample_red(wrong, 1.0f), 0.0f);
  Texture missing = t;
  missing.levels.resize(3);  // 8, 4, 2: no 1x1
  EXPECT_TRUE(texture::plan_sampling(missing, false).incomplete);
  missing.sampler.max_level = 2;  // ... unless max_level stops before it
  EXPECT_FALSE(texture::plan_sampling(missing, false).incomplete);
  missing.sampler.min_filter = Filter::kLinear;  // non-mipmapped filters read level_base only
  missing.sampler.max_level = 1000;
  EXPECT_FALSE(texture::plan_sampling(missing, false).incomplete);
  Texture level0_only = numbered_levels(8, Filter::kLinearMipmapLinear);
  level0_only.levels.resize(1);
  EXPECT_TRUE(texture::plan_sampling(level0_only, false).incomplete);
  t.sampler.base_level = 7;  // no such level
  EXPECT_TRUE(texture::plan_sampling(t, false).incomplete);
}

const char* const kBiasFS = R"(#version 100
precision highp float;
varying vec2 v_uv;
uniform sampler2D u_tex;
uniform float u_bias;
void main() { gl_FragColor = texture2D(u_tex, v_uv, u_bias); }
)";

TEST(TextureMip, MinifiedQuadPicksTheExpectedLevelsThroughTheRenderer) {
  // A 64x64 texture on a quad of side N pixels: s moves 1/N per pixel, 64/N texels, so
  // λ = log2(64 / N): N = 8 -> 3, N = 16 -> 2; the bias adds to it.
  Texture tex = numbered_levels(64, Filter::kLinearMipmapNearest, Filter::kLinear);
  struct Case {
    int side;
    float bias, level;
  } cases[] = {{8, 0, 3}, {16, 0, 2}, {8, 1, 4}, {8, -2, 1}, {16, 10, 6}};
  for (const Case& c : cases) {
    testing::DrawSpec spec;
    spec.width = spec.height = c.side;
    spec.textures[0] = &tex;
    spec.uniforms = [&](interp::UniformStore& u) { u.set("u_bias", {double(c.bias)}); };
    testing::RenderOutput out = testing::render(kBiasFS, spec);
    ASSERT_TRUE(out.ok) << out.log;
    for (int y = 0; y < c.side; y += 3)
      for (int x = 0; x < c.side; x += 3)
        EXPECT_NEAR(testing::pixel(out, x, y)[0], grey(c.level), 1e-6) << c.side << " bias " << c.bias;
  }
  // Trilinear: N = 12 gives λ = log2(16/3) = 2.415, between levels 2 and 3.
  tex.sampler.min_filter = Filter::kLinearMipmapLinear;
  testing::DrawSpec spec;
  spec.width = spec.height = 12;
  spec.textures[0] = &tex;
  spec.uniforms = [](interp::UniformStore& u) { u.set("u_bias", {0.0}); };
  testing::RenderOutput out = testing::render(kBiasFS, spec);
  ASSERT_TRUE(out.ok) << out.log;
  float lambda = std::log2(64.0f / 12.0f);
  float f = lambda - 2.0f;
  EXPECT_NEAR(testing::pixel(out, 5, 5)[0], (1 - f) * grey(2) + f * grey(3), 1e-4);
}

TEST(TextureMip, TextureLodAndTextureGradUseTheSamePath) {
  Texture tex = numbered_levels(64, Filter::kLinearMipmapLinear, Filter::kLinear);
  tex.sampler.max_level = 1000;
  const char* fs = R"(#version 300 es
precision highp float;
in vec2 v_uv;
uniform sampler2D u_tex;
out vec4 o;
void main() {
  float a = textureLod(u_tex, v_uv, 2.25).r;
  float b = textureGrad(u_tex, v_uv, vec2(1.0 / 16.0, 0.0), vec2(0.0, 1.0 / 16.0)).r;  // λ = 2
  o = vec4(a, b, 0.0, 1.0);
}
)";
  testing::DrawSpec spec;
  spec.textures[0] = &tex;
  spec.state.api = interp::Api::kGles3;
  testing::RenderOutput out = testing::render(fs, spec, testing::kPassthroughVS300);
  ASSERT_TRUE(out.ok) << out.log;
  EXPECT_NEAR(testing::pixel(out, 3, 3)[0], 0.75f * grey(2) + 0.25f * grey(3), 1e-6);
  EXPECT_NEAR(testing::pixel(out, 3, 3)[1], grey(2), 1e-6);
}

// ---- the harness: chains built at prepare time, Mesa agreement ----

namespace fsys = std::filesystem;

class MipDir {
 public:
  MipDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fsys::path(::testing::TempDir()) / ("fragcheck_mip_" + std::string(info->name()));
    fsys::remove_all(dir_);
    fsys::create_directories(dir_);
  }
  ~MipDir() {
    std::error_code ec;
    fsys::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream((dir_ / name).string(), std::ios::binary) << text;
    return (dir_ / name).string();
  }
  /// A side x side PNG of deterministic noise.
  std::string noise_png(const std::string& name, int side) const {
    interp::Framebuffer fb(side, side);
    uint32_t s = 12345;
    for (float& v : fb.color[0]) {
      s = s * 1664525u + 1013904223u;
      v = float((s >> 24) & 0xff) / 255.0f;
    }
    for (size_t i = 3; i < fb.color[0].size(); i += 4) fb.color[0][i] = 1.0f;
    std::string error;
    std::string path = (dir_ / name).string();
    EXPECT_TRUE(scene::write_image(path, fb, &error)) << error;
    return path;
  }

 private:
  fsys::path dir_;
};

const char* const kQuadVS = R"(#version 100
attribute vec4 position;
attribute vec2 texcoord;
varying vec2 v_uv;
void main() { v_uv = texcoord; gl_Position = position; }
)";

std::string mip_scene(const std::string& min_filter, int size, const std::string& extra = "") {
  return R"({"width": )" + std::to_string(size) + R"(, "height": )" + std::to_string(size) + R"(,
  "vertex_shader": "q.vert", "fragment_shader": "q.frag",
  "geometry": {"type": "fullscreen_quad"},
  "samplers": {"u_tex": {"image": "noise.png", "min_filter": ")" + min_filter + R"(", "mag_filter": "linear")" +
         extra + R"(}}
})";
}

bool load(const MipDir& d, const std::string& scene_text, scene::Scene* scene, scene::PreparedScene* prepared,
          std::string* log) {
  Diagnostics diags;
  bool ok = scene::load_scene(d.write("scene.json", scene_text), scene, &diags) &&
            scene::prepare_scene(*scene, prepared, &diags);
  *log = format_diagnostics(diags);
  return ok;
}

TEST(TextureMip, HarnessBuildsTheChainOnlyForMipmappedMinFilters) {
  MipDir d;
  d.noise_png("noise.png", 32);
  d.write("q.vert", kQuadVS);
  d.write("q.frag", R"(#version 100
precision highp float;
varying vec2 v_uv;
uniform sampler2D u_tex;
void main() { gl_FragColor = texture2D(u_tex, v_uv * 3.0); }
)");
  for (const char* f : {"nearest", "linear"}) {
    scene::Scene scene;
    scene::PreparedScene prepared;
    std::string log;
    ASSERT_TRUE(load(d, mip_scene(f, 16), &scene, &prepared, &log)) << log;
    ASSERT_EQ(prepared.textures.size(), 1u);
    EXPECT_EQ(prepared.textures[0].levels.size(), 1u) << f;
    EXPECT_EQ(engines::gl_request(scene, prepared).textures[0].levels.size(), 1u) << f;
  }
  scene::Scene scene;
  scene::PreparedScene prepared;
  std::string log;
  ASSERT_TRUE(load(d, mip_scene("linear_mipmap_nearest", 16), &scene, &prepared, &log)) << log;
  const scene::PreparedTexture& t = prepared.textures[0];
  ASSERT_EQ(t.levels.size(), 6u);  // 32, 16, 8, 4, 2, 1
  EXPECT_EQ(t.levels.back().width, 1);
  std::vector<texture::MipImage8> expect = texture::generate_mipmaps(t.levels[0].data.data(), 32, 32);
  for (size_t i = 0; i < expect.size(); ++i) EXPECT_EQ(t.levels[i + 1].data, expect[i].rgba8) << i;
  reference::GlRenderRequest r = engines::gl_request(scene, prepared);
  ASSERT_EQ(r.textures[0].levels.size(), 6u);
  EXPECT_EQ(r.textures[0].levels[3].width, 4);
  EXPECT_EQ(r.textures[0].levels[3].data, t.levels[3].data);
}

TEST(TextureMip, SceneSamplerLodStateIsParsedAndValidated) {
  MipDir d;
  d.noise_png("noise.png", 8);
  d.write("q.vert", kQuadVS);
  d.write("q.frag", R"(#version 100
precision highp float;
varying vec2 v_uv;
uniform sampler2D u_tex;
void main() { gl_FragColor = texture2D(u_tex, v_uv); }
)");
  scene::Scene scene;
  scene::PreparedScene prepared;
  std::string log;
  ASSERT_TRUE(load(d,
                   mip_scene("linear_mipmap_linear", 8,
                             R"(, "min_lod": 0.5, "max_lod": 2.5, "base_level": 1, "max_level": 2)"),
                   &scene, &prepared, &log))
      << log;
  const texture::SamplerState& s = prepared.textures[0].state;
  EXPECT_EQ(s.min_lod, 0.5f);
  EXPECT_EQ(s.max_lod, 2.5f);
  EXPECT_EQ(s.base_level, 1);
  EXPECT_EQ(s.max_level, 2);
  for (const char* bad : {R"(, "base_level": -1)", R"(, "max_level": 1.5)", R"(, "min_lod": "x")",
                          R"(, "max_lod": 1e9)"}) {
    scene::Scene sc;
    scene::PreparedScene pr;
    EXPECT_FALSE(load(d, mip_scene("linear", 8, bad), &sc, &pr, &log)) << bad;
    EXPECT_NE(log.find("scene.json:"), std::string::npos) << log;
    EXPECT_NE(log.find("must be"), std::string::npos) << log;
  }
}

/// The interpreter against softpipe on a minified LINEAR_MIPMAP_LINEAR scene. softpipe's ρ is
/// max(|du/dx|, |du/dy|, |dv/dx|, |dv/dy|), not the exact length; the two agree when each
/// screen axis moves along one texture axis. So the scene is an axis-aligned plane scaled down
/// uniformly: a 256x256 noise texture repeated 1.5 times over 128x128 pixels, du/dx = dv/dy = 3,
/// λ = log2 3 = 1.585 everywhere: a real blend of levels 1 and 2 on every pixel.
TEST(TextureMip, TrilinearAgreesWithSoftpipe) {
  MipDir d;
  d.noise_png("noise.png", 256);
  d.write("q.vert", kQuadVS);
  d.write("q.frag", R"(#version 100
precision highp float;
varying vec2 v_uv;
uniform sampler2D u_tex;
void main() { gl_FragColor = texture2D(u_tex, v_uv * 1.5); }
)");
  scene::Scene scene;
  scene::PreparedScene prepared;
  std::string log;
  ASSERT_TRUE(load(d, mip_scene("linear_mipmap_linear", 128), &scene, &prepared, &log)) << log;
  ASSERT_EQ(prepared.textures[0].levels.size(), 9u);  // 256 down to 1
  engines::EngineRun interp = engines::run_interpreter(scene, prepared, 1, nullptr);
  ASSERT_TRUE(interp.ok) << interp.error;
  reference::OsmesaOptions o;
  o.driver = reference::OsmesaOptions::Driver::kSoftpipe;
  o.worker_path = FRAGCHECK_MESA_WORKER;
  o.timeout_seconds = 120;
  auto softpipe = reference::make_osmesa_renderer(o);
  engines::EngineRun mesa = engines::run_gl(*softpipe, scene, prepared);
  ASSERT_TRUE(mesa.ok) << mesa.error;
  compare::CompareReport c = compare::compare_images(interp.image, mesa.image, compare::Tolerance{});
  ASSERT_GT(c.compared, 16000u);
  double within_one = double(c.steps_histogram[0] + c.steps_histogram[1]) / double(c.compared);
  ::testing::Test::RecordProperty("softpipe", compare::summary_line(c));  // in --gtest_output=xml
  EXPECT_GE(within_one, 0.99) << compare::summary_line(c);
  // Same levels (uploaded, not regenerated by Mesa) and the same filter arithmetic: the floats
  // agree to rounding (measured: max abs 1.2e-7); level 0 alone would be off by tens of steps.
  EXPECT_LT(c.max_abs, 1e-4) << compare::summary_line(c);
}

}  // namespace
}  // namespace fragcheck
