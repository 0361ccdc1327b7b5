// The interpreter's sampler (texture/sample.h) against the project's exact double
// reference (reference/texture/sampler*.h) on every target: 2D, cube (ES2 per face, ES3
// seamless), 3D and 2D arrays, the shadow forms, every float format, at many random
// coordinates, LODs and sampler states. A lookup agrees when it is within 1e-5 of the exact
// value at the same coordinates, or at coordinates one fp32 rounding step away (an exact texel
// or face boundary, where float and double may pick different texels). Also: texel conversion
// from upload bytes, and the completeness rules per target.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include "texture/texture.h"
#include "texture/texel_convert.h"
#include "texture/sample.h"
#include "reference/texture/sampler.h"
#include "reference/texture/sampler_3d.h"
#include "reference/texture/sampler_cube.h"
#include "tests/texture/texture_pair.h"

namespace fragcheck {
namespace {

using texture_testing::agrees;
using texture_testing::final_lod;
using texture_testing::kFilters;
using texture_testing::kWraps;
using texture_testing::make_pair;
using texture_testing::Pair;
using texture_testing::ref_state;
using texture_testing::show;

using texture::Filter;
using texture::TexelFormat;
using texture::TextureTarget;
using texture::Wrap;

// ---- texel conversion ---------------------------------------------------------------------

TEST(TextureConvert, HalfToFloatIsExactForEveryPattern) {
  for (uint32_t h = 0; h < 0x10000; ++h) {
    int exp = int((h >> 10) & 0x1f), mant = int(h & 0x3ff);
    double sign = (h & 0x8000) ? -1.0 : 1.0;
    float got = texture::half_to_float(uint16_t(h));
    if (exp == 31) {
      if (mant == 0) EXPECT_EQ(got, float(sign * INFINITY)) << h;
      else EXPECT_TRUE(std::isnan(got)) << h;
      continue;
    }
    double want = exp == 0 ? sign * std::ldexp(mant, -24) : sign * std::ldexp(1024 + mant, exp - 25);
    ASSERT_EQ(double(got), want) << h;
    ASSERT_EQ(std::signbit(got), sign < 0) << h;
  }
}

TEST(TextureConvert, EveryFormatExpandsPerTable315) {
  auto one = [](TexelFormat f, std::vector<uint8_t> bytes) {
    texture::TextureLevel l;
    std::string why;
    EXPECT_TRUE(texture::convert_level(f, 1, 1, 1, bytes.data(), bytes.size(), &l, &why)) << why;
    return l.texels;
  };
  auto bits = [](float f) { return std::bit_cast<uint32_t>(f); };
  std::vector<float> v = one(TexelFormat::kRgba8, {0, 1, 128, 255});
  EXPECT_EQ(v, (std::vector<float>{0.0f, 1.0f / 255.0f, 128.0f / 255.0f, 1.0f}));
  EXPECT_EQ(one(TexelFormat::kRgb8, {10, 20, 30}), (std::vector<float>{10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 1}));
  EXPECT_EQ(one(TexelFormat::kLuminance8, {51}), (std::vector<float>{0.2f, 0.2f, 0.2f, 1}));
  EXPECT_EQ(one(TexelFormat::kLuminanceAlpha8, {51, 102}), (std::vector<float>{0.2f, 0.2f, 0.2f, 0.4f}));
  EXPECT_EQ(one(TexelFormat::kAlpha8, {102}), (std::vector<float>{0, 0, 0, 0.4f}));
  for (int k : {0, 10, 11, 100, 200, 255}) {
    v = one(TexelFormat::kSrgb8Alpha8, {uint8_t(k), uint8_t(k), uint8_t(k), uint8_t(k)});
    EXPECT_EQ(v[0], float(reference::srgb_to_linear(k / 255.0))) << k;  // eq. 3.24, rounded once
    EXPECT_EQ(v[3], float(k) / 255.0f) << k;                               // alpha stays linear
  }
  uint16_t h[4] = {0x3c00, 0xc000, 0x0001, 0x7bff};  // 1, -2, 2^-24, 65504
  std::vector<uint8_t> hb(8);
  std::memcpy(hb.data(), h, 8);
  EXPECT_EQ(one(TexelFormat::kRgba16f, hb), (std::vector<float>{1.0f, -2.0f, std::ldexp(1.0f, -24), 65504.0f}));
  float f[4] = {0.1f, -3.5f, 1e30f, 0.0f};
  std::vector<uint8_t> fb(16);
  std::memcpy(fb.data(), f, 16);
  EXPECT_EQ(one(TexelFormat::kRgba32f, fb), (std::vector<float>(f, f + 4)));
  float d = 0.625f;
  std::vector<uint8_t> db(4);
  std::memcpy(db.data(), &d, 4);
  EXPECT_EQ(one(TexelFormat::kDepth32f, db), (std::vector<float>{0.625f, 0, 0, 1}));
  v = one(TexelFormat::kRgba8i, {0x80, 0x7f, 0xff, 0});
  EXPECT_EQ(bits(v[0]), uint32_t(-128));
  EXPECT_EQ(bits(v[1]), 127u);
  EXPECT_EQ(bits(v[2]), uint32_t(-1));
  v = one(TexelFormat::kRgba8ui, {0x80, 0x7f, 0xff, 0});
  EXPECT_EQ(bits(v[0]), 128u);
  EXPECT_EQ(bits(v[2]), 255u);
  uint32_t w[4] = {0x7fc00001u, 0xffffffffu, 0x80000000u, 7};  // a NaN pattern survives as an integer
  std::vector<uint8_t> wb(16);
  std::memcpy(wb.data(), w, 16);
  for (TexelFormat fmt : {TexelFormat::kRgba32i, TexelFormat::kRgba32ui}) {
    v = one(fmt, wb);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(bits(v[size_t(k)]), w[k]);
  }
}

TEST(TextureConvert, WrongByteCountOrSizeIsAnError) {
  texture::TextureLevel l;
  std::string why;
  std::vector<uint8_t> b(15);
  EXPECT_FALSE(texture::convert_level(TexelFormat::kRgba8, 2, 2, 1, b.data(), b.size(), &l, &why));
  EXPECT_NE(why.find("needs 16 bytes, got 15"), std::string::npos) << why;
  EXPECT_FALSE(texture::convert_level(TexelFormat::kRgba8, 0, 2, 1, b.data(), 0, &l, &why));
  EXPECT_NE(why.find("not positive"), std::string::npos) << why;
}

void random_state(texture::SamplerState& s, std::mt19937& rng, bool es3, bool mip_ok = true) {
  s.min_filter = kFilters[rng() % (mip_ok ? 6 : 2)];
  s.mag_filter = kFilters[rng() % 2];
  s.wrap_s = kWraps[rng() % 3];
  s.wrap_t = kWraps[rng() % 3];
  s.wrap_r = kWraps[rng() % 3];
  if (es3 && rng() % 3 == 0) {
    s.min_lod = float(int(rng() % 5) - 1) * 0.75f;
    s.max_lod = s.min_lod + float(rng() % 4) * 0.5f;
  }
  if (es3 && rng() % 4 == 0) s.base_level = 1;
}

TEST(TextureTargets, TwoDAgreesWithTheReferenceInEveryFormat) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<float> coord(-1.5f, 2.5f), lod(-2.0f, 6.0f);
  int compared = 0;
  for (TexelFormat f : {TexelFormat::kRgba8, TexelFormat::kRgb8, TexelFormat::kLuminance8, TexelFormat::kLuminanceAlpha8,
                        TexelFormat::kAlpha8, TexelFormat::kSrgb8Alpha8, TexelFormat::kRgba16f, TexelFormat::kRgba32f})
    for (bool es3 : {false, true})
      for (int round = 0; round < 12; ++round) {
        int w = round % 2 ? 1 + int(rng() % 13) : 1 << (rng() % 5), h = round % 2 ? 1 + int(rng() % 9) : 1 << (rng() % 4);
        Pair p = make_pair(TextureTarget::k2D, f, w, h, 1, true, rng);
        random_state(p.tex.sampler, rng, es3);
        reference::Texture2D rt{p.ref};
        reference::SamplerState rs = ref_state(p.tex.sampler);
        reference::Api api = es3 ? reference::Api::kGles3 : reference::Api::kGles2;
        texture::SamplePlan plan = texture::plan_sampling(p.tex, es3 ? texture::es3_rules() : texture::es2_rules());
        ASSERT_EQ(plan.incomplete, !reference::is_complete_2d(rt, rs, api)) << texture::format_info(f).name;
        for (int n = 0; n < 60; ++n) {
          texture::SampleRequest req;
          req.s = coord(rng);
          req.t = coord(rng);
          req.lod = lod(rng);
          float got[4];
          texture::sample(plan, req, got);
          auto ref = [&](double s, double t, double) { return reference::sample_2d(rt, rs, api, {s, t}, final_lod(req.lod, rs)); };
          ASSERT_TRUE(agrees(got, ref, req.s, req.t, 0))
              << texture::format_info(f).name << " " << w << "x" << h << " " << filter_name(p.tex.sampler.min_filter)
              << "/" << filter_name(p.tex.sampler.mag_filter) << " s " << req.s << " t " << req.t << " lod " << req.lod
              << " " << show(got, ref(req.s, req.t, 0));
          ++compared;
        }
      }
  EXPECT_EQ(compared, 8 * 2 * 12 * 60);
}

TEST(TextureTargets, CubeAgreesWithTheReferenceSeamlessAndPerFace) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> dir(-1.0f, 1.0f), lod(-1.5f, 5.0f);
  for (bool es3 : {false, true})
    for (int round = 0; round < 30; ++round) {
      int side = es3 ? 1 + int(rng() % 9) : 1 << (rng() % 4);
      TexelFormat f = round % 3 == 0 ? TexelFormat::kRgba16f : TexelFormat::kRgba8;
      Pair p = make_pair(TextureTarget::kCube, f, side, side, 6, true, rng);
      random_state(p.tex.sampler, rng, es3);
      reference::TextureCube rc = p.cube();
      reference::SamplerState rs = ref_state(p.tex.sampler);
      reference::Api api = es3 ? reference::Api::kGles3 : reference::Api::kGles2;
      texture::SamplePlan plan = texture::plan_sampling(p.tex, es3 ? texture::es3_rules() : texture::es2_rules());
      ASSERT_EQ(plan.incomplete, !reference::is_complete_cube(rc, rs, api));
      for (int n = 0; n < 150; ++n) {
        texture::SampleRequest req;
        req.s = dir(rng);
        req.t = dir(rng);
        req.r = dir(rng);
        if (n % 5 == 0) req.t = req.s * (n % 2 ? 1.0f : -1.0f);  // on an edge between faces
        req.lod = lod(rng);
        float got[4];
        texture::sample(plan, req, got);
        auto ref = [&](double x, double y, double z) { return reference::sample_cube(rc, rs, api, {x, y, z}, final_lod(req.lod, rs)); };
        ASSERT_TRUE(agrees(got, ref, req.s, req.t, req.r))
            << (es3 ? "es3" : "es2") << " side " << side << " " << filter_name(p.tex.sampler.min_filter) << "/"
            << filter_name(p.tex.sampler.mag_filter) << " dir " << req.s << "," << req.t << "," << req.r << " lod "
            << req.lod << " " << show(got, ref(req.s, req.t, req.r));
      }
    }
}

