// The Mesa oracle end to end: protocol, child process handling, and real renders on llvmpipe and
// softpipe through fragcheck-mesa-worker (its path comes from the build, FRAGCHECK_MESA_WORKER).
#include <dirent.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "reference/mesa/child_process.h"
#include "reference/mesa/osmesa_renderer.h"
#include "reference/mesa/protocol.h"

namespace fragcheck::reference {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using Driver = OsmesaOptions::Driver;

constexpr uint32_t kGlTriangleStrip = 0x0005;
constexpr uint32_t kGlNearest = 0x2600;
constexpr uint32_t kGlClampToEdge = 0x812F;

const char* const kPassthroughVS = R"(
attribute vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); }
)";

// Two triangles covering the viewport, counter-clockwise (front-facing).
const std::vector<float> kQuad = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};

GlRenderRequest quad_request(const std::string& fs, int size = 16) {
  GlRenderRequest r;
  r.vertex_source = kPassthroughVS;
  r.fragment_source = fs;
  r.vertex_name = "quad.vert";
  r.fragment_name = "test.frag";
  r.width = r.height = size;
  r.vertex_count = 6;
  r.attributes.push_back({"pos", 2, kQuad});
  return r;
}

OsmesaOptions options_for(Driver driver) {
  OsmesaOptions options;
  options.driver = driver;
  options.worker_path = FRAGCHECK_MESA_WORKER;
  return options;
}

std::string driver_name(Driver d) { return d == Driver::kLlvmpipe ? "llvmpipe" : "softpipe"; }

// Row 0 is the bottom row, as GL reads it.
std::array<int, 4> rgba8_at(const GlRenderResult& r, int x, int y) {
  const size_t i = (size_t(y) * size_t(r.width) + size_t(x)) * 4;
  return {r.rgba8[i], r.rgba8[i + 1], r.rgba8[i + 2], r.rgba8[i + 3]};
}
std::array<float, 4> float_at(const GlRenderResult& r, int x, int y) {
  const size_t i = (size_t(y) * size_t(r.width) + size_t(x)) * 4;
  return {r.rgba_float[i], r.rgba_float[i + 1], r.rgba_float[i + 2], r.rgba_float[i + 3]};
}

size_t open_fd_count() {
  size_t n = 0;
  if (DIR* dir = ::opendir("/proc/self/fd")) {
    while (::readdir(dir)) ++n;
    ::closedir(dir);
  }
  return n;
}

// Children of this process, zombies included, found through /proc without reaping anything.
int child_process_count() {
  int count = 0;
  const std::string self = std::to_string(::getpid());
  DIR* proc = ::opendir("/proc");
  if (!proc) return -1;
  while (const dirent* e = ::readdir(proc)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::ifstream stat(std::string("/proc/") + e->d_name + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    // Fields after the parenthesized command: state, ppid.
    const size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) == 2 &&
        std::to_string(ppid) == self) {
      ++count;
    }
  }
  ::closedir(proc);
  return count;
}

// ---------------------------------------------------------------------------------------------
// Protocol

GlRenderRequest full_request() {
  GlRenderRequest r = quad_request("void main() {}", 8);
  r.clear_color = {0.1f, -2.0f, 3.5f, 1.0f};
  r.depth_test = true;
  r.cull = GlRenderRequest::Cull::kFront;
  r.topology = kGlTriangleStrip;
  r.indices = {0, 1, 2, 5, 4, 3};
  r.attributes.push_back({"uv", 3, std::vector<float>(18, 0.5f)});
  r.uniforms.push_back({"lights[1].color", {0.25, -1e300, 7}});
  r.uniforms.push_back({"n", {3}});
  r.seamless_cube = true;
  GlTexture t;
  t.unit = 3;
  t.levels.push_back({2, 1, {1, 2, 3, 4, 5, 6, 7, 8}});
  t.levels.push_back({1, 1, {9, 10, 11, 12}});
  t.min_filter = kGlNearest;
  t.wrap_t = kGlClampToEdge;
  r.textures.push_back(t);
  // Every other field away from its default: a 2D array of RGBA16F with LOD and compare state.
  GlTexture a;
  a.unit = 5;
  a.target = 0x8C1A;           // GL_TEXTURE_2D_ARRAY
  a.internal_format = 0x881A;  // GL_RGBA16F
  a.format = 0x1908;
  a.type = 0x140B;             // GL_HALF_FLOAT
  a.levels.push_back({1, 1, std::vector<uint8_t>(3 * 8, 0x3C), 3});
  a.wrap_r = 0x8370;           // GL_MIRRORED_REPEAT
  a.min_lod = -0.5f;
  a.max_lod = 7.25f;
  a.base_level = 2;
  a.max_level = 9;
  a.compare_func = 0x0206;     // GL_GEQUAL (the mode stays NONE: RGBA16F has no comparison)
  r.textures.push_back(a);
  // A depth cube map with comparison on.
  GlTexture d;
  d.unit = 0;
  d.target = 0x8513;           // GL_TEXTURE_CUBE_MAP
  d.internal_format = 0x8CAC;  // GL_DEPTH_COMPONENT32F
  d.format = 0x1902;
  d.type = 0x1406;
  d.levels.push_back({2, 2, std::vector<uint8_t>(2 * 2 * 6 * 4, 0), 6});
  d.compare_mode = 0x884E;
  r.textures.push_back(d);
  r.repeat = 5;
  return r;
}

