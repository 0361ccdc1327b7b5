// The scene side of texturing (docs/scene-format.md "Texture targets, formats and levels"):
// every sampler field parsed, every texel source prepared in glTexImage layout, patterns,
// generated mip chains per format and target, the errors naming their field, and the GL
// request built from the prepared texture.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "engines/evaluator_engine.h"
#include "engines/gl_engine.h"
#include "engines/phong_engine.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "scene/prepare_texture.h"
#include "texture/mipmap.h"
#include "ir/semantics.h"

namespace fragcheck {
namespace {

namespace fs = std::filesystem;
using scene::PreparedLevel;
using scene::PreparedScene;
using scene::PreparedTexture;
using texture::TexelFormat;
using texture::TextureTarget;

class Dir {
 public:
  Dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("fragcheck_tex_" + std::string(info->test_suite_name()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Dir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream((dir_ / name).string(), std::ios::binary) << text;
    return path(name);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  fs::path dir_;
};

/// An 8-bit image file, top row first as files store them; texel (x, y) has channel k =
/// f(x, y, k).
template <class F>
void write_u8(const std::string& path, int w, int h, int nch, F f) {
  std::vector<uint8_t> px(size_t(w) * h * nch);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < nch; ++k) px[(size_t(y) * w + x) * nch + k] = uint8_t(f(x, y, k));
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(w, h, nch, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the bytes as given, not un-premultiplied
  ASSERT_TRUE(out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
  out->close();
}
void write_solid(const std::string& path, int w, int h, uint8_t v) {
  write_u8(path, w, h, 4, [&](int, int, int k) { return k == 3 ? 255 : v; });
}

/// A float EXR (top row first).
void write_float(const std::string& path, int w, int h, int nch, const std::vector<float>& px) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path, OIIO::ImageSpec(w, h, nch, OIIO::TypeDesc::FLOAT)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  out->close();
}

const char* kVS2 = "attribute vec4 position;\nattribute vec2 texcoord;\nvarying vec2 v_uv;\n"
                   "void main() { v_uv = texcoord; gl_Position = position; }\n";
const char* kVS3 = "#version 300 es\nin vec4 position;\nin vec2 texcoord;\nout vec2 v_uv;\n"
                   "void main() { v_uv = texcoord; gl_Position = position; }\n";

/// A GLSL ES 3.00 fragment shader sampling `s` of `type` with `lookup` (an expression).
std::string fs3(const std::string& type, const std::string& lookup, const std::string& out_type = "vec4") {
  return "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler3D;\n"
         "precision highp sampler2DArray;\nprecision highp isampler2D;\nprecision highp usampler2D;\n"
         "precision highp sampler2DShadow;\nprecision highp samplerCubeShadow;\n"
         "uniform " + type + " s;\nin vec2 v_uv;\nout " + out_type + " o;\nvoid main() { o = " + lookup + "; }\n";
}
std::string fs_2d() { return fs3("sampler2D", "texture(s, v_uv)"); }

struct Prepared {
  bool loaded = false, prepared = false;
  scene::Scene scene;
  PreparedScene p;
  Diagnostics diags;
  std::string log() const { return format_diagnostics(diags); }
  const Diagnostic* first(Severity sev) const {
    for (const Diagnostic& d : diags)
      if (d.severity == sev) return &d;
    return nullptr;
  }
  const PreparedTexture& tex() const { return p.textures.at(0); }
};

/// A scene with one sampler "s" (`sampler` is its JSON object) and fragment shader `fs`.
Prepared prepare(const Dir& d, const std::string& sampler, const std::string& fs, const std::string& vs = kVS3,
                 const std::string& extra = "") {
  d.write("shader.vert", vs);
  d.write("shader.frag", fs);
  std::string path = d.write("scene.json", "{\n"
                                           "  \"width\": 4, \"height\": 4,\n"
                                           "  \"vertex_shader\": \"shader.vert\", \"fragment_shader\": \"shader.frag\",\n"
                                           "  \"geometry\": { \"type\": \"fullscreen_quad\" }," + extra + "\n"
                                           "  \"samplers\": {\n"
                                           "    \"s\": " + sampler + "\n"
                                           "  }\n}\n");
  Prepared r;
  EXPECT_NO_THROW(r.loaded = scene::load_scene(path, &r.scene, &r.diags));
  if (r.loaded) {
    EXPECT_NO_THROW(r.prepared = scene::prepare_scene(r.scene, &r.p, &r.diags));
  }
  return r;
}

/// The first error names `field` and says `text`, at `line` of the scene file (0: any).
void expect_error(const Prepared& r, const std::string& text, int line = 0) {
  const Diagnostic* e = r.first(Severity::kError);
  ASSERT_NE(e, nullptr) << "no error:\n" << r.log();
  EXPECT_NE(e->message.find(text), std::string::npos) << "wanted \"" << text << "\" in:\n" << r.log();
  EXPECT_NE(e->file.find("scene.json"), std::string::npos) << r.log();
  if (line) {
    EXPECT_EQ(e->line, line) << r.log();
  }
}

double comp(const PreparedTexture& t, const PreparedLevel& l, int x, int y, int z, int k) {
  const texture::TexelFormatInfo& fi = texture::format_info(t.format);
  return texture::load_component(t.format, &l.data[((size_t(z) * l.height + y) * l.width + x) * fi.bytes_per_texel()], k);
}

// ---- patterns -------------------------------------------------------------------------------

TEST(TexturePattern, CheckerRgba8FollowsTheDocumentedColours) {
  Dir d;
  Prepared r = prepare(d, R"({"pattern": {"kind": "checker", "width": 5, "height": 3}, "min_filter": "nearest"})", fs_2d());
  ASSERT_TRUE(r.prepared) << r.log();
  const PreparedTexture& t = r.tex();
  EXPECT_EQ(t.target, TextureTarget::k2D);
  EXPECT_EQ(t.format, TexelFormat::kRgba8);
  ASSERT_EQ(t.levels.size(), 1u);  // not mipmapped: level 0 only
  const PreparedLevel& l = t.levels[0];
  EXPECT_EQ(l.width, 5);
  EXPECT_EQ(l.height, 3);
  EXPECT_EQ(l.depth, 1);
  ASSERT_EQ(l.data.size(), 5u * 3 * 4);
  // level 0, slice 0: on = (255, 0, 0, 255), off = (0, 255, 255, 255)
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      bool on = (x + y) % 2 == 0;
      const uint8_t* p = &l.data[(size_t(y) * 5 + x) * 4];
      EXPECT_EQ(p[0], on ? 255 : 0);
      EXPECT_EQ(p[1], on ? 0 : 255);
      EXPECT_EQ(p[2], on ? 0 : 255);
      EXPECT_EQ(p[3], 255);
    }
  EXPECT_EQ(l.width, 5);
}

TEST(TexturePattern, CheckerLevelsAndSlicesHaveTheirOwnColours) {
  scene::TexturePattern p;
  p.kind = scene::TexturePattern::Kind::kChecker;
  p.width = 4096;
  p.height = 1;
  p.levels = 0;  // the whole chain: 13 levels
  auto l = scene::pattern_levels(p, TextureTarget::k2D, TexelFormat::kRgba8);
  ASSERT_EQ(l.size(), 13u);
  for (size_t i = 0; i < l.size(); ++i) {
    EXPECT_EQ(l[i].data[1], 19 * i) << i;  // texel (0, 0) is "on"
    if (l[i].width > 1) {
      EXPECT_EQ(l[i].data[5], 255 - 19 * i) << i;
    }
  }
  p.width = 2;
  p.height = 2;
  p.depth = 10;
  p.levels = 1;
  auto a = scene::pattern_levels(p, TextureTarget::k2DArray, TexelFormat::kRgba8);
  for (int z = 0; z < 10; ++z) {
    const uint8_t* t = &a[0].data[size_t(z) * 16];  // texel (0, 0) of layer z: on when z is even
    EXPECT_EQ(t[0], z % 2 == 0 ? 255 : 0) << z;
    EXPECT_EQ(t[2], z % 2 == 0 ? 36 * (z % 8) : 255 - 36 * (z % 8)) << z;
  }
}

TEST(TexturePattern, EveryKindIsDeterministicAndNoiseFollowsTheSeed) {
  for (const char* kind : {"checker", "gradient", "noise", "numbered"})
    for (TexelFormat f : {TexelFormat::kRgba8, TexelFormat::kRgba16f, TexelFormat::kRgba32ui, TexelFormat::kDepth32f}) {
      scene::TexturePattern p;
      p.kind = std::string(kind) == "checker"    ? scene::TexturePattern::Kind::kChecker
               : std::string(kind) == "gradient" ? scene::TexturePattern::Kind::kGradient
               : std::string(kind) == "noise"    ? scene::TexturePattern::Kind::kNoise
                                                 : scene::TexturePattern::Kind::kNumbered;
      p.width = 7;
      p.height = 4;
      p.depth = 3;
      p.levels = 0;
      auto a = scene::pattern_levels(p, TextureTarget::k2DArray, f);
      auto b = scene::pattern_levels(p, TextureTarget::k2DArray, f);
      ASSERT_EQ(a.size(), 3u) << kind;  // 7x4, 3x2, 1x1
      for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].data, b[i].data) << kind;
        EXPECT_EQ(a[i].depth, 3) << kind;  // array layers stay
        EXPECT_EQ(a[i].data.size(), size_t(a[i].width) * a[i].height * 3 * texture::format_info(f).bytes_per_texel());
      }
      if (p.kind == scene::TexturePattern::Kind::kNoise) {
        p.seed = 1;
        EXPECT_NE(scene::pattern_levels(p, TextureTarget::k2DArray, f)[0].data, a[0].data) << kind;
      }
    }
}