TEST(TextureTargets, ThreeDAgreesWithTheReference) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<float> coord(-1.5f, 2.5f), lod(-2.0f, 5.0f);
  for (int round = 0; round < 40; ++round) {
    Pair p = make_pair(TextureTarget::k3D, round % 4 == 0 ? TexelFormat::kRgba32f : TexelFormat::kRgba8,
                       1 + int(rng() % 9), 1 + int(rng() % 7), 1 + int(rng() % 6), true, rng);
    random_state(p.tex.sampler, rng, true);
    reference::Texture3D rt{p.ref};
    reference::SamplerState rs = ref_state(p.tex.sampler);
    texture::SamplePlan plan = texture::plan_sampling(p.tex, texture::es3_rules());
    ASSERT_EQ(plan.incomplete, !reference::is_complete_3d(rt, rs, reference::Api::kGles3));
    for (int n = 0; n < 100; ++n) {
      texture::SampleRequest req;
      req.s = coord(rng);
      req.t = coord(rng);
      req.r = coord(rng);
      req.lod = lod(rng);
      float got[4];
      texture::sample(plan, req, got);
      auto ref = [&](double s, double t, double r) {
        return reference::sample_3d(rt, rs, reference::Api::kGles3, {s, t, r}, final_lod(req.lod, rs));
      };
      ASSERT_TRUE(agrees(got, ref, req.s, req.t, req.r))
          << filter_name(p.tex.sampler.min_filter) << "/" << filter_name(p.tex.sampler.mag_filter) << " "
          << req.s << "," << req.t << "," << req.r << " lod " << req.lod << " " << show(got, ref(req.s, req.t, req.r));
    }
  }
}