TEST(MesaProtocolTest, RequestRoundTrips) {
  const GlRenderRequest in = full_request();
  const std::vector<uint8_t> bytes = mesa::encode_request(in);
  GlRenderRequest out;
  ASSERT_EQ(mesa::decode_request(bytes, out), "");
  EXPECT_EQ(out.vertex_source, in.vertex_source);
  EXPECT_EQ(out.fragment_source, in.fragment_source);
  EXPECT_EQ(out.vertex_name, in.vertex_name);
  EXPECT_EQ(out.fragment_name, in.fragment_name);
  EXPECT_EQ(out.width, 8);
  EXPECT_EQ(out.height, 8);
  EXPECT_EQ(out.clear_color, in.clear_color);
  EXPECT_TRUE(out.depth_test);
  EXPECT_EQ(out.cull, GlRenderRequest::Cull::kFront);
  EXPECT_EQ(out.topology, kGlTriangleStrip);
  EXPECT_EQ(out.vertex_count, 6u);
  EXPECT_EQ(out.indices, in.indices);
  ASSERT_EQ(out.attributes.size(), 2u);
  EXPECT_EQ(out.attributes[1].name, "uv");
  EXPECT_EQ(out.attributes[1].components, 3);
  EXPECT_EQ(out.attributes[1].data, in.attributes[1].data);
  ASSERT_EQ(out.uniforms.size(), 2u);
  EXPECT_EQ(out.uniforms[0].name, "lights[1].color");
  EXPECT_EQ(out.uniforms[0].values, in.uniforms[0].values);
  EXPECT_TRUE(out.seamless_cube);
  ASSERT_EQ(out.textures.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const GlTexture& a = in.textures[i];
    const GlTexture& b = out.textures[i];
    EXPECT_EQ(b.unit, a.unit) << i;
    EXPECT_EQ(b.target, a.target) << i;
    EXPECT_EQ(b.internal_format, a.internal_format) << i;
    EXPECT_EQ(b.format, a.format) << i;
    EXPECT_EQ(b.type, a.type) << i;
    EXPECT_EQ(b.min_filter, a.min_filter) << i;
    EXPECT_EQ(b.mag_filter, a.mag_filter) << i;
    EXPECT_EQ(b.wrap_s, a.wrap_s) << i;
    EXPECT_EQ(b.wrap_t, a.wrap_t) << i;
    EXPECT_EQ(b.wrap_r, a.wrap_r) << i;
    EXPECT_EQ(b.min_lod, a.min_lod) << i;
    EXPECT_EQ(b.max_lod, a.max_lod) << i;
    EXPECT_EQ(b.base_level, a.base_level) << i;
    EXPECT_EQ(b.max_level, a.max_level) << i;
    EXPECT_EQ(b.compare_mode, a.compare_mode) << i;
    EXPECT_EQ(b.compare_func, a.compare_func) << i;
    ASSERT_EQ(b.levels.size(), a.levels.size()) << i;
    for (size_t l = 0; l < a.levels.size(); ++l) {
      EXPECT_EQ(b.levels[l].width, a.levels[l].width);
      EXPECT_EQ(b.levels[l].height, a.levels[l].height);
      EXPECT_EQ(b.levels[l].depth, a.levels[l].depth);
      EXPECT_EQ(b.levels[l].data, a.levels[l].data);
    }
  }
  EXPECT_EQ(out.textures[0].unit, 3);
  EXPECT_EQ(out.textures[0].min_filter, kGlNearest);
  EXPECT_EQ(out.textures[0].mag_filter, in.textures[0].mag_filter);
  EXPECT_EQ(out.textures[0].wrap_s, in.textures[0].wrap_s);
  EXPECT_EQ(out.textures[0].wrap_t, kGlClampToEdge);
  ASSERT_EQ(out.textures[0].levels.size(), 2u);
  EXPECT_EQ(out.textures[0].levels[0].width, 2);
  EXPECT_EQ(out.textures[0].levels[0].data, in.textures[0].levels[0].data);
  EXPECT_EQ(out.repeat, 5);
  EXPECT_EQ(mesa::validate_request(out), "");
}

TEST(MesaProtocolTest, ResultRoundTripsWithNonFiniteFloats) {
  GlRenderResult in;
  in.ok = true;
  in.renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
  in.width = 2;
  in.height = 1;
  in.rgba_float = {2.0f, -1.0f, INFINITY, NAN, 0.0f, -0.0f, 1e-45f, 3.4e38f};
  in.rgba8 = {0, 1, 2, 255, 128, 64, 191, 7};
  in.covered = {1, 0};
  in.setup_ms = 1.5;
  in.compile_ms = 2.5;
  in.upload_ms = 0.25;
  in.render_ms = 0.125;
  in.readback_ms = 3;
  GlRenderResult out;
  ASSERT_EQ(mesa::decode_result(mesa::encode_result(in), out), "");
  EXPECT_TRUE(out.ok);
  EXPECT_EQ(out.renderer, in.renderer);
  EXPECT_EQ(out.width, 2);
  ASSERT_EQ(out.rgba_float.size(), 8u);
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(std::bit_cast<uint32_t>(out.rgba_float[i]), std::bit_cast<uint32_t>(in.rgba_float[i]))
        << i;
  }
  EXPECT_EQ(out.rgba8, in.rgba8);
  EXPECT_EQ(out.covered, in.covered);
  EXPECT_EQ(out.setup_ms, 1.5);
  EXPECT_EQ(out.compile_ms, 2.5);
  EXPECT_EQ(out.upload_ms, 0.25);
  EXPECT_EQ(out.render_ms, 0.125);
  EXPECT_EQ(out.readback_ms, 3);
}

TEST(MesaProtocolTest, RejectsEveryTruncation) {
  const std::vector<uint8_t> request = mesa::encode_request(full_request());
  for (size_t n = 0; n < request.size(); ++n) {
    GlRenderRequest out;
    EXPECT_NE(mesa::decode_request(std::span(request.data(), n), out), "") << n;
  }
  GlRenderResult result;
  result.ok = true;
  result.width = result.height = 1;
  result.rgba_float = {1, 2, 3, 4};
  result.rgba8 = {1, 2, 3, 4};
  const std::vector<uint8_t> bytes = mesa::encode_result(result);
  for (size_t n = 0; n < bytes.size(); ++n) {
    GlRenderResult out;
    EXPECT_NE(mesa::decode_result(std::span(bytes.data(), n), out), "") << n;
  }
}

TEST(MesaProtocolTest, TruncationIsNamed) {
  std::vector<uint8_t> bytes = mesa::encode_request(full_request());
  bytes.resize(bytes.size() - 10);
  GlRenderRequest out;
  EXPECT_THAT(mesa::decode_request(bytes, out), HasSubstr("truncated"));
}

TEST(MesaProtocolTest, RejectsWrongMagicVersionAndTrailingBytes) {
  const std::vector<uint8_t> good = mesa::encode_request(full_request());
  GlRenderRequest out;
  GlRenderResult result;
  EXPECT_THAT(mesa::decode_result(good, result), HasSubstr("bad magic"));

  std::vector<uint8_t> version = good;
  version[4] = 99;
  EXPECT_THAT(mesa::decode_request(version, out), HasSubstr("protocol version 99"));

  std::vector<uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_NE(mesa::decode_request(longer, out), "");
  // Trailing bytes the header's size accounts for are caught too.
  longer[8] += 1;
  EXPECT_THAT(mesa::decode_request(longer, out), HasSubstr("trailing"));
}