TEST(TexturePattern, FormatsGetTheirDocumentedRanges) {
  scene::TexturePattern p;
  p.kind = scene::TexturePattern::Kind::kChecker;
  p.width = p.height = 2;
  PreparedTexture t;
  auto check = [&](TexelFormat f, double on0, double off0) {
    t.format = f;
    auto l = scene::pattern_levels(p, TextureTarget::k2D, f);
    EXPECT_EQ(comp(t, l[0], 0, 0, 0, 0), on0) << texture::format_info(f).name;
    EXPECT_EQ(comp(t, l[0], 1, 0, 0, 0), off0) << texture::format_info(f).name;
  };
  check(TexelFormat::kRgba8, 255, 0);
  check(TexelFormat::kRgba8i, 127, -128);
  check(TexelFormat::kRgba8ui, 255, 0);
  check(TexelFormat::kRgba32i, 127 * 16777216.0 + 255, -2147483648.0);
  check(TexelFormat::kRgba32ui, 255 * 16777216.0 + 255, 0);
  check(TexelFormat::kRgba32f, 1.25, -0.25);
  check(TexelFormat::kRgba16f, 1.25, -0.25);
  check(TexelFormat::kDepth32f, 1.0, 0.0);
  check(TexelFormat::kLuminance8, 255, 0);
  // rgba16f values are binary16 values: G of an "on" texel at level 0 is code 0 -> -0.25, and
  // a gradient's steps are rounded to half precision.
  p.kind = scene::TexturePattern::Kind::kGradient;
  p.width = 7;
  t.format = TexelFormat::kRgba16f;
  auto l = scene::pattern_levels(p, TextureTarget::k2D, TexelFormat::kRgba16f);
  double v = comp(t, l[0], 3, 0, 0, 0);  // code 255 * 3 / 6 = 127
  EXPECT_EQ(v, double(ir::sem::half2f(ir::sem::f2half(float(127 / 255.0 * 1.5 - 0.25)))));
  EXPECT_NE(v, 127 / 255.0 * 1.5 - 0.25);
}

TEST(TexturePattern, NumberedEncodesCoordinates) {
  scene::TexturePattern p;
  p.kind = scene::TexturePattern::Kind::kNumbered;
  p.width = 300;
  p.height = 2;
  p.depth = 4;
  p.levels = 2;
  PreparedTexture t;
  t.format = TexelFormat::kRgba32i;
  auto l = scene::pattern_levels(p, TextureTarget::k3D, t.format);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[1].width, 150);
  EXPECT_EQ(l[1].depth, 2);  // 3D halves the depth
  EXPECT_EQ(l[1].height, 1);
  EXPECT_EQ(comp(t, l[1], 123, 0, 1, 0), -(123 + 1000000.0));
  EXPECT_EQ(comp(t, l[1], 123, 0, 1, 1), -(0 + 2000000.0));
  EXPECT_EQ(comp(t, l[1], 123, 0, 1, 2), -(1 + 3000000.0));
  EXPECT_EQ(comp(t, l[1], 123, 0, 1, 3), -(1 + 4000000.0));
  t.format = TexelFormat::kRgba8;
  l = scene::pattern_levels(p, TextureTarget::k3D, t.format);
  EXPECT_EQ(comp(t, l[0], 299, 1, 3, 0), 299 - 256);
  EXPECT_EQ(comp(t, l[0], 299, 1, 3, 2), 3);
  EXPECT_EQ(comp(t, l[1], 0, 0, 0, 3), 254);  // 255 - level
  t.format = TexelFormat::kRgba32f;
  l = scene::pattern_levels(p, TextureTarget::k3D, t.format);
  EXPECT_EQ(comp(t, l[0], 17, 1, 2, 0), 17.5);
  EXPECT_EQ(comp(t, l[0], 17, 1, 2, 1), 1.25);
  EXPECT_EQ(comp(t, l[0], 17, 1, 2, 2), 2.125);
}

// ---- targets, formats and sources -----------------------------------------------------------