TEST(TextureTargets, TwoDArrayAgreesWithTheReference) {
  std::mt19937 rng(44);
  std::uniform_real_distribution<float> coord(-1.5f, 2.5f), lod(-2.0f, 5.0f);
  for (int round = 0; round < 40; ++round) {
    int layers = 1 + int(rng() % 5);
    Pair p = make_pair(TextureTarget::k2DArray, TexelFormat::kRgba8, 1 + int(rng() % 9), 1 + int(rng() % 9), layers,
                       true, rng);
    random_state(p.tex.sampler, rng, true);
    reference::Texture2DArray rt{p.ref};
    reference::SamplerState rs = ref_state(p.tex.sampler);
    texture::SamplePlan plan = texture::plan_sampling(p.tex, texture::es3_rules());
    ASSERT_EQ(plan.incomplete, !reference::is_complete_2d_array(rt, rs, reference::Api::kGles3));
    std::uniform_real_distribution<float> layer(-1.0f, float(layers) + 0.5f);
    for (int n = 0; n < 100; ++n) {
      texture::SampleRequest req;
      req.s = coord(rng);
      req.t = coord(rng);
      req.r = n % 4 == 0 ? float(int(rng() % unsigned(layers))) + 0.5f : layer(rng);  // also exact halves
      req.lod = lod(rng);
      float got[4];
      texture::sample(plan, req, got);
      auto ref = [&](double s, double t, double) {
        return reference::sample_2d_array(rt, rs, reference::Api::kGles3, {s, t, double(req.r)}, final_lod(req.lod, rs));
      };
      ASSERT_TRUE(agrees(got, ref, req.s, req.t, 0)) << "layer " << req.r << " " << show(got, ref(req.s, req.t, 0));
    }
  }
}