TEST(MesaProtocolTest, ForgedCountsAreCheckedAgainstTheRemainingBytes) {
  // The first field is the vertex source's length; claim 4 GB of it.
  std::vector<uint8_t> bytes = mesa::encode_request(full_request());
  for (int i = 0; i < 4; ++i) bytes[mesa::kHeaderBytes + i] = 0xFF;
  GlRenderRequest out;
  EXPECT_THAT(mesa::decode_request(bytes, out), HasSubstr("truncated at vertex source"));

  // A result claiming a float image bigger than what follows.
  GlRenderResult result;
  result.ok = false;
  result.error = "x";
  std::vector<uint8_t> rb = mesa::encode_result(result);
  // ok(1) + error(4+1) + renderer(4) + width(4) + height(4) → float image count.
  const size_t count_at = mesa::kHeaderBytes + 1 + 5 + 4 + 4 + 4;
  rb[count_at + 3] = 0x40;
  GlRenderResult decoded;
  EXPECT_THAT(mesa::decode_result(rb, decoded), HasSubstr("float image"));
}

TEST(MesaProtocolTest, ResultImagesMustMatchTheirSize) {
  GlRenderResult result;
  result.ok = true;
  result.width = result.height = 2;
  result.rgba8.assign(16, 0);
  result.rgba_float.assign(12, 0);  // one pixel short
  GlRenderResult out;
  EXPECT_THAT(mesa::decode_result(mesa::encode_result(result), out), HasSubstr("do not match 2x2"));
}

TEST(MesaProtocolTest, ValidateNamesTheProblem) {
  GlRenderRequest r = quad_request("void main() {}");
  EXPECT_EQ(mesa::validate_request(r), "");
  r.indices = {0, 1, 6};
  EXPECT_THAT(mesa::validate_request(r), HasSubstr("index 2 is 6"));
  r.indices.clear();
  r.attributes[0].data.pop_back();
  EXPECT_THAT(mesa::validate_request(r), HasSubstr("attribute 'pos' has 11 floats, expected 12"));
  r = quad_request("void main() {}");
  r.width = 0;
  EXPECT_THAT(mesa::validate_request(r), HasSubstr("image size 0x16"));
  r = quad_request("void main() {}");
  r.topology = 0x0001;  // GL_LINES
  EXPECT_THAT(mesa::validate_request(r), HasSubstr("topology 0x0001"));
  r = quad_request("void main() {}");
  r.textures.push_back({});
  EXPECT_THAT(mesa::validate_request(r), HasSubstr("no levels"));
}

// One texture that validate_request must reject, and the words its message must contain.
struct BadTexture {
  const char* what;
  void (*spoil)(GlTexture&);
  const char* message;
};

TEST(MesaProtocolTest, MalformedTexturesAreRejectedWithTheReason) {
  const BadTexture cases[] = {
      {"bytes of a half-float level", [](GlTexture& t) {
         t.internal_format = 0x881A;  // GL_RGBA16F
         t.type = 0x140B;
         t.levels[0].data.resize(2 * 2 * 4);  // 4 bytes per texel instead of 8
       },
       "level 0 has 16 bytes, expected 32 (2x2x1 texels of 8 bytes, GL_RGBA / GL_HALF_FLOAT)"},
      {"bytes of a luminance level", [](GlTexture& t) {
         t.internal_format = t.format = 0x1909;  // GL_LUMINANCE, RGBA-sized data
       },
       "level 0 has 16 bytes, expected 4"},
      {"cube depth", [](GlTexture& t) {
         t.target = 0x8513;
         t.levels[0].depth = 5;
         t.levels[0].data.resize(2 * 2 * 5 * 4);
       },
       "level 0 has depth 5, a cube map level has 6 faces"},
      {"cube not square", [](GlTexture& t) {
         t.target = 0x8513;
         t.levels[0] = {2, 1, std::vector<uint8_t>(2 * 6 * 4), 6};
       },
       "faces are 2x1, cube map faces are square"},
      {"2D with depth", [](GlTexture& t) {
         t.levels[0].depth = 2;
         t.levels[0].data.resize(32);
       },
       "has depth 2, a 2D texture has 1"},
      {"3D too deep", [](GlTexture& t) {
         t.target = 0x806F;
         t.levels[0] = {1, 1, std::vector<uint8_t>(4 * 4096), 4096};
       },
       "depth 4096 out of range (1..2048)"},
      {"unknown target", [](GlTexture& t) { t.target = 0x0DE0; },  // GL_TEXTURE_1D
       "unknown target 0x0DE0"},
      {"unknown internal format", [](GlTexture& t) { t.internal_format = 0x8229; },  // GL_R8
       "unknown internal format 0x8229"},
      {"format and type that do not go together", [](GlTexture& t) {
         t.internal_format = 0x8D7C;  // GL_RGBA8UI given as plain GL_RGBA
       },
       "internal format GL_RGBA8UI cannot be given as GL_RGBA / GL_UNSIGNED_BYTE"},
      {"depth 3D", [](GlTexture& t) {
         t.target = 0x806F;
         t.internal_format = 0x8CAC;
         t.format = 0x1902;
         t.type = 0x1406;
       },
       "a depth format cannot be a GL_TEXTURE_3D"},
      {"compare on colour", [](GlTexture& t) { t.compare_mode = 0x884E; },
       "compare mode on GL_RGBA, which is not a depth format"},
      {"compare mode", [](GlTexture& t) { t.compare_mode = 1; }, "bad compare mode 0x0001"},
      {"compare func", [](GlTexture& t) { t.compare_func = 0x0208; }, "bad compare func 0x0208"},
      {"wrap r", [](GlTexture& t) { t.wrap_r = 0x2900; }, "bad wrap mode 0x2900"},
      {"NaN lod", [](GlTexture& t) { t.max_lod = NAN; }, "min/max lod is NaN"},
      {"negative base level", [](GlTexture& t) { t.base_level = -1; },
       "base level -1 / max level 1000 must not be negative"},
      {"too many levels", [](GlTexture& t) { t.levels.resize(16, t.levels[0]); },
       "16 levels, at most 15"},
  };
  for (const BadTexture& c : cases) {
    GlRenderRequest r = quad_request("void main() {}");
    GlTexture t;
    t.unit = 2;
    t.levels.push_back({2, 2, std::vector<uint8_t>(16)});
    ASSERT_EQ(mesa::validate_request([&] {
                GlRenderRequest ok = r;
                ok.textures.push_back(t);
                return ok;
              }()),
              "");
    c.spoil(t);
    r.textures.push_back(t);
    const std::string problem = mesa::validate_request(r);
    EXPECT_THAT(problem, HasSubstr(c.message)) << c.what;
    EXPECT_THAT(problem, StartsWith("texture on unit 2")) << c.what;
    // The worker decodes the same bytes and refuses them too, naming the same problem.
    GlRenderRequest decoded;
    ASSERT_EQ(mesa::decode_request(mesa::encode_request(r), decoded), "") << c.what;
    EXPECT_EQ(mesa::validate_request(decoded), problem) << c.what;
  }
}