TEST(TextureScene, CubePatternHasSixFacesPerLevelAndGeneratedMips) {
  Dir d;
  Prepared r = prepare(d, R"({"target": "cube", "pattern": {"kind": "checker", "width": 4, "height": 4},
                              "min_filter": "linear_mipmap_linear"})",
                       fs3("samplerCube", "texture(s, vec3(v_uv, 1.0))"));
  ASSERT_TRUE(r.prepared) << r.log();
  const PreparedTexture& t = r.tex();
  EXPECT_EQ(t.target, TextureTarget::kCube);
  ASSERT_EQ(t.levels.size(), 3u);  // 4, 2, 1 generated per face
  for (const PreparedLevel& l : t.levels) EXPECT_EQ(l.depth, 6);
  // Faces differ (the checker's colour pair carries the face); each face's 1x1 level is the
  // average of its own texels only.
  EXPECT_NE(comp(t, t.levels[0], 0, 0, 0, 2), comp(t, t.levels[0], 0, 0, 1, 2));
  for (int f = 0; f < 6; ++f) {
    double b_on = 36 * f, b_off = 255 - 36 * f;
    EXPECT_NEAR(comp(t, t.levels[2], 0, 0, f, 2), (b_on + b_off) / 2, 1.0) << f;
  }
}

TEST(TextureScene, FacesAndLayersFromFiles) {
  Dir d;
  std::string faces;
  for (int f = 0; f < 6; ++f) {
    write_solid(d.path("f" + std::to_string(f) + ".png"), 2, 2, uint8_t(10 * f));
    faces += std::string(f ? ", " : "") + "\"f" + std::to_string(f) + ".png\"";
  }
  Prepared r = prepare(d, "{\"target\": \"cube\", \"faces\": [" + faces + "], \"min_filter\": \"nearest\"}",
                       fs3("samplerCube", "texture(s, vec3(v_uv, 1.0))"));
  ASSERT_TRUE(r.prepared) << r.log();
  ASSERT_EQ(r.tex().levels.size(), 1u);
  ASSERT_EQ(r.tex().levels[0].depth, 6);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(comp(r.tex(), r.tex().levels[0], 1, 1, f, 0), 10 * f);

  Dir d2;
  write_u8(d2.path("a.png"), 3, 2, 1, [](int x, int y, int) { return 10 * x + y; });
  write_u8(d2.path("b.png"), 3, 2, 1, [](int x, int y, int) { return 100 + 10 * x + y; });
  Prepared a = prepare(d2, R"({"target": "2d_array", "format": "luminance", "layers": ["a.png", "b.png"],
                              "min_filter": "nearest"})",
                       fs3("sampler2DArray", "texture(s, vec3(v_uv, 1.0))"));
  ASSERT_TRUE(a.prepared) << a.log();
  const PreparedLevel& l = a.tex().levels[0];
  EXPECT_EQ(l.depth, 2);
  ASSERT_EQ(l.data.size(), 3u * 2 * 2);  // one byte a texel
  // Rows flip: the file's top row (y = 0) is t = 1, row 1 of the level.
  EXPECT_EQ(comp(a.tex(), l, 2, 1, 0, 0), 20);
  EXPECT_EQ(comp(a.tex(), l, 2, 0, 1, 0), 121);
}

TEST(TextureScene, ExplicitLevelsAreKeptAndNeverExtended) {
  Dir d;
  write_solid(d.path("l0.png"), 4, 4, 10);
  write_solid(d.path("l1.png"), 2, 2, 20);
  Prepared r = prepare(d, R"({"levels": ["l0.png", "l1.png"], "min_filter": "linear_mipmap_linear"})", fs_2d());
  ASSERT_TRUE(r.prepared) << r.log();
  ASSERT_EQ(r.tex().levels.size(), 2u);  // short chain: incomplete, not completed
  EXPECT_EQ(r.tex().levels[1].data[0], 20);
}

TEST(TextureScene, ExplicitCubeAnd3DLevels) {
  Dir d;
  for (int f = 0; f < 6; ++f) {
    write_solid(d.path("a" + std::to_string(f) + ".png"), 2, 2, uint8_t(f));
    write_solid(d.path("b" + std::to_string(f) + ".png"), 1, 1, uint8_t(50 + f));
  }
  auto faces = [](const char* p) {
    std::string s;
    for (int f = 0; f < 6; ++f) s += std::string(f ? ", " : "") + "\"" + p + std::to_string(f) + ".png\"";
    return "{\"faces\": [" + s + "]}";
  };
  Prepared r = prepare(d, "{\"target\": \"cube\", \"levels\": [" + faces("a") + ", " + faces("b") + "]}",
                       fs3("samplerCube", "texture(s, vec3(v_uv, 1.0))"));
  ASSERT_TRUE(r.prepared) << r.log();
  ASSERT_EQ(r.tex().levels.size(), 2u);
  EXPECT_EQ(comp(r.tex(), r.tex().levels[1], 0, 0, 4, 0), 54);

  Dir d3;
  for (const char* n : {"s0", "s1", "s2", "s3"}) write_solid(d3.path(std::string(n) + ".png"), 2, 2, 7);
  write_solid(d3.path("t0.png"), 1, 1, 1);
  write_solid(d3.path("t1.png"), 1, 1, 2);
  Prepared v = prepare(d3, R"({"target": "3d", "levels": [{"layers": ["s0.png", "s1.png", "s2.png", "s3.png"]},
                                                          {"layers": ["t0.png", "t1.png"]}]})",
                       fs3("sampler3D", "texture(s, vec3(v_uv, 0.5))"));
  ASSERT_TRUE(v.prepared) << v.log();
  EXPECT_EQ(v.tex().levels[1].depth, 2);
  // A 3D level 1 of 4 slices has 2, not 3 or 4.
  Dir d4;
  for (const char* n : {"s0", "s1", "s2", "s3"}) write_solid(d4.path(std::string(n) + ".png"), 2, 2, 7);
  write_solid(d4.path("t0.png"), 1, 1, 1);
  Prepared w = prepare(d4, R"({"target": "3d", "levels": [{"layers": ["s0.png", "s1.png", "s2.png", "s3.png"]},
                                                          {"layers": ["t0.png"]}]})",
                       fs3("sampler3D", "texture(s, vec3(v_uv, 0.5))"));
  EXPECT_FALSE(w.prepared);
  expect_error(w, "samplers.s.levels[1]: level 1 is 1x1x1; level 1 of a 2x2 texture must be 1x1x2");
}