TEST(TextureTargets, ShadowLookupsCompareEachTexelBeforeFiltering) {
  std::mt19937 rng(45);
  std::uniform_real_distribution<float> coord(-0.5f, 1.5f), dir(-1.0f, 1.0f), unit(0.0f, 1.0f), lod(-1.0f, 4.0f);
  for (int func = 0; func < 8; ++func)
    for (TextureTarget target : {TextureTarget::k2D, TextureTarget::kCube, TextureTarget::k2DArray})
      for (int round = 0; round < 4; ++round) {
        int side = 1 + int(rng() % 8);
        Pair p = make_pair(target, TexelFormat::kDepth32f, side, side, target == TextureTarget::kCube ? 6 : target == TextureTarget::k2D ? 1 : 3, true,
                           rng);
        random_state(p.tex.sampler, rng, true);
        p.tex.sampler.compare = true;
        p.tex.sampler.compare_func = texture::CompareFunc(func);
        reference::SamplerState rs = ref_state(p.tex.sampler);
        texture::SamplePlan plan = texture::plan_sampling(p.tex, texture::es3_rules());
        reference::TextureCube rc = target == TextureTarget::kCube ? p.cube() : reference::TextureCube{};
        for (int n = 0; n < 60; ++n) {
          texture::SampleRequest req;
          bool cube = target == TextureTarget::kCube;
          req.s = cube ? dir(rng) : coord(rng);
          req.t = cube ? dir(rng) : coord(rng);
          req.r = cube ? dir(rng) : float(rng() % 3);
          req.dref = unit(rng);
          if (n % 6 == 0) req.dref = p.tex.levels[0].texels[0];  // EQUAL / NOTEQUAL see a hit
          req.lod = lod(rng);
          float got[4];
          texture::sample(plan, req, got);
          auto ref = [&](double s, double t, double r) {
            if (target == TextureTarget::k2D)
              return reference::sample_2d(reference::Texture2D{p.ref}, rs, reference::Api::kGles3, {s, t}, final_lod(req.lod, rs),
                                          req.dref);
            if (cube) return reference::sample_cube(rc, rs, reference::Api::kGles3, {s, t, r}, final_lod(req.lod, rs), req.dref);
            return reference::sample_2d_array(reference::Texture2DArray{p.ref}, rs, reference::Api::kGles3,
                                              {s, t, double(req.r)}, final_lod(req.lod, rs), req.dref);
          };
          ASSERT_TRUE(agrees(got, ref, req.s, req.t, cube ? req.r : 0))
              << "func " << func << " target " << texture::target_name(target) << " " << show(got, ref(req.s, req.t, req.r));
        }
      }
}