TEST(MesaProtocolTest, EveryFormatTripleHasItsTexelSize) {
  struct Triple {
    uint32_t internal, format, type;
    int bytes;
  };
  const Triple triples[] = {
      {0x1908, 0x1908, 0x1401, 4},  {0x1907, 0x1907, 0x1401, 3},  {0x1909, 0x1909, 0x1401, 1},
      {0x190A, 0x190A, 0x1401, 2},  {0x1906, 0x1906, 0x1401, 1},  {0x8058, 0x1908, 0x1401, 4},
      {0x8051, 0x1907, 0x1401, 3},  {0x8C43, 0x1908, 0x1401, 4},  {0x881A, 0x1908, 0x140B, 8},
      {0x881A, 0x1908, 0x1406, 16}, {0x8814, 0x1908, 0x1406, 16}, {0x8D8E, 0x8D99, 0x1400, 4},
      {0x8D7C, 0x8D99, 0x1401, 4},  {0x8D82, 0x8D99, 0x1404, 16}, {0x8D70, 0x8D99, 0x1405, 16},
      {0x8CAC, 0x1902, 0x1406, 4},
  };
  for (const Triple& t : triples) {
    EXPECT_EQ(mesa::texel_bytes(t.format, t.type), t.bytes) << std::hex << t.internal;
    GlRenderRequest r = quad_request("void main() {}");
    GlTexture tex;
    tex.internal_format = t.internal;
    tex.format = t.format;
    tex.type = t.type;
    tex.min_filter = tex.mag_filter = kGlNearest;
    tex.levels.push_back({3, 1, std::vector<uint8_t>(3 * size_t(t.bytes))});
    r.textures.push_back(tex);
    EXPECT_EQ(mesa::validate_request(r), "") << std::hex << t.internal;
  }
  EXPECT_EQ(mesa::texel_bytes(0x1908, 0x1403), 0);  // GL_UNSIGNED_SHORT: not in the protocol
  EXPECT_EQ(mesa::texel_bytes(0x1903, 0x1401), 0);  // GL_RED
}

TEST(MesaProtocolTest, FrameLengthReadsOnlyTheHeader) {
  const std::vector<uint8_t> bytes = mesa::encode_request(full_request());
  std::string error;
  EXPECT_EQ(mesa::frame_length(std::span(bytes.data(), 15), mesa::kRequestMagic, 1 << 30, error), 0u);
  EXPECT_EQ(error, "");
  EXPECT_EQ(mesa::frame_length(bytes, mesa::kRequestMagic, 1 << 30, error), bytes.size());
  EXPECT_EQ(error, "");
  EXPECT_EQ(mesa::frame_length(bytes, mesa::kResultMagic, 1 << 30, error), 0u);
  EXPECT_THAT(error, HasSubstr("bad magic"));
  error.clear();
  EXPECT_EQ(mesa::frame_length(bytes, mesa::kRequestMagic, bytes.size() - 1, error), 0u);
  EXPECT_THAT(error, HasSubstr("more than the"));
}

// ---------------------------------------------------------------------------------------------
// Child process

TEST(MesaChildProcessTest, LargeInputAndOutputDoNotDeadlock) {
  // cat writes back while we are still writing: both pipes must be serviced together.
  std::vector<uint8_t> input(4 << 20);
  for (size_t i = 0; i < input.size(); ++i) input[i] = static_cast<uint8_t>(i * 7 + (i >> 13));
  mesa::ChildSpec spec;
  spec.program = "/bin/cat";
  spec.input = input;
  spec.max_output_bytes = input.size();
  spec.timeout_seconds = 30;
  const mesa::ChildOutcome out = mesa::run_child(spec);
  ASSERT_EQ(out.status, mesa::ChildOutcome::Status::kExited) << out.error;
  EXPECT_EQ(out.exit_code, 0);
  EXPECT_TRUE(out.output == input);
}

TEST(MesaChildProcessTest, ChildThatIgnoresItsInputDoesNotRaiseSigpipe) {
  std::vector<uint8_t> input(8 << 20, 'x');
  mesa::ChildSpec spec;
  spec.program = "/bin/true";
  spec.input = input;
  spec.timeout_seconds = 30;
  const mesa::ChildOutcome out = mesa::run_child(spec);
  ASSERT_EQ(out.status, mesa::ChildOutcome::Status::kExited) << out.error;
  EXPECT_EQ(out.exit_code, 0);
}

TEST(MesaChildProcessTest, OutputBeyondTheLimitKillsTheChild) {
  std::vector<uint8_t> input(1 << 20, 'y');
  mesa::ChildSpec spec;
  spec.program = "/bin/cat";
  spec.input = input;
  spec.max_output_bytes = 1000;
  const mesa::ChildOutcome out = mesa::run_child(spec);
  EXPECT_EQ(out.status, mesa::ChildOutcome::Status::kOutputTooLarge);
}

TEST(MesaChildProcessTest, EnvironmentOverridesAndRemovals) {
  const char* base[] = {"A=1", "B=2", "C=3", "PATH=/bin", nullptr};
  const std::vector<std::pair<std::string, std::string>> set = {{"B", "x"}, {"D", "4"}, {"B", "y"}};
  const std::vector<std::string> unset = {"C", "E"};
  EXPECT_THAT(mesa::environment_with(base, set, unset),
              ::testing::ElementsAre("A=1", "PATH=/bin", "D=4", "B=y"));
}

TEST(MesaChildProcessTest, SignalNames) {
  EXPECT_EQ(mesa::signal_name(11), "SIGSEGV");
  EXPECT_EQ(mesa::signal_name(9), "SIGKILL");
}

// ---------------------------------------------------------------------------------------------
// Renders on both drivers