TEST(TextureScene, MultiLevelImageFileGivesItsLevels) {
  Dir d;
  // A MIP-mapped texture file (maketx's TIFF): OpenImageIO miplevels. A constant image
  // keeps its value through maketx's filter.
  {
    OIIO::ImageBuf src(OIIO::ImageSpec(4, 2, 4, OIIO::TypeDesc::UINT8));
    const float c[4] = {0.2f, 0.4f, 0.6f, 1.0f};
    ASSERT_TRUE(OIIO::ImageBufAlgo::fill(src, c));
    OIIO::ImageSpec config;
    config.attribute("maketx:filtername", "box");
    ASSERT_TRUE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, src, d.path("mip.tx"), config))
        << OIIO::geterror();
  }
  for (const char* filter : {"nearest", "linear_mipmap_nearest"}) {
    Prepared r = prepare(d, std::string("{\"image\": \"mip.tx\", \"min_filter\": \"") + filter + "\"}", fs_2d());
    ASSERT_TRUE(r.prepared) << r.log();
    ASSERT_EQ(r.tex().levels.size(), 3u) << filter;
    EXPECT_EQ(r.tex().levels[1].width, 2);
    EXPECT_EQ(r.tex().levels[2].height, 1);
    EXPECT_EQ(r.tex().levels[2].data, (std::vector<uint8_t>{51, 102, 153, 255}));
  }
  // A multi-page TIFF: its subimages are the levels.
  std::string tif = d.path("pages.tif");
  {
    auto out = OIIO::ImageOutput::create(tif);
    ASSERT_TRUE(out && out->supports("multiimage"));
    OIIO::ImageSpec specs[3] = {OIIO::ImageSpec(4, 2, 4, OIIO::TypeDesc::UINT8), OIIO::ImageSpec(2, 1, 4, OIIO::TypeDesc::UINT8),
                                OIIO::ImageSpec(1, 1, 4, OIIO::TypeDesc::UINT8)};
    ASSERT_TRUE(out->open(tif, 3, specs));
    for (int l = 0; l < 3; ++l) {
      if (l) {
        ASSERT_TRUE(out->open(tif, specs[l], OIIO::ImageOutput::AppendSubimage));
      }
      std::vector<uint8_t> px(size_t(specs[l].width) * specs[l].height * 4, uint8_t(40 * (l + 1)));
      ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    }
    out->close();
  }
  // Mipmapped or not, the file's levels are the scene's (base_level may select them).
  for (const char* file : {"pages.tif"})
    for (const char* filter : {"nearest", "linear_mipmap_nearest"}) {
      Prepared r = prepare(d, std::string("{\"image\": \"") + file + "\", \"min_filter\": \"" + filter + "\"}", fs_2d());
      ASSERT_TRUE(r.prepared) << r.log();
      ASSERT_EQ(r.tex().levels.size(), 3u) << file << " " << filter;
      EXPECT_EQ(r.tex().levels[1].width, 2);
      EXPECT_EQ(r.tex().levels[1].data[0], 80) << file;
      EXPECT_EQ(r.tex().levels[2].data[0], 120) << file;
    }
}

TEST(TextureScene, FloatAndIntegerImages) {
  Dir d;
  // 1/3 is no binary16 value: rgba16f holds the nearest one; rgba32f the float itself.
  write_float(d.path("f.exr"), 1, 1, 4, {1.0f / 3.0f, -2.5f, 70000.0f, 1.0f});
  Prepared h = prepare(d, R"({"image": "f.exr", "format": "rgba16f", "min_filter": "nearest"})", fs_2d());
  ASSERT_TRUE(h.prepared) << h.log();
  EXPECT_EQ(comp(h.tex(), h.tex().levels[0], 0, 0, 0, 0), double(ir::sem::half2f(ir::sem::f2half(1.0f / 3.0f))));
  EXPECT_EQ(comp(h.tex(), h.tex().levels[0], 0, 0, 0, 1), -2.5);
  EXPECT_TRUE(std::isinf(comp(h.tex(), h.tex().levels[0], 0, 0, 0, 2)));  // beyond 65504
  Prepared f = prepare(d, R"({"image": "f.exr", "format": "rgba32f", "min_filter": "nearest"})", fs_2d());
  ASSERT_TRUE(f.prepared) << f.log();
  EXPECT_EQ(comp(f.tex(), f.tex().levels[0], 0, 0, 0, 0), double(1.0f / 3.0f));
  // An 8-bit file as rgba8ui keeps its integers, unnormalized; as float, k/255.
  write_u8(d.path("i.png"), 1, 1, 3, [](int, int, int k) { return 200 + k; });
  Prepared u = prepare(d, R"({"image": "i.png", "format": "rgba8ui", "min_filter": "nearest"})",
                       fs3("usampler2D", "texture(s, v_uv)", "uvec4"));
  ASSERT_TRUE(u.prepared) << u.log();
  EXPECT_EQ(comp(u.tex(), u.tex().levels[0], 0, 0, 0, 2), 202);
  EXPECT_EQ(comp(u.tex(), u.tex().levels[0], 0, 0, 0, 3), 1);  // absent alpha of an integer format: 1
  Prepared g = prepare(d, R"({"image": "i.png", "format": "rgba32f", "min_filter": "nearest"})", fs_2d());
  ASSERT_TRUE(g.prepared) << g.log();
  EXPECT_EQ(comp(g.tex(), g.tex().levels[0], 0, 0, 0, 0), double(200.0f / 255.0f));
  // rgba8i holds -128..127: a PNG's 200 does not fit.
  Prepared bad = prepare(d, R"({"image": "i.png", "format": "rgba8i", "min_filter": "nearest"})",
                         fs3("isampler2D", "texture(s, v_uv)", "ivec4"));
  EXPECT_FALSE(bad.prepared);
  expect_error(bad, "samplers.s.image: image '" + d.path("i.png") + "' has the value 200 at (0, 0), outside rgba8i's range");
  // An integer format from a float file is refused.
  Prepared fl = prepare(d, R"({"image": "f.exr", "format": "rgba32ui", "min_filter": "nearest"})",
                        fs3("usampler2D", "texture(s, v_uv)", "uvec4"));
  EXPECT_FALSE(fl.prepared);
  expect_error(fl, "needs an integer image");
}

TEST(TextureScene, ChannelsMapToFormats) {
  Dir d;
  write_u8(d.path("ga.png"), 1, 1, 2, [](int, int, int k) { return k ? 77 : 33; });
  Prepared la = prepare(d, R"({"image": "ga.png", "format": "luminance_alpha", "min_filter": "nearest"})", fs_2d());
  ASSERT_TRUE(la.prepared) << la.log();
  EXPECT_EQ(la.tex().levels[0].data, (std::vector<uint8_t>{33, 77}));
  Prepared a = prepare(d, R"({"image": "ga.png", "format": "alpha", "min_filter": "nearest"})", fs_2d());
  ASSERT_TRUE(a.prepared) << a.log();
  EXPECT_EQ(a.tex().levels[0].data, (std::vector<uint8_t>{77}));
  Prepared rgb = prepare(d, R"({"image": "ga.png", "format": "rgb8", "min_filter": "nearest"})", fs_2d());
  ASSERT_TRUE(rgb.prepared) << rgb.log();
  EXPECT_EQ(rgb.tex().levels[0].data, (std::vector<uint8_t>{33, 33, 33}));
  Prepared rgba = prepare(d, R"({"image": "ga.png", "min_filter": "nearest"})", fs_2d());
  ASSERT_TRUE(rgba.prepared) << rgba.log();
  EXPECT_EQ(rgba.tex().levels[0].data, (std::vector<uint8_t>{33, 33, 33, 77}));
}