TEST(TextureTargets, LodFormulasMatchTheReference) {
  std::mt19937 rng(46);
  std::uniform_real_distribution<float> d(-0.3f, 0.3f), dir(-1.0f, 1.0f);
  Pair t2 = make_pair(TextureTarget::k2D, TexelFormat::kRgba8, 16, 8, 1, false, rng);
  Pair t3 = make_pair(TextureTarget::k3D, TexelFormat::kRgba8, 16, 8, 4, false, rng);
  Pair tc = make_pair(TextureTarget::kCube, TexelFormat::kRgba8, 8, 8, 6, false, rng);
  reference::SamplerState rs;
  texture::SamplePlan p2 = texture::plan_sampling(t2.tex, texture::es3_rules());
  texture::SamplePlan p3 = texture::plan_sampling(t3.tex, texture::es3_rules());
  texture::SamplePlan pc = texture::plan_sampling(tc.tex, texture::es3_rules());
  reference::TextureCube rc = tc.cube();
  for (int n = 0; n < 500; ++n) {
    float dx[3] = {d(rng), d(rng), d(rng)}, dy[3] = {d(rng), d(rng), d(rng)};
    double want2 = reference::lambda_base_2d(reference::Texture2D{t2.ref}, rs, reference::Api::kGles3, {dx[0], dx[1]},
                                             {dy[0], dy[1]});
    EXPECT_NEAR(texture::lod_from_gradients(p2, dx[0], dx[1], dy[0], dy[1]), want2, 1e-5);
    double want3 = reference::lambda_base_3d(reference::Texture3D{t3.ref}, rs, reference::Api::kGles3,
                                             {dx[0], dx[1], dx[2]}, {dy[0], dy[1], dy[2]});
    EXPECT_NEAR(texture::lod_from_gradients_3d(p3, dx, dy), want3, 1e-5);
    float v[3] = {dir(rng), dir(rng), dir(rng)};
    double wantc = reference::lambda_base_cube(rc, rs, reference::Api::kGles3, {v[0], v[1], v[2]},
                                               {dx[0], dx[1], dx[2]}, {dy[0], dy[1], dy[2]});
    EXPECT_NEAR(texture::lod_from_gradients_cube(pc, v, dx, dy), wantc, 1e-4 * std::max(1.0, std::fabs(wantc)));
  }
}

TEST(TextureTargets, CubeFaceSelectionFollowsTable321) {
  struct Case {
    float x, y, z;
    int face;
    float s, t;
  } cases[] = {
      {1, 0.5f, -0.5f, 0, 0.75f, 0.25f},  // +X: sc = -rz, tc = -ry
      {-1, 0.5f, -0.5f, 1, 0.25f, 0.25f},  // -X: sc = rz, tc = -ry
      {0.5f, 1, -0.5f, 2, 0.75f, 0.25f},   // +Y: sc = rx, tc = rz
      {0.5f, -1, -0.5f, 3, 0.75f, 0.75f},  // -Y: sc = rx, tc = -rz
      {0.5f, -0.5f, 1, 4, 0.75f, 0.75f},   // +Z: sc = rx, tc = -ry
      {0.5f, -0.5f, -1, 5, 0.25f, 0.75f},  // -Z: sc = -rx, tc = -ry
      {1, 1, 1, 0, 0.0f, 0.0f},            // ties: x wins
      {0, 1, 1, 2, 0.5f, 1.0f},            // y beats z
  };
  for (const Case& c : cases) {
    texture::CubeCoord got = texture::select_cube_face(c.x, c.y, c.z);
    reference::CubeFaceCoord want = reference::select_cube_face({c.x, c.y, c.z});
    EXPECT_EQ(got.face, c.face) << c.x << "," << c.y << "," << c.z;
    EXPECT_EQ(int(want.face), c.face);
    EXPECT_FLOAT_EQ(got.s, c.s);
    EXPECT_FLOAT_EQ(got.t, c.t);
  }
}