// A 2x2 NEAREST texture on unit 2 stretched over the quad: each quadrant shows one texel. The
// shader is highp so that what the float target shows is the sampler's own conversion.
GlRenderRequest nearest_texture_request() {
  GlRenderRequest request = quad_request(R"(
precision highp float;
uniform sampler2D tex;
varying vec2 uv;
void main() { gl_FragColor = texture2D(tex, uv); }
)");
  request.vertex_source = R"(
attribute vec2 pos;
varying vec2 uv;
void main() { uv = pos * 0.5 + 0.5; gl_Position = vec4(pos, 0.0, 1.0); }
)";
  GlTexture texture;
  texture.unit = 2;  // not unit 0, so the sampler uniform has to be honoured
  // Row 0 is t near 0, i.e. the bottom of the image.
  texture.levels.push_back({2,
                            2,
                            {255, 0, 0, 255, /**/ 0, 255, 0, 255,  //
                             0, 0, 255, 255, /**/ 10, 20, 30, 40}});
  texture.min_filter = texture.mag_filter = kGlNearest;
  texture.wrap_s = texture.wrap_t = kGlClampToEdge;
  request.textures.push_back(texture);
  request.uniforms.push_back({"tex", {2}});
  return request;
}

class OsmesaDriverTest : public ::testing::TestWithParam<Driver> {
 protected:
  // One renderer per driver, so the renders of a test (and of the tests in one process) share
  // a worker, as a harness's would.
  GlRenderResult render(const GlRenderRequest& request) {
    static std::map<Driver, std::unique_ptr<GlRenderer>> renderers;
    auto& renderer = renderers[GetParam()];
    if (!renderer) renderer = make_osmesa_renderer(options_for(GetParam()));
    return renderer->render(request);
  }
};

TEST_P(OsmesaDriverTest, NameAndRendererString) {
  const auto renderer = make_osmesa_renderer(options_for(GetParam()));
  EXPECT_EQ(renderer->name(), "mesa-" + driver_name(GetParam()));
  const GlRenderResult r = renderer->render(
      quad_request("precision mediump float; void main() { gl_FragColor = vec4(1.0); }"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_THAT(r.renderer, HasSubstr(driver_name(GetParam())));
  EXPECT_GT(r.total_ms, 0);
  EXPECT_GE(r.total_ms, r.setup_ms + r.compile_ms + r.upload_ms + r.render_ms + r.readback_ms);
}

TEST_P(OsmesaDriverTest, SolidColourReadsBackInBothFormats) {
  const GlRenderResult r = render(quad_request(R"(
precision mediump float;
void main() { gl_FragColor = vec4(0.25, 0.5, 0.75, 1.0); }
)"));
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.width, 16);
  ASSERT_EQ(r.height, 16);
  ASSERT_EQ(r.rgba8.size(), 16u * 16u * 4u);
  ASSERT_EQ(r.rgba_float.size(), 16u * 16u * 4u);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      ASSERT_EQ(rgba8_at(r, x, y), (std::array<int, 4>{64, 128, 191, 255})) << x << "," << y;
      ASSERT_EQ(float_at(r, x, y), (std::array<float, 4>{0.25f, 0.5f, 0.75f, 1.0f}));
    }
  }
}

TEST_P(OsmesaDriverTest, FloatTargetIsNotClamped) {
  GlRenderRequest request = quad_request(R"(
precision highp float;
void main() { gl_FragColor = vec4(2.0, -1.0, 0.5, 1e6); }
)");
  request.clear_color = {-3, 4, 0, 1};
  request.vertex_count = 3;  // lower-right triangle only, so the clear colour shows elsewhere
  request.attributes[0].data.resize(6);
  const GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 15, 0), (std::array<float, 4>{2.0f, -1.0f, 0.5f, 1e6f}));
  EXPECT_EQ(rgba8_at(r, 15, 0), (std::array<int, 4>{255, 0, 128, 255}));
  EXPECT_EQ(float_at(r, 0, 15), (std::array<float, 4>{-3.0f, 4.0f, 0.0f, 1.0f}));
  EXPECT_EQ(rgba8_at(r, 0, 15), (std::array<int, 4>{0, 255, 0, 255}));
}

TEST_P(OsmesaDriverTest, VaryingIsInterpolatedAcrossTheQuad) {
  GlRenderRequest request = quad_request(R"(
precision highp float;
varying vec2 v;
void main() { gl_FragColor = vec4(v, 0.0, 1.0); }
)");
  request.vertex_source = R"(
attribute vec2 pos;
attribute vec2 ramp;
varying vec2 v;
void main() { v = ramp; gl_Position = vec4(pos, 0.0, 1.0); }
)";
  // ramp = (pos + 1) / 2, so pixel (x, y) sees ((x + 0.5) / 16, (y + 0.5) / 16).
  std::vector<float> ramp;
  for (float p : kQuad) ramp.push_back((p + 1) / 2);
  request.attributes.push_back({"ramp", 2, ramp});
  request.attributes.push_back({"unused_by_shader", 1, std::vector<float>(6, 1.0f)});
  const GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  for (int y = 0; y < 16; y += 3) {
    for (int x = 0; x < 16; x += 3) {
      const auto px = float_at(r, x, y);
      EXPECT_NEAR(px[0], (x + 0.5f) / 16, 1e-6) << x << "," << y;
      EXPECT_NEAR(px[1], (y + 0.5f) / 16, 1e-6) << x << "," << y;
    }
  }
}

TEST_P(OsmesaDriverTest, UniformArrayOfStructsAndMat4) {
  GlRenderRequest request = quad_request(R"(
precision highp float;
struct Light { vec3 color; float scale; };
uniform Light lights[2];
uniform int which;
uniform mat4 m;
uniform float weights[3];
uniform bool flip;
void main() {
  vec4 v = vec4(lights[which].color * lights[which].scale, 1.0);
  vec4 c = m * v;
  c.w *= weights[2] + weights[0];
  gl_FragColor = flip ? c.wzyx : c;
}
)");
  request.uniforms = {
      {"lights[0].color", {9, 9, 9}},
      {"lights[0].scale", {9}},
      {"lights[1].color", {0.1, 0.2, 0.3}},
      {"lights[1].scale", {2}},
      {"which", {1}},
      // Column-major: column 0 sends x to z, column 1 y to x, column 2 z to y, column 3 adds
      // (0.05, 0, 0, 0.5) * w. A transposed upload gives a different colour.
      {"m", {0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.05, 0, 0, 0.5}},
      {"weights", {0.5, 100, 1.5}},  // the whole array from its base name
      {"weights[1]", {7}},           // one element by its own name
      {"flip", {0}},
      {"not_in_shader", {1, 2, 3}},  // skipped: no location
  };
  const GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  // m * (0.2, 0.4, 0.6, 1) = (0.45, 0.6, 0.2, 0.5); w * (1.5 + 0.5) = 1.0.
  const auto px = float_at(r, 5, 5);
  EXPECT_NEAR(px[0], 0.45f, 1e-6);
  EXPECT_NEAR(px[1], 0.6f, 1e-6);
  EXPECT_NEAR(px[2], 0.2f, 1e-6);
  EXPECT_NEAR(px[3], 1.0f, 1e-6);
}