TEST(TextureScene, SamplerStateFields) {
  Dir d;
  Prepared r = prepare(d, R"({"target": "3d", "pattern": {"kind": "gradient", "depth": 4},
                              "min_filter": "nearest_mipmap_nearest", "mag_filter": "nearest",
                              "wrap_s": "clamp_to_edge", "wrap_t": "mirrored_repeat", "wrap_r": "GL_CLAMP_TO_EDGE",
                              "min_lod": 0.5, "max_lod": 3, "base_level": 1, "max_level": 2})",
                       fs3("sampler3D", "texture(s, vec3(v_uv, 0.5))"));
  ASSERT_TRUE(r.prepared) << r.log();
  const texture::SamplerState& s = r.tex().state;
  EXPECT_EQ(s.wrap_r, texture::Wrap::kClampToEdge);
  EXPECT_EQ(s.wrap_t, texture::Wrap::kMirroredRepeat);
  EXPECT_EQ(s.min_lod, 0.5f);
  EXPECT_EQ(s.max_level, 2);
  EXPECT_FALSE(s.compare);
  ASSERT_EQ(r.tex().levels.size(), 4u);  // 8x8x4 -> 4x4x2 -> 2x2x1 -> 1x1x1
  EXPECT_EQ(r.tex().levels[2].depth, 1);
  EXPECT_EQ(r.tex().levels[3].width, 1);

  const char* kFuncs[] = {"lequal", "gequal", "less", "greater", "equal", "notequal", "always", "never"};
  for (int i = 0; i < 8; ++i) {
    Prepared c = prepare(d, std::string(R"({"format": "depth32f", "pattern": {"kind": "gradient"}, "min_filter": "nearest", "compare": ")") +
                                kFuncs[i] + "\"}",
                         fs3("sampler2DShadow", "texture(s, vec3(v_uv, 0.5))", "float"));
    ASSERT_TRUE(c.prepared) << c.log();
    EXPECT_TRUE(c.tex().state.compare);
    EXPECT_EQ(int(c.tex().state.compare_func), i) << kFuncs[i];  // texture::CompareFunc's order
  }
}

// ---- errors ---------------------------------------------------------------------------------

TEST(TextureSceneErrors, EachNamesItsField) {
  Dir d;
  write_solid(d.path("a.png"), 4, 4, 1);
  write_solid(d.path("b.png"), 4, 2, 1);
  write_solid(d.path("c.png"), 2, 2, 1);
  write_solid(d.path("d.png"), 1, 1, 1);
  std::string cube = fs3("samplerCube", "texture(s, vec3(v_uv, 1.0))");
  struct Case {
    std::string sampler, fs, text;
  } cases[] = {
      {R"({"target": "1d", "image": "a.png"})", fs_2d(), "samplers.s.target: unknown texture target \"1d\""},
      {R"({"format": "rgb565", "image": "a.png"})", fs_2d(), "samplers.s.format: unknown texel format \"rgb565\""},
      {R"({"image": "a.png", "wrap_r": "clamp"})", fs_2d(), "samplers.s.wrap_r: unknown wrap mode \"clamp\""},
      {R"({"image": "a.png", "format": "depth32f", "compare": "lessequal"})", fs_2d(),
       "samplers.s.compare: unknown compare function \"lessequal\""},
      {R"({"image": "a.png", "compare": "less"})", fs_2d(), "samplers.s.compare: depth comparison needs \"format\": \"depth32f\""},
      {R"({"image": "a.png", "pattern": {"kind": "noise"}})", fs_2d(), "samplers.s.pattern: gives both 'image' and 'pattern'"},
      {R"({"pattern": {"kind": "plaid"}})", fs_2d(), "samplers.s.pattern.kind: unknown pattern kind \"plaid\""},
      {R"({"pattern": {"kind": "noise", "width": 5000}})", fs_2d(), "samplers.s.pattern.width: must be an integer in 1..4096"},
      {R"({"target": "3d", "pattern": {"kind": "noise", "depth": 257}})", fs3("sampler3D", "texture(s, vec3(v_uv, 0.5))"),
       "samplers.s.pattern.depth: must be an integer in 1..256"},
      {R"({"pattern": {"kind": "noise", "depth": 2}})", fs_2d(), "samplers.s.pattern.depth: must be an integer in 1..1"},
      {R"({"target": "cube", "pattern": {"kind": "noise", "width": 4, "height": 2}})", cube, "cube faces must be square"},
      {R"({"pattern": {"kind": "noise", "width": 4, "height": 4, "levels": 4}})", fs_2d(),
       "samplers.s.pattern.levels: a 4x4 chain has 3 levels, not 4"},
      {R"({"pattern": {"kind": "noise", "colour": 1}})", fs_2d(), "unknown pattern field 'colour'"},
      {R"({"image": "nowhere.png"})", fs_2d(), "samplers.s.image: cannot read image"},
      {R"({"target": "cube", "image": "a.png"})", cube, "samplers.s.image: a cube texture takes 'faces'"},
      {R"({"faces": ["a.png"]})", fs_2d(), "samplers.s.faces: 'faces' is for \"target\": \"cube\""},
      {R"({"target": "cube", "faces": ["a.png", "a.png"]})", cube, "samplers.s.faces: 'faces' must be a list of 6 file names"},
      {R"({"target": "cube", "faces": ["a.png", "a.png", "b.png", "a.png", "a.png", "a.png"]})", cube,
       "samplers.s.faces: face 2 (+Y) '"},
      {R"({"target": "cube", "faces": ["a.png", "a.png", "a.png", "a.png", "a.png", "c.png"]})", cube,
       "is 2x2, not 4x4 as the first"},
      {R"({"target": "2d_array", "layers": []})", fs3("sampler2DArray", "texture(s, vec3(v_uv, 0.0))"),
       "samplers.s.layers: 'layers' must be a list of 1 to 256 file names"},
      {R"({"levels": ["a.png", "d.png"]})", fs_2d(), "samplers.s.levels[1]: level 1 is 1x1; level 1 of a 4x4 texture must be 2x2"},
      {R"({"levels": ["c.png", "d.png", "d.png"]})", fs_2d(), "samplers.s.levels[2]: a 2x2 texture has 2 levels"},
      {R"({"levels": [{"faces": []}]})", fs_2d(), "samplers.s.levels[0]: a 2d level is a file name"},
      {R"({"target": "cube", "levels": ["a.png"]})", cube, "samplers.s.levels[0]: a cube level is an object {\"faces\""},
      {R"({"target": "cube", "image": "a.png"})", fs_2d(), "samplers.s.image: a cube texture takes"},
      {R"({"target": "cube", "pattern": {"kind": "noise"}})", fs_2d(),
       "samplers.s.target: 's' is a sampler2D, which samples a \"target\": \"2d\" texture, not cube"},
      {R"({"pattern": {"kind": "noise"}, "format": "rgba8i"})", fs_2d(), "samplers.s.format: 's' is a sampler2D, which reads a float"},
      {R"({"pattern": {"kind": "noise"}})", fs3("isampler2D", "texture(s, v_uv)", "ivec4"),
       "samplers.s.format: 's' is an isampler2D, which reads a signed integer format, not rgba8"},
      {R"({"pattern": {"kind": "noise"}, "format": "rgba8i"})", fs3("usampler2D", "texture(s, v_uv)", "uvec4"),
       "which reads an unsigned integer format, not rgba8i"},
      {R"({"pattern": {"kind": "noise"}, "compare": "less"})", fs3("sampler2DShadow", "texture(s, vec3(v_uv, 0.5))", "float"),
       "samplers.s.compare: depth comparison needs"},
      {R"({"pattern": {"kind": "noise"}})", fs3("sampler2DShadow", "texture(s, vec3(v_uv, 0.5))", "float"),
       "samplers.s.format: 's' is a sampler2DShadow, which compares depths"},
      {R"({"pattern": {"kind": "noise"}, "format": "depth32f"})", fs3("sampler2DShadow", "texture(s, vec3(v_uv, 0.5))", "float"),
       "samplers.s.compare: 's' is a sampler2DShadow and needs \"compare\""},
      {R"({"pattern": {"kind": "noise"}, "format": "depth32f", "compare": "less"})", fs_2d(),
       "samplers.s.compare: 's' is a sampler2D, not a shadow sampler"},
      {R"({"pattern": {"kind": "noise"}, "format": "rgba8ui"})", fs3("usampler2D", "texture(s, v_uv)", "uvec4"),
       "samplers.s.min_filter: the mipmapped min filter needs levels, and rgba8ui levels cannot be generated"},
  };
  for (const Case& c : cases) {
    Prepared r = prepare(d, c.sampler, c.fs);
    EXPECT_FALSE(r.prepared) << c.sampler;
    expect_error(r, c.text);
  }
  // Integer textures with their own levels need no generation.
  Prepared ok = prepare(d, R"({"pattern": {"kind": "noise", "levels": "all"}, "format": "rgba8ui"})",
                        fs3("usampler2D", "texture(s, v_uv)", "uvec4"));
  EXPECT_TRUE(ok.prepared) << ok.log();
  EXPECT_EQ(ok.tex().levels.size(), 4u);
}