// ---- completeness per target (ES 2.0 §3.7.10/§3.8.2, ES 3.0 §3.8.13) -------------------------

bool incomplete(const texture::Texture& t, const texture::TextureRules& r) { return texture::plan_sampling(t, r).incomplete; }

TEST(TextureCompleteness, CubeNeedsSquareFacesAndAHalvingChain) {
  std::mt19937 rng(47);
  Pair p = make_pair(TextureTarget::kCube, TexelFormat::kRgba8, 8, 8, 6, true, rng);
  p.tex.sampler.min_filter = Filter::kLinearMipmapLinear;
  EXPECT_FALSE(incomplete(p.tex, texture::es2_rules()));
  texture::Texture wrong_faces = p.tex;
  wrong_faces.levels[0].depth = 5;  // five faces' worth of texels: malformed, never read
  wrong_faces.levels[0].texels.resize(8 * 8 * 5 * 4);
  EXPECT_TRUE(incomplete(wrong_faces, texture::es3_rules()));
  Pair rect = make_pair(TextureTarget::kCube, TexelFormat::kRgba8, 8, 4, 6, false, rng);  // not square
  rect.tex.sampler.min_filter = Filter::kLinear;
  EXPECT_TRUE(incomplete(rect.tex, texture::es3_rules()));
  texture::Texture short_chain = p.tex;
  short_chain.levels.pop_back();
  EXPECT_TRUE(incomplete(short_chain, texture::es3_rules()));
  short_chain.sampler.min_filter = Filter::kLinear;  // level_base only
  EXPECT_FALSE(incomplete(short_chain, texture::es3_rules()));
  // ES2 NPOT cube: CLAMP_TO_EDGE and no mipmaps, else (0, 0, 0, 1); ES3 takes any size.
  Pair npot = make_pair(TextureTarget::kCube, TexelFormat::kRgba8, 6, 6, 6, true, rng);
  npot.tex.sampler.min_filter = Filter::kLinear;
  EXPECT_TRUE(incomplete(npot.tex, texture::es2_rules()));  // REPEAT
  npot.tex.sampler.wrap_s = npot.tex.sampler.wrap_t = Wrap::kClampToEdge;
  EXPECT_FALSE(incomplete(npot.tex, texture::es2_rules()));
  npot.tex.sampler.min_filter = Filter::kNearestMipmapNearest;
  EXPECT_TRUE(incomplete(npot.tex, texture::es2_rules()));
  EXPECT_FALSE(incomplete(npot.tex, texture::es3_rules()));
}

TEST(TextureCompleteness, ThreeDHalvesDepthAndArraysKeepTheirLayers) {
  std::mt19937 rng(48);
  Pair t3 = make_pair(TextureTarget::k3D, TexelFormat::kRgba8, 8, 4, 16, true, rng);  // 5 levels: depth is largest
  ASSERT_EQ(t3.tex.levels.size(), 5u);
  t3.tex.sampler.min_filter = Filter::kNearestMipmapNearest;
  EXPECT_FALSE(incomplete(t3.tex, texture::es3_rules()));
  texture::Texture flat = t3.tex;
  flat.levels[1].depth = 16;  // depth did not halve
  flat.levels[1].texels.resize(size_t(4) * 2 * 16 * 4);
  EXPECT_TRUE(incomplete(flat, texture::es3_rules()));
  texture::Texture four = t3.tex;
  four.levels.resize(4);  // 8x4x16 needs 16 -> 1: five levels
  EXPECT_TRUE(incomplete(four, texture::es3_rules()));
  Pair arr = make_pair(TextureTarget::k2DArray, TexelFormat::kRgba8, 4, 4, 3, true, rng);
  arr.tex.sampler.min_filter = Filter::kLinearMipmapNearest;
  EXPECT_FALSE(incomplete(arr.tex, texture::es3_rules()));
  arr.tex.levels[2].depth = 2;  // a level with fewer layers
  arr.tex.levels[2].texels.resize(size_t(1) * 1 * 2 * 4);
  EXPECT_TRUE(incomplete(arr.tex, texture::es3_rules()));
}