TEST_P(OsmesaDriverTest, UniformValueCountThatDoesNotFitIsAnError) {
  GlRenderRequest request = quad_request(R"(
precision mediump float;
uniform vec3 tint;
void main() { gl_FragColor = vec4(tint, 1.0); }
)");
  request.uniforms = {{"tint", {1, 0, 0, 1}}};
  const GlRenderResult r = render(request);
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, HasSubstr("uniform 'tint' is vec3: 4 values do not fit"));

  request.fragment_source = R"(
precision mediump float;
uniform int n;
void main() { gl_FragColor = vec4(float(n)); }
)";
  request.uniforms = {{"n", {1.5}}};
  EXPECT_THAT(render(request).error, HasSubstr("uniform 'n' is int: 1.5 is not a 32-bit int"));
}

TEST_P(OsmesaDriverTest, NearestTextureShowsItsTexels) {
  const GlRenderRequest request = nearest_texture_request();
  const GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 2, 2), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(rgba8_at(r, 13, 2), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(rgba8_at(r, 2, 13), (std::array<int, 4>{0, 0, 255, 255}));
  EXPECT_EQ(rgba8_at(r, 13, 13), (std::array<int, 4>{10, 20, 30, 40}));
  // softpipe widens a texel as x * (1.0f / 255.0f). llvmpipe's default 8-bit sampling path
  // keeps about 12 significant bits (10 -> 0x1.414p-5 instead of 0x1.414142p-5); its exact mode
  // matches softpipe (MesaOptionsTest.ExactModeSamplesTexelsAsFloats).
  if (GetParam() == Driver::kSoftpipe) {
    EXPECT_EQ(float_at(r, 13, 13)[0], 10.0f * (1.0f / 255.0f));
  } else {
    EXPECT_NEAR(float_at(r, 13, 13)[0], 10.0f / 255.0f, 0x1p-16);
  }
}

TEST_P(OsmesaDriverTest, DepthTestKeepsTheNearerQuad) {
  GlRenderRequest request = quad_request(R"(
precision mediump float;
varying vec4 c;
void main() { gl_FragColor = c; }
)");
  request.vertex_source = R"(
attribute vec3 pos;
attribute vec4 color;
varying vec4 c;
void main() { c = color; gl_Position = vec4(pos, 1.0); }
)";
  // The near quad (z = -0.5, green) is drawn first, the far one (z = 0.5, red) over it.
  std::vector<float> pos, color;
  for (float z : {-0.5f, 0.5f}) {
    for (size_t i = 0; i < kQuad.size(); i += 2) {
      pos.insert(pos.end(), {kQuad[i], kQuad[i + 1], z});
      if (z < 0)
        color.insert(color.end(), {0, 1, 0, 1});
      else
        color.insert(color.end(), {1, 0, 0, 1});
    }
  }
  request.vertex_count = 12;
  request.attributes = {{"pos", 3, pos}, {"color", 4, color}};
  request.depth_test = true;
  GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 7, 7), (std::array<int, 4>{0, 255, 0, 255}));
  request.depth_test = false;
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 7, 7), (std::array<int, 4>{255, 0, 0, 255}));
}

TEST_P(OsmesaDriverTest, BackFacesAreCulled) {
  GlRenderRequest request =
      quad_request("precision mediump float; void main() { gl_FragColor = vec4(1.0); }");
  // Lower-left triangle counter-clockwise (front), upper-right clockwise (back).
  request.attributes[0].data = {-1, -1, 1, -1, -1, 1, /**/ 1, -1, -1, 1, 1, 1};
  request.clear_color = {0, 0, 0, 0};
  request.cull = GlRenderRequest::Cull::kBack;
  GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 1, 1)[0], 255);
  EXPECT_EQ(rgba8_at(r, 14, 14)[0], 0);
  request.cull = GlRenderRequest::Cull::kFront;
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 1, 1)[0], 0);
  EXPECT_EQ(rgba8_at(r, 14, 14)[0], 255);
  request.cull = GlRenderRequest::Cull::kNone;
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 1, 1)[0], 255);
  EXPECT_EQ(rgba8_at(r, 14, 14)[0], 255);
}

TEST_P(OsmesaDriverTest, CoverageMarksThePixelsFragmentsReached) {
  // The lower-left triangle only, and a fragment shader that discards the left column: the
  // clear colour shows elsewhere, but only the shaded pixels count as covered.
  GlRenderRequest request = quad_request(
      "precision mediump float; void main() { if (gl_FragCoord.x < 1.0) discard; gl_FragColor = vec4(1.0); }");
  request.attributes[0].data = {-1, -1, 1, -1, -1, 1, /**/ -1, -1, 1, -1, -1, 1};
  request.clear_color = {1, 1, 1, 1};  // the same colour as the shader writes
  GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.covered.size(), 16u * 16u);
  auto covered = [&](int x, int y) { return r.covered[size_t(y) * 16 + x]; };
  EXPECT_EQ(covered(0, 0), 0);   // discarded
  EXPECT_EQ(covered(1, 1), 1);
  EXPECT_EQ(covered(14, 14), 0);  // outside the triangle
  EXPECT_EQ(rgba8_at(r, 14, 14)[0], 255);  // yet the same colour
}