TEST(TextureSceneErrors, WrongJsonTypesAreErrorsNotExceptions) {
  // Every new field with a value of the wrong JSON type: an error naming the field.
  Dir d;
  struct Case {
    const char* sampler;
    const char* text;
  } cases[] = {
      {R"({"target": 3, "pattern": {"kind": "noise"}})", "samplers.s.target: unknown texture target 3"},
      {R"({"format": null, "pattern": {"kind": "noise"}})", "samplers.s.format: unknown texel format null"},
      {R"({"image": 7})", "samplers.s.image: 'image' must be a file name"},
      {R"({"target": "cube", "faces": "px.png"})", "samplers.s.faces: 'faces' must be a list of 6"},
      {R"({"target": "3d", "layers": [1, 2]})", "samplers.s.layers: 'layers' must be a list of 1 to 256"},
      {R"({"levels": "a.png"})", "samplers.s.levels: 'levels' must be a list of 1 to 13 levels"},
      {R"({"levels": []})", "samplers.s.levels: 'levels' must be a list of 1 to 13 levels"},
      {R"({"target": "cube", "levels": [{"faces": ["a.png"]}]})", "samplers.s.levels[0].faces: 'faces' must be a list of 6"},
      {R"({"target": "2d_array", "levels": [{"layers": ["a.png"], "extra": 1}]})",
       "samplers.s.levels[0]: a 2d_array level is an object {\"layers\""},
      {R"({"pattern": "checker"})", "samplers.s.pattern: 'pattern' must be an object with a \"kind\""},
      {R"({"pattern": {"kind": 1}})", "samplers.s.pattern: 'pattern' must be an object with a \"kind\""},
      {R"({"pattern": {"kind": "noise", "seed": -1}})", "samplers.s.pattern.seed: must be an integer in 0..4294967295"},
      {R"({"pattern": {"kind": "noise", "width": 2.5}})", "samplers.s.pattern.width: must be an integer"},
      {R"({"pattern": {"kind": "noise", "levels": "most"}})", "samplers.s.pattern.levels: must be an integer in 1..13"},
      {R"({"pattern": {"kind": "noise"}, "compare": 1})", "samplers.s.compare: unknown compare function 1"},
      {R"({"pattern": {"kind": "noise"}, "wrap_r": ["repeat"]})", "samplers.s.wrap_r: unknown wrap mode"},
      {R"({"pattern": {"kind": "noise"}, "base_level": 1.5})", "samplers.s.base_level: base_level must be an integer"},
      {R"({"pattern": {"kind": "noise"}, "min_lod": "low"})", "samplers.s.min_lod: min_lod must be a number"},
      {R"({"target": "3d", "pattern": {"kind": "noise", "width": 4096, "height": 4096, "depth": 2}})",
       "samplers.s.pattern: a 4096x4096x2 texture has more than 16777216 texels"},
  };
  for (const Case& c : cases) {
    Prepared r = prepare(d, c.sampler, fs_2d());
    EXPECT_FALSE(r.loaded) << c.sampler;
    expect_error(r, c.text);
  }
}

TEST(TextureSceneErrors, UnknownSamplerFieldWarns) {
  Dir d;
  Prepared r = prepare(d, "{ \"pattern\": {\"kind\": \"noise\"},\n      \"min_filer\": \"nearest\" }", fs_2d());
  ASSERT_TRUE(r.prepared) << r.log();
  const Diagnostic* w = r.first(Severity::kWarning);
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->line, 7);
  EXPECT_NE(w->message.find("samplers.s.min_filer: unknown sampler field; ignored"), std::string::npos) << r.log();
  EXPECT_EQ(r.tex().state.min_filter, texture::Filter::kNearestMipmapLinear);  // the default stays
}

TEST(TextureSceneErrors, LinesPointAtTheField) {
  Dir d;
  Prepared r = prepare(d, "{ \"pattern\": {\"kind\": \"noise\"},\n      \"wrap_r\": \"clamp\" }", fs_2d());
  EXPECT_FALSE(r.loaded);
  expect_error(r, "samplers.s.wrap_r", 7);
  Prepared t = prepare(d, "{ \"pattern\": {\"kind\": \"noise\"},\n\n      \"target\": \"cube\" }", fs_2d());
  EXPECT_FALSE(t.prepared);
  expect_error(t, "samplers.s.target", 8);
}

TEST(TextureSceneErrors, FileErrorsPointAtTheFilesLine) {
  Dir d;
  write_solid(d.path("a.png"), 4, 4, 1);
  write_solid(d.path("b.png"), 1, 1, 1);
  Prepared r = prepare(d, "{ \"levels\": [\n        \"a.png\",\n        \"b.png\"] }", fs_2d());
  EXPECT_FALSE(r.prepared);
  expect_error(r, "samplers.s.levels[1]: level 1 is 1x1", 8);
  Prepared m = prepare(d, "{ \"target\": \"cube\", \"faces\": [\"a.png\", \"a.png\",\n \"a.png\", \"a.png\",\n"
                          " \"a.png\", \"missing.png\"] }",
                       fs3("samplerCube", "texture(s, vec3(v_uv, 1.0))"));
  EXPECT_FALSE(m.prepared);
  expect_error(m, "samplers.s.faces: cannot read image", 8);
}

TEST(TextureSceneErrors, UnboundSamplerKeepsItsWarning) {
  Dir d;
  d.write("shader.vert", kVS3);
  d.write("shader.frag", fs3("samplerCube", "texture(s, vec3(v_uv, 1.0))"));
  std::string path = d.write("scene.json", "{ \"width\": 4, \"height\": 4, \"vertex_shader\": \"shader.vert\","
                                           " \"fragment_shader\": \"shader.frag\", \"geometry\": {\"type\": \"fullscreen_quad\"} }");
  scene::Scene scene;
  Diagnostics diags;
  ASSERT_TRUE(scene::load_scene(path, &scene, &diags));
  PreparedScene p;
  ASSERT_TRUE(scene::prepare_scene(scene, &p, &diags)) << format_diagnostics(diags);
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags[0].severity, Severity::kWarning);
  EXPECT_NE(diags[0].message.find("sampler 's' has no texture bound; it samples (0, 0, 0, 1)"), std::string::npos);
}