TEST(TextureCompleteness, UnfilterableFormatsNeedNearestFilters) {
  std::mt19937 rng(49);
  for (TexelFormat f : {TexelFormat::kRgba8i, TexelFormat::kRgba8ui, TexelFormat::kRgba32i, TexelFormat::kRgba32ui,
                        TexelFormat::kRgba32f, TexelFormat::kDepth32f}) {
    Pair p = make_pair(TextureTarget::k2D, f, 4, 4, 1, true, rng);
    bool integer = texture::format_info(f).kind != texture::TexelKind::kFloat;
    for (Filter min : kFilters)
      for (Filter mag : {Filter::kNearest, Filter::kLinear}) {
        p.tex.sampler.min_filter = min;
        p.tex.sampler.mag_filter = mag;
        bool nearest = mag == Filter::kNearest && (min == Filter::kNearest || min == Filter::kNearestMipmapNearest);
        EXPECT_EQ(incomplete(p.tex, texture::es3_rules()), !nearest) << texture::format_info(f).name;
        // Desktop GL and ES2 (with OES_texture_float) filter float and depth textures; integers never.
        EXPECT_EQ(incomplete(p.tex, texture::desktop_rules()), integer && !nearest) << texture::format_info(f).name;
        if (f == TexelFormat::kDepth32f) {
          p.tex.sampler.compare = true;  // comparison makes depth filterable (§3.8.13)
          EXPECT_FALSE(incomplete(p.tex, texture::es3_rules())) << filter_name(min) << "/" << filter_name(mag);
          p.tex.sampler.compare = false;
        }
      }
  }
}

TEST(TextureCompleteness, IncompleteSamplesZeroZeroZeroOneAsFloatsOrIntegers) {
  std::mt19937 rng(50);
  Pair p = make_pair(TextureTarget::k2D, TexelFormat::kRgba32i, 4, 4, 1, false, rng);
  p.tex.sampler.min_filter = p.tex.sampler.mag_filter = Filter::kLinear;
  texture::SamplePlan plan = texture::plan_sampling(p.tex, texture::es3_rules());
  ASSERT_TRUE(plan.incomplete);
  float out[4];
  texture::sample(plan, texture::SampleRequest{}, out);
  uint32_t bits[4];
  std::memcpy(bits, out, 16);
  EXPECT_EQ(bits[0], 0u);
  EXPECT_EQ(bits[2], 0u);
  EXPECT_EQ(bits[3], 1u);  // the integer 1, not 1.0f
  texture::fetch_texel(plan, 0, 0, 0, 0, out);
  std::memcpy(bits, out, 16);
  EXPECT_EQ(bits[3], 1u);
  Pair f = make_pair(TextureTarget::k3D, TexelFormat::kRgba8, 4, 4, 4, false, rng);
  f.tex.sampler.base_level = 2;  // no such level
  plan = texture::plan_sampling(f.tex, texture::es3_rules());
  texture::sample(plan, texture::SampleRequest{}, out);
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(out[3], 1.0f);
}

TEST(TextureCompleteness, BaseAboveMaxLevelIsIncompleteForMipmappedFilters) {
  std::mt19937 rng(51);
  Pair p = make_pair(TextureTarget::k2DArray, TexelFormat::kRgba8, 8, 8, 2, true, rng);
  p.tex.sampler.min_filter = Filter::kNearestMipmapLinear;
  p.tex.sampler.base_level = 2;
  p.tex.sampler.max_level = 1;
  EXPECT_TRUE(incomplete(p.tex, texture::es3_rules()));
  p.tex.sampler.min_filter = Filter::kNearest;
  EXPECT_FALSE(incomplete(p.tex, texture::es3_rules()));
}