TEST_P(OsmesaDriverTest, Glsl300esShaders) {
  GlRenderRequest request = quad_request(R"(#version 300 es
precision highp float;
in vec2 v;
uniform highp uint bits;  // mediump, the FS default, is 16 bits on llvmpipe (MESA-NOTES C.6)
layout(location = 0) out vec4 color;
void main() { color = vec4(v, float(bits >> 1u), 1.0); }
)");
  request.vertex_source = R"(#version 300 es
in vec2 pos;
out vec2 v;
void main() { v = pos; gl_Position = vec4(pos, 0.0, 1.0); }
)";
  request.uniforms = {{"bits", {4294967294.0}}};
  const GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  const auto px = float_at(r, 15, 0);
  EXPECT_NEAR(px[0], 15.0 / 16, 1e-6);  // x = -1 + 2 * 15.5 / 16
  EXPECT_NEAR(px[1], -15.0 / 16, 1e-6);
  EXPECT_EQ(px[2], 2147483648.0f);  // float(0x7FFFFFFFu) rounds up
}

TEST_P(OsmesaDriverTest, IndicesSelectTheVertices) {
  GlRenderRequest request =
      quad_request("precision mediump float; void main() { gl_FragColor = vec4(1.0); }");
  request.vertex_count = 4;
  request.attributes[0].data = {-1, -1, 1, -1, -1, 1, 1, 1};
  request.indices = {1, 3, 2};  // upper-right triangle only, counter-clockwise
  GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 1, 1), (std::array<int, 4>{0, 0, 0, 255}));
  EXPECT_EQ(rgba8_at(r, 14, 14), (std::array<int, 4>{255, 255, 255, 255}));
  request.indices = {0, 1, 2, 2, 1, 3};
  r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(rgba8_at(r, 1, 1)[0], 255);
  EXPECT_EQ(rgba8_at(r, 14, 14)[0], 255);
}

TEST_P(OsmesaDriverTest, CompileErrorCarriesFileNameAndMesaLog) {
  GlRenderRequest request = quad_request(
      "precision mediump float;\n"
      "void main() {\n"
      "  gl_FragColor = vec4(1.0) +;\n"
      "}\n");
  request.fragment_name = "broken.frag";
  const GlRenderResult r = render(request);
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("mesa-" + driver_name(GetParam()) + ": broken.frag: 0:3("));
  EXPECT_THAT(r.error, HasSubstr("syntax error"));
  EXPECT_THAT(r.renderer, HasSubstr(driver_name(GetParam())));
  EXPECT_TRUE(r.rgba8.empty());
}

TEST_P(OsmesaDriverTest, LinkErrorNamesBothFiles) {
  GlRenderRequest request = quad_request(R"(
precision mediump float;
varying vec4 never_written;
void main() { gl_FragColor = never_written; }
)");
  const GlRenderResult r = render(request);
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, HasSubstr("quad.vert + test.frag: error:"));
  EXPECT_THAT(r.error, HasSubstr("never_written"));
}

TEST_P(OsmesaDriverTest, TextWithoutVersionIsEs100AndKeepsLineNumbers) {
  // `precision` would be a syntax error in desktop GLSL 1.10 (MESA-NOTES C.3).
  GlRenderRequest request = quad_request(
      "precision mediump float;\n"
      "void main() { gl_FragColor = vec4(float(__LINE__) / 4.0); }\n");
  request.vertex_source = std::string("// no version here\n") + kPassthroughVS;
  GlRenderResult r = render(request);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 0, 0)[0], 0.5f);
  request.fragment_source = "precision mediump float;\nvoid main() { undeclared = 1.0; }\n";
  r = render(request);
  EXPECT_THAT(r.error, HasSubstr("test.frag: 0:2("));
}

INSTANTIATE_TEST_SUITE_P(Mesa, OsmesaDriverTest,
                         ::testing::Values(Driver::kLlvmpipe, Driver::kSoftpipe),
                         [](const auto& info) { return driver_name(info.param); });

// ---------------------------------------------------------------------------------------------
// Driver options

// a * b for mediump varyings a = 1.1, b = 1.3: fp16 gives 1.4296875 (MESA-NOTES C.6).
GlRenderRequest mediump_product_request() {
  GlRenderRequest request = quad_request(R"(
precision mediump float;
varying float a;
varying float b;
void main() { gl_FragColor = vec4(a * b, 0.0, 0.0, 1.0); }
)");
  request.vertex_source = R"(
attribute vec2 pos;
varying float a;
varying float b;
void main() { a = 1.1; b = 1.3; gl_Position = vec4(pos, 0.0, 1.0); }
)";
  return request;
}

TEST(MesaOptionsTest, DefaultEvaluatesMediumpInHalfPrecision) {
  const auto renderer = make_osmesa_renderer(options_for(Driver::kLlvmpipe));
  const GlRenderResult r = renderer->render(mediump_product_request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 3, 3)[0], 1.4296875f);
}

TEST(MesaOptionsTest, ExactModeEvaluatesMediumpInFp32) {
  OsmesaOptions options = options_for(Driver::kLlvmpipe);
  options.exact = true;
  const auto renderer = make_osmesa_renderer(options);
  EXPECT_EQ(renderer->name(), "mesa-llvmpipe-exact");
  const GlRenderResult r = renderer->render(mediump_product_request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 3, 3)[0], 1.1f * 1.3f);
  EXPECT_THAT(r.renderer, HasSubstr("128 bits"));  // F16C hidden: SSE4.1 vectors
}

TEST(MesaOptionsTest, ExactModeSamplesTexelsAsFloats) {
  OsmesaOptions options = options_for(Driver::kLlvmpipe);
  options.exact = true;
  const GlRenderResult r = make_osmesa_renderer(options)->render(nearest_texture_request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 13, 13)[0], 10.0f * (1.0f / 255.0f));
  EXPECT_EQ(float_at(r, 13, 13)[1], 20.0f * (1.0f / 255.0f));
  EXPECT_EQ(float_at(r, 13, 13)[2], 30.0f * (1.0f / 255.0f));
  EXPECT_EQ(rgba8_at(r, 13, 13), (std::array<int, 4>{10, 20, 30, 40}));
}