// ---- mip generation per format and target -------------------------------------------------

TEST(TextureMipmaps, Rgba8MatchesTheMeasuredRule) {
  // The generic generator gives the old RGBA8 one's bytes (the Mesa-measured arithmetic).
  std::vector<uint8_t> l0(5 * 3 * 4);
  for (size_t i = 0; i < l0.size(); ++i) l0[i] = uint8_t(i * 37 % 251);
  auto generic = texture::generate_mipmaps(TexelFormat::kRgba8, TextureTarget::k2D, {5, 3, 1, l0});
  ASSERT_EQ(generic.size(), 2u);  // 2x1, 1x1
  EXPECT_EQ(generic[0].width, 2);
  EXPECT_EQ(generic[0].height, 1);
  // 5 -> 2: texel 0 reads texels 0/1 with a = 0.75; 3 -> 1 reads rows 0/1... (u = 1.5 - 0.5 = 1): row 1 only.
  auto at = [&](int x, int y, int k) { return float(l0[(size_t(y) * 5 + x) * 4 + k]) / 255.0f; };
  for (int k = 0; k < 4; ++k) {
    float top = at(0, 1, k) + 0.75f * (at(1, 1, k) - at(0, 1, k));
    float bottom = at(0, 2, k) + 0.75f * (at(1, 2, k) - at(0, 2, k));
    float v = top + 0.0f * (bottom - top);
    EXPECT_EQ(generic[0].data[size_t(k)], uint8_t(std::nearbyint(v * 255.0f))) << k;
  }
}

TEST(TextureMipmaps, EveryFilterableFormatAndTarget) {
  // A 2x2 box of known values per format: level 1 is the average, stored at the format's
  // precision.
  struct Case {
    TexelFormat f;
    double a, b;      // the two values of a 2x2 checker per component
    double average;   // what level 1 stores
  } cases[] = {
      {TexelFormat::kRgba8, 0, 255, 128},          // 0.5 * 255 = 127.5 -> even: 128
      {TexelFormat::kRgb8, 10, 21, 16},            // 15.5 -> 16
      {TexelFormat::kLuminance8, 1, 2, 2},         // 1.5 -> 2
      {TexelFormat::kLuminanceAlpha8, 3, 4, 4},    // 3.5 -> 4
      {TexelFormat::kAlpha8, 100, 200, 150},
      {TexelFormat::kRgba32f, 0.1, 0.7, double(0.1f + 0.5f * (0.7f - 0.1f))},
      {TexelFormat::kRgba16f, 0.25, 0.5, 0.375},
      {TexelFormat::kDepth32f, 0.25, 0.75, 0.5},
  };
  for (const Case& c : cases) {
    const texture::TexelFormatInfo& fi = texture::format_info(c.f);
    texture::MipLevel l0{2, 2, 1, std::vector<uint8_t>(size_t(4 * fi.bytes_per_texel()))};
    for (int t = 0; t < 4; ++t)
      for (int k = 0; k < fi.components; ++k)
        texture::store_component(c.f, &l0.data[size_t(t * fi.bytes_per_texel())], k, (t == 0 || t == 3) ? c.a : c.b);
    auto mips = texture::generate_mipmaps(c.f, TextureTarget::k2D, l0);
    ASSERT_EQ(mips.size(), 1u) << fi.name;
    ASSERT_EQ(mips[0].data.size(), size_t(fi.bytes_per_texel())) << fi.name;
    for (int k = 0; k < fi.components; ++k)
      EXPECT_EQ(texture::load_component(c.f, mips[0].data.data(), k), c.average) << fi.name << " " << k;
  }
  // Integer formats are not generated.
  for (TexelFormat f : {TexelFormat::kRgba8i, TexelFormat::kRgba8ui, TexelFormat::kRgba32i, TexelFormat::kRgba32ui}) {
    EXPECT_FALSE(texture::can_generate_mipmaps(f));
    EXPECT_TRUE(texture::generate_mipmaps(f, TextureTarget::k2D, {2, 2, 1, std::vector<uint8_t>(64)}).empty());
  }
}

TEST(TextureMipmaps, HalfFloatLevelsRoundTowardZeroAsMesasBlit) {
  // 1 + 1.5 * 2^-10 lies halfway between two binary16 values: nearest-even would give
  // 1 + 2^-9; the blit's store (measured on softpipe) gives 1 + 2^-10, toward zero, for both
  // signs.
  const double a = 1 + std::ldexp(1.0, -10), b = 1 + std::ldexp(1.0, -9);
  texture::MipLevel l0{2, 1, 1, std::vector<uint8_t>(2 * 8)};
  for (int k = 0; k < 4; ++k) {
    double sign = k % 2 ? -1 : 1;
    texture::store_component(TexelFormat::kRgba16f, &l0.data[0], k, sign * a);
    texture::store_component(TexelFormat::kRgba16f, &l0.data[8], k, sign * b);
  }
  auto m = texture::generate_mipmaps(TexelFormat::kRgba16f, TextureTarget::k2D, l0);
  ASSERT_EQ(m.size(), 1u);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(texture::load_component(TexelFormat::kRgba16f, m[0].data.data(), k), (k % 2 ? -1 : 1) * a) << k;
}

TEST(TextureMipmaps, SrgbFiltersInLinearSpace) {
  // sRGB 0 and 255 average to linear 0.5, which encodes to 188 (not 128).
  texture::MipLevel l0{2, 1, 1, {0, 0, 0, 0, 255, 255, 255, 255}};
  auto m = texture::generate_mipmaps(TexelFormat::kSrgb8Alpha8, TextureTarget::k2D, l0);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].data, (std::vector<uint8_t>{188, 188, 188, 128}));
}

TEST(TextureMipmaps, LayersStayApartAnd3DHalvesDepth) {
  // Two layers/slices of 2x2: layer 0 all 0, layer 1 all 200.
  texture::MipLevel l0{2, 2, 2, std::vector<uint8_t>(2 * 2 * 2, 0)};
  std::fill(l0.data.begin() + 4, l0.data.end(), 200);
  auto array = texture::generate_mipmaps(TexelFormat::kLuminance8, TextureTarget::k2DArray, l0);
  ASSERT_EQ(array.size(), 1u);
  EXPECT_EQ(array[0].depth, 2);
  EXPECT_EQ(array[0].data, (std::vector<uint8_t>{0, 200}));
  auto cube_like = texture::generate_mipmaps(TexelFormat::kLuminance8, TextureTarget::kCube, l0);
  EXPECT_EQ(cube_like[0].data, (std::vector<uint8_t>{0, 200}));
  auto vol = texture::generate_mipmaps(TexelFormat::kLuminance8, TextureTarget::k3D, l0);
  ASSERT_EQ(vol.size(), 1u);
  EXPECT_EQ(vol[0].depth, 1);
  EXPECT_EQ(vol[0].data, (std::vector<uint8_t>{100}));  // the two slices blended
  // 3D with depth larger than the sides: the chain continues until depth 1 too.
  texture::MipLevel deep{1, 1, 4, {0, 0, 0, 0}};
  auto d = texture::generate_mipmaps(TexelFormat::kLuminance8, TextureTarget::k3D, deep);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1].width, 1);
  EXPECT_EQ(d[1].depth, 1);
}