// ---- rules that differ per API -------------------------------------------------------------

TEST(TextureRules, Es3HasNoHalfThresholdAndClampsTheBias) {
  std::mt19937 rng(52);
  Pair p = make_pair(TextureTarget::k2D, TexelFormat::kRgba8, 8, 8, 1, true, rng);
  p.tex.sampler.min_filter = Filter::kNearestMipmapLinear;
  p.tex.sampler.mag_filter = Filter::kLinear;
  EXPECT_EQ(texture::plan_sampling(p.tex, texture::es2_rules()).c, 0.5f);
  EXPECT_EQ(texture::plan_sampling(p.tex, texture::desktop_rules()).c, 0.5f);
  texture::SamplePlan p3 = texture::plan_sampling(p.tex, texture::es3_rules());
  EXPECT_EQ(p3.c, 0.0f);
  EXPECT_EQ(texture::biased_lod(p3, 1.0f, 100.0f), 1.0f + texture::kMaxTextureLodBias);
  EXPECT_EQ(texture::biased_lod(p3, 1.0f, -100.0f), 1.0f - texture::kMaxTextureLodBias);
  EXPECT_EQ(texture::biased_lod(p3, 1.0f, 0.75f), 1.75f);
  // ES 2.0 has no bias clamp (GLSL ES 1.00 §8.7: the bias is added).
  EXPECT_EQ(texture::biased_lod(texture::plan_sampling(p.tex, texture::es2_rules()), 1.0f, 100.0f), 101.0f);
}

TEST(TextureFetch, LevelsAreRelativeToLevelBaseAndOutOfRangeIsZero) {
  std::mt19937 rng(53);
  Pair p = make_pair(TextureTarget::k3D, TexelFormat::kRgba8ui, 8, 4, 4, true, rng);  // 8x4x4, 4x2x2, 2x1x1, 1x1x1
  p.tex.sampler.min_filter = p.tex.sampler.mag_filter = Filter::kNearest;
  p.tex.sampler.base_level = 1;
  texture::SamplePlan plan = texture::plan_sampling(p.tex, texture::es3_rules());
  ASSERT_FALSE(plan.incomplete);
  float out[4];
  texture::fetch_texel(plan, 3, 1, 1, 0, out);  // level 1, texel (3, 1, 1)
  EXPECT_EQ(std::memcmp(out, &p.tex.levels[1].texels[((1 * 2 + 1) * 4 + 3) * 4], 16), 0);
  texture::fetch_texel(plan, 1, 0, 0, 1, out);  // level 2
  EXPECT_EQ(std::memcmp(out, &p.tex.levels[2].texels[1 * 4], 16), 0);
  const float zero[4] = {0, 0, 0, 0};
  const std::array<int, 4> outside[] = {{4, 0, 0, 0}, {0, 2, 0, 0}, {0, 0, 2, 0}, {-1, 0, 0, 0}, {0, 0, 0, -1}, {0, 0, 0, 3}};
  for (auto [x, y, z, lod] : outside) {
    texture::fetch_texel(plan, x, y, z, lod, out);
    EXPECT_EQ(std::memcmp(out, zero, 16), 0) << x << "," << y << "," << z << " lod " << lod;
  }
  int size[3];
  texture::texture_size(p.tex, 1, size);  // level_base + 1 = level 2
  EXPECT_EQ(size[0], 2);
  EXPECT_EQ(size[1], 1);
  EXPECT_EQ(size[2], 1);
  Pair arr = make_pair(TextureTarget::k2DArray, TexelFormat::kRgba8, 8, 8, 5, false, rng);
  texture::texture_size(arr.tex, 2, size);
  EXPECT_EQ(size[0], 2);
  EXPECT_EQ(size[2], 5);  // layers do not shrink
  Pair cube = make_pair(TextureTarget::kCube, TexelFormat::kRgba8, 8, 8, 6, false, rng);
  texture::texture_size(cube.tex, 0, size);
  EXPECT_EQ(size[0], 8);
  EXPECT_EQ(size[1], 8);
  EXPECT_EQ(size[2], 0);  // ivec2: the face size
}

}  // namespace
}  // namespace fragcheck