TEST(MesaOptionsTest, SoftpipeIsFp32WithoutOptions) {
  const GlRenderResult r =
      make_osmesa_renderer(options_for(Driver::kSoftpipe))->render(mediump_product_request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(float_at(r, 3, 3)[0], 1.1f * 1.3f);
}

TEST(MesaOptionsTest, SingleThreadedRasterizerGivesTheSameImage) {
  OsmesaOptions options = options_for(Driver::kLlvmpipe);
  options.llvmpipe_threads = 0;
  GlRenderRequest request = mediump_product_request();
  request.width = request.height = 32;
  const GlRenderResult single = make_osmesa_renderer(options)->render(request);
  const GlRenderResult multi =
      make_osmesa_renderer(options_for(Driver::kLlvmpipe))->render(request);
  ASSERT_TRUE(single.ok) << single.error;
  ASSERT_TRUE(multi.ok) << multi.error;
  EXPECT_TRUE(single.rgba_float == multi.rgba_float);
}

TEST(MesaOptionsTest, ConcurrentRendersAreIndependent) {
  const GlRenderRequest request = mediump_product_request();
  GlRenderResult llvm, soft;
  std::thread a(
      [&] { llvm = make_osmesa_renderer(options_for(Driver::kLlvmpipe))->render(request); });
  std::thread b(
      [&] { soft = make_osmesa_renderer(options_for(Driver::kSoftpipe))->render(request); });
  a.join();
  b.join();
  ASSERT_TRUE(llvm.ok) << llvm.error;
  ASSERT_TRUE(soft.ok) << soft.error;
  EXPECT_THAT(llvm.renderer, HasSubstr("llvmpipe"));
  EXPECT_THAT(soft.renderer, HasSubstr("softpipe"));
  EXPECT_EQ(float_at(llvm, 0, 0)[0], 1.4296875f);
  EXPECT_EQ(float_at(soft, 0, 0)[0], 1.1f * 1.3f);
}

// ---------------------------------------------------------------------------------------------
// Failures of the worker process

GlRenderResult render_with_fault(const char* fault, Driver driver = Driver::kLlvmpipe,
                                 double timeout = 60) {
  OsmesaOptions options = options_for(driver);
  options.extra_env = {{"FRAGCHECK_MESA_WORKER_FAULT", fault}};
  options.timeout_seconds = timeout;
  return make_osmesa_renderer(options)->render(
      quad_request("precision mediump float; void main() { gl_FragColor = vec4(1.0); }"));
}

TEST(MesaWorkerFailureTest, CrashNamesTheSignal) {
  const GlRenderResult r = render_with_fault("crash");
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("mesa-llvmpipe: worker killed by SIGSEGV (Segmentation fault)"));
  EXPECT_THAT(r.error, HasSubstr("test fault 'crash'"));
}

TEST(MesaWorkerFailureTest, HangIsKilledAtTheTimeout) {
  const GlRenderResult r = render_with_fault("hang", Driver::kSoftpipe, 1.5);
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("mesa-softpipe: timed out after 1.5 s"));
  EXPECT_GE(r.total_ms, 1500);
  EXPECT_LT(r.total_ms, 5000);
}

TEST(MesaWorkerFailureTest, GarbageIsADecodeError) {
  const GlRenderResult r = render_with_fault("garbage");
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("mesa-llvmpipe: garbled result from worker:"));
}

TEST(MesaWorkerFailureTest, NonZeroExitIsReported) {
  const GlRenderResult r = render_with_fault("exit");
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("mesa-llvmpipe: worker exited with status 7"));
}

TEST(MesaWorkerFailureTest, MissingWorkerSaysWhereItLooked) {
  OsmesaOptions options = options_for(Driver::kLlvmpipe);
  options.worker_path = "/nonexistent/fragcheck-mesa-worker";
  const GlRenderResult r = make_osmesa_renderer(options)->render(quad_request("void main() {}"));
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, HasSubstr("worker not found: /nonexistent/fragcheck-mesa-worker"));
  EXPECT_THAT(r.error, HasSubstr("OsmesaOptions::worker_path"));
}

TEST(MesaWorkerFailureTest, ExecFailureIsReported) {
  // Executable bit set, but neither an ELF file nor a script: exec fails with ENOEXEC.
  char path[] = "/tmp/fragcheck-mesa-test-XXXXXX";
  const int fd = ::mkstemp(path);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, "\x01\x02\x03\x04", 4), 4);
  ::close(fd);
  ::chmod(path, 0700);
  OsmesaOptions options = options_for(Driver::kSoftpipe);
  options.worker_path = path;
  const GlRenderResult r = make_osmesa_renderer(options)->render(quad_request("void main() {}"));
  ::unlink(path);
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith(std::string("mesa-softpipe: cannot run worker ") + path));
  EXPECT_THAT(r.error, HasSubstr("Exec format error"));
}

TEST(MesaWorkerFailureTest, InvalidRequestFailsBeforeSpawning) {
  GlRenderRequest request = quad_request("void main() {}");
  request.repeat = 0;
  const GlRenderResult r = make_osmesa_renderer(options_for(Driver::kLlvmpipe))->render(request);
  ASSERT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("mesa-llvmpipe: invalid request: repeat 0"));
}

TEST(MesaWorkerFailureTest, StderrTailIsAppended) {
  const GlRenderResult r = render_with_fault("exit");
  EXPECT_THAT(r.error,
              HasSubstr("\nworker stderr (tail):\nfragcheck-mesa-worker: test fault 'exit'"));
}

TEST(MesaWorkerFailureTest, MesaCrashOnAnUnknownDriverIsContained) {
  // OSMesa 22.3 dereferences a null screen inside OSMesaCreateContextAttribs when
  // GALLIUM_DRIVER names a driver it cannot load (zink without Vulkan does the same).
  OsmesaOptions options = options_for(Driver::kLlvmpipe);
  options.extra_env = {{"GALLIUM_DRIVER", "no_such_driver"}};
  const GlRenderResult r = make_osmesa_renderer(options)->render(
      quad_request("precision mediump float; void main() { gl_FragColor = vec4(1.0); }"));
  ASSERT_FALSE(r.ok);
  // A plain build dies of the signal; an ASan build's handler catches it, prints its report
  // (kept in the stderr tail) and exits 1. Either way the crash is a reported failure.
  EXPECT_THAT(r.error, StartsWith("mesa-llvmpipe: worker "));
  EXPECT_THAT(r.error, HasSubstr("SEGV"));
}

TEST(MesaWorkerFailureTest, NoDescriptorsOrChildrenLeftBehind) {
  const size_t fds_before = open_fd_count();
  const int children_before = child_process_count();  // other tests' renderers may be alive
  for (const char* fault : {"crash", "garbage", "exit", ""}) render_with_fault(fault);
  render_with_fault("hang", Driver::kLlvmpipe, 0.3);
  EXPECT_EQ(open_fd_count(), fds_before);
  EXPECT_EQ(child_process_count(), children_before);
}

}  // namespace
}  // namespace fragcheck::reference