// ---- the GL request -------------------------------------------------------------------------

TEST(TextureGlRequest, MapsTargetFormatLevelsAndState) {
  struct Case {
    const char* sampler;
    std::string fs;
    uint32_t target, internal_format, format, type;
  } cases[] = {
      {R"({"pattern": {"kind": "noise"}})", fs_2d(), 0x0DE1, 0x8058, 0x1908, 0x1401},
      {R"({"pattern": {"kind": "noise"}, "format": "rgb8"})", fs_2d(), 0x0DE1, 0x8051, 0x1907, 0x1401},
      {R"({"pattern": {"kind": "noise"}, "format": "luminance"})", fs_2d(), 0x0DE1, 0x1909, 0x1909, 0x1401},
      {R"({"pattern": {"kind": "noise"}, "format": "luminance_alpha"})", fs_2d(), 0x0DE1, 0x190A, 0x190A, 0x1401},
      {R"({"pattern": {"kind": "noise"}, "format": "alpha"})", fs_2d(), 0x0DE1, 0x1906, 0x1906, 0x1401},
      {R"({"pattern": {"kind": "noise"}, "format": "srgb8_alpha8"})", fs_2d(), 0x0DE1, 0x8C43, 0x1908, 0x1401},
      {R"({"pattern": {"kind": "noise"}, "format": "rgba16f"})", fs_2d(), 0x0DE1, 0x881A, 0x1908, 0x140B},
      {R"({"pattern": {"kind": "noise"}, "format": "rgba32f"})", fs_2d(), 0x0DE1, 0x8814, 0x1908, 0x1406},
      {R"({"pattern": {"kind": "noise", "levels": 1}, "format": "rgba8i"})", fs3("isampler2D", "texture(s, v_uv)", "ivec4"),
       0x0DE1, 0x8D8E, 0x8D99, 0x1400},
      {R"({"pattern": {"kind": "noise", "levels": 1}, "format": "rgba8ui"})", fs3("usampler2D", "texture(s, v_uv)", "uvec4"),
       0x0DE1, 0x8D7C, 0x8D99, 0x1401},
      {R"({"pattern": {"kind": "noise", "levels": 1}, "format": "rgba32i"})", fs3("isampler2D", "texture(s, v_uv)", "ivec4"),
       0x0DE1, 0x8D82, 0x8D99, 0x1404},
      {R"({"pattern": {"kind": "noise", "levels": 1}, "format": "rgba32ui"})", fs3("usampler2D", "texture(s, v_uv)", "uvec4"),
       0x0DE1, 0x8D70, 0x8D99, 0x1405},
      {R"({"pattern": {"kind": "noise"}, "format": "depth32f", "compare": "gequal"})",
       fs3("sampler2DShadow", "texture(s, vec3(v_uv, 0.5))", "float"), 0x0DE1, 0x8CAC, 0x1902, 0x1406},
      {R"({"target": "cube", "pattern": {"kind": "noise"}})", fs3("samplerCube", "texture(s, vec3(v_uv, 1.0))"), 0x8513,
       0x8058, 0x1908, 0x1401},
      {R"({"target": "3d", "pattern": {"kind": "noise", "depth": 2}})", fs3("sampler3D", "texture(s, vec3(v_uv, 0.5))"),
       0x806F, 0x8058, 0x1908, 0x1401},
      {R"({"target": "2d_array", "pattern": {"kind": "noise", "depth": 3}})",
       fs3("sampler2DArray", "texture(s, vec3(v_uv, 1.0))"), 0x8C1A, 0x8058, 0x1908, 0x1401},
  };
  for (const Case& c : cases) {
    Dir d;
    Prepared r = prepare(d, c.sampler, c.fs);
    ASSERT_TRUE(r.prepared) << c.sampler << r.log();
    reference::GlRenderRequest req = engines::gl_request(r.scene, r.p);
    ASSERT_EQ(req.textures.size(), 1u);
    const reference::GlTexture& g = req.textures[0];
    EXPECT_EQ(g.target, c.target) << c.sampler;
    EXPECT_EQ(g.internal_format, c.internal_format) << c.sampler;
    EXPECT_EQ(g.format, c.format) << c.sampler;
    EXPECT_EQ(g.type, c.type) << c.sampler;
    ASSERT_EQ(g.levels.size(), r.tex().levels.size()) << c.sampler;
    for (size_t i = 0; i < g.levels.size(); ++i) {
      EXPECT_EQ(g.levels[i].width, r.tex().levels[i].width);
      EXPECT_EQ(g.levels[i].depth, r.tex().levels[i].depth);
      EXPECT_EQ(g.levels[i].data, r.tex().levels[i].data);
    }
    EXPECT_EQ(g.compare_mode, r.tex().state.compare ? 0x884Eu : 0u) << c.sampler;
  }
}

TEST(TextureGlRequest, Es2ScenesUseUnsizedFormatsAndStateIsPassed) {
  Dir d;
  const char* fs2 = "precision mediump float;\nuniform sampler2D s;\nvarying vec2 v_uv;\n"
                    "void main() { gl_FragColor = texture2D(s, v_uv); }\n";
  for (auto [fmt, internal] : {std::pair{"rgba8", 0x1908u}, {"rgb8", 0x1907u}, {"luminance", 0x1909u}}) {
    Prepared r = prepare(d, std::string(R"({"pattern": {"kind": "checker"}, "format": ")") + fmt + "\"}", fs2, kVS2);
    ASSERT_TRUE(r.prepared) << r.log();
    EXPECT_EQ(engines::gl_request(r.scene, r.p).textures[0].internal_format, internal) << fmt;
  }
  Prepared r = prepare(d, R"({"pattern": {"kind": "checker"}, "min_filter": "linear_mipmap_nearest",
                              "wrap_t": "clamp_to_edge", "min_lod": 0.25, "max_lod": 2.5, "base_level": 1,
                              "max_level": 3})",
                       fs2, kVS2);
  ASSERT_TRUE(r.prepared) << r.log();
  reference::GlRenderRequest req = engines::gl_request(r.scene, r.p);
  const reference::GlTexture& g = req.textures[0];
  EXPECT_EQ(g.min_filter, 0x2701u);
  EXPECT_EQ(g.wrap_t, 0x812Fu);
  EXPECT_EQ(g.min_lod, 0.25f);
  EXPECT_EQ(g.max_lod, 2.5f);
  EXPECT_EQ(g.base_level, 1);
  EXPECT_EQ(g.max_level, 3);
  EXPECT_EQ(g.levels.size(), 4u);  // 8, 4, 2, 1
  EXPECT_EQ(g.compare_func, 0x0203u);
}

}  // namespace
}  // namespace fragcheck
