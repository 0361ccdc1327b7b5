// The compiled C++ batch engine against the interpreter: each test draws a shader on both
// (the cpp engine through the host compiler) and requires every framebuffer word to be
// identical, or the same diagnostic. Shaders make neighbouring lanes diverge (by gl_FragCoord)
// so a wrong mask, a wrong op or a misordered lane shows up as a different pixel.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <unistd.h>

#include <bit>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "codegen/cpp_engine.h"
#include "codegen/emit_batch.h"
#include "codegen/host_compiler.h"
#include "frontend/frontend.h"
#include "engines/evaluator_engine.h"
#include "engines/gl_engine.h"
#include "engines/phong_engine.h"
#include "scene/scene.h"
#include "interp/compiled_stage.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

std::string test_cache_dir() {
  return (std::filesystem::temp_directory_path() / ("fragcheck-codegen-test-" + std::to_string(getuid()))).string();
}

const codegen::CppKernelProvider& provider() {
  static const codegen::CppKernelProvider p(codegen::HostCompilerOptions{"", test_cache_dir(), 120});
  return p;
}

/// Renders on both engines; returns the cpp run for further checks.
testing::RenderOutput expect_same(const std::string& fs, testing::DrawSpec spec = {},
                                  const std::string& vs = testing::kPassthroughVS300) {
  if (spec.width == 8 && spec.height == 8) spec.width = spec.height = 16;
  spec.clear = {-1, -1, -1, -1};
  testing::RenderOutput interp = testing::render(fs, spec, vs);
  spec.state.kernels = &provider();
  testing::RenderOutput cpp = testing::render(fs, spec, vs);
  EXPECT_EQ(interp.ok, cpp.ok) << "interp: " << interp.log << "\ncpp: " << cpp.log;
  EXPECT_EQ(interp.log, cpp.log);
  if (interp.ok && cpp.ok) {
    EXPECT_EQ(interp.fb.color.size(), cpp.fb.color.size());
    for (size_t b = 0; b < interp.fb.color.size() && b < cpp.fb.color.size(); ++b) {
      const auto& a = interp.fb.color[b];
      const auto& c = cpp.fb.color[b];
      EXPECT_EQ(a.size(), c.size());
      if (a.size() != c.size()) continue;
      int reported = 0;
      for (size_t k = 0; k < a.size(); ++k)
        if (std::bit_cast<uint32_t>(a[k]) != std::bit_cast<uint32_t>(c[k]) && reported++ < 8)
          ADD_FAILURE() << "buffer " << b << " pixel (" << (k / 4) % size_t(spec.width) << ","
                        << (k / 4) / size_t(spec.width) << ") channel " << k % 4 << ": interp " << a[k] << ", cpp "
                        << c[k];
      EXPECT_EQ(reported, 0);
    }
  }
  return cpp;
}

const char* kHeader = R"(#version 300 es
precision highp float;
precision highp int;
in vec2 v_uv;
out vec4 o;
)";

TEST(CppEngine, FloatArithmeticAndBuiltins) {
  expect_same(std::string(kHeader) + R"(
void main() {
  vec2 p = gl_FragCoord.xy;
  float x = (v_uv.x - 0.5) * 7.3, y = (v_uv.y - 0.37) * 3.1;
  float a = x + y * x - y / (x + 0.01);
  float b = sign(x) + fract(x) + floor(y) + ceil(x) + trunc(y) + round(x * 2.0) + roundEven(y * 2.0);
  float c = min(x, y) + max(x, y) + clamp(x, -1.0, 1.0) + mix(x, y, 0.3) + step(0.1, y) + smoothstep(-1.0, 1.0, x);
  float d = sqrt(abs(x)) + inversesqrt(abs(y) + 0.5) + exp(y) + log(abs(x) + 1.0) + exp2(x) + log2(abs(y) + 2.0) + pow(abs(x), y);
  float e = sin(x) + cos(y) + tan(x * 0.3) + asin(clamp(y, -1.0, 1.0)) + acos(clamp(x * 0.1, -1.0, 1.0)) + atan(x) + atan(y, x);
  float f = sinh(y) + cosh(x * 0.3) + tanh(x) + asinh(y) + acosh(abs(x) + 1.0) + atanh(clamp(y * 0.3, -0.9, 0.9));
  float g = (isnan(x / (y - y)) ? 1.0 : 0.0) + (isinf(x / 0.0) ? 2.0 : 0.0) + mod(x, y) + length(vec3(x, y, a)) +
            dot(vec3(x, y, 1.0), normalize(vec3(y, x, 2.0))) + distance(p, vec2(3.0)) + reflect(vec3(x, y, 1.0), vec3(0, 1, 0)).x;
  o = vec4(a, b + c, d + e, f + g);
}
)");
}

TEST(CppEngine, IntegerOpsConversionsAndPacking) {
  expect_same(std::string(kHeader) + R"(
uniform int u_zero;
void main() {
  ivec2 q = ivec2(gl_FragCoord.xy) - 7;
  int a = q.x * 123456789 + q.y;
  int b = a / (q.y + u_zero) + a % (q.x | 1) + (a << (q.y + 3)) + (a >> abs(q.x)) + (a / u_zero) + (a % u_zero);
  uint u = uint(a) * 2654435761u;
  uint v = u / uint(q.x + 7) + u % 3u + (u >> 5) + (u << uint(q.y & 31)) + (u ^ 0x5a5a5a5au) + ~u + (u / uint(u_zero));
  int c = min(q.x, q.y) + max(q.x, q.y) + abs(q.x) + sign(q.y) + clamp(a, -5, 5) + (-2147483647 - 1) / (u_zero - 1);
  float big = float(q.x) * 1e9;
  int sat = int(big) + int(-big) + int(float(q.y) / 0.0) + int(0.0 / 0.0 * float(q.x));
  uint usat = uint(big) + uint(float(q.x) * -3.7);
  uint h = packHalf2x16(vec2(float(q.x) * 1000.3, float(q.y) * 1e-6));
  vec2 back = unpackHalf2x16(h ^ uint(q.x));
  bool bx = (a > 0) ^^ (q.y < 2);
  o = vec4(float(b + c + sat), float(v + usat), back.x + back.y, float(bx) + float(floatBitsToInt(big) & 255) + uintBitsToFloat(h & 0x3f7fffffu));
}
)");
}

TEST(CppEngine, DivergentLoopsBreakContinueAndReturn) {
  expect_same(std::string(kHeader) + R"(
float f(float x, int n) {
  float s = 0.0;
  for (int i = 0; i < 20; ++i) {
    if (i == n) return s + x;       // early return on some lanes
    if ((i & 1) == int(x) % 2) continue;
    s += float(i) * x;
    if (s > 40.0) break;
  }
  int k = 0;
  while (k < n) { s *= 0.9; k++; if (k == 3) continue; s += 1.0; }
  do { s -= 0.5; } while (s > float(n));
  return s;
}
void main() {
  ivec2 q = ivec2(gl_FragCoord.xy);
  o = vec4(f(float(q.x), q.y), f(float(q.y) * 0.5, q.x % 5), 0.0, 1.0);
}
)");
}

TEST(CppEngine, SwitchFallthroughDefaultAndContinueInSwitch) {
  expect_same(std::string(kHeader) + R"(
void main() {
  ivec2 q = ivec2(gl_FragCoord.xy);
  float s = 0.0;
  for (int i = 0; i < 6; ++i) {
    switch ((q.x + q.y + i) % 5) {
      case 0: s += 1.0;
      case 1: s += 2.0; break;
      case 2: if (q.x > 3) continue; s += 5.0; break;
      case 3: if (q.y == i) break; s *= 1.5;
      default: s -= 0.25;
    }
    s += 0.125;
  }
  switch (uint(q.x)) { case 2u: s = -s; break; default: break; }
  o = vec4(s, 0.0, 0.0, 1.0);
}
)");
}

TEST(CppEngine, DiscardAndDerivativesInDivergentFlow) {
  expect_same(std::string(kHeader) + R"(
void main() {
  ivec2 q = ivec2(gl_FragCoord.xy);
  float v = v_uv.x * v_uv.x * 17.0 + v_uv.y * 3.0;
  float d = 0.0;
  if (((q.x ^ q.y) & 2) == 0) {
    d = dFdx(v) + 2.0 * dFdy(v * v) + fwidth(v);
  } else {
    d = dFdy(v) - dFdx(sin(v));
  }
  if (q.x == 3 && q.y > 4) discard;
  if (((q.x * 7 + q.y) & 3) == 1) discard;
  o = vec4(v, d, dFdx(d), 1.0);
}
)");
}

TEST(CppEngine, DynamicIndexingClampsAndDropsOutOfRange) {
  expect_same(std::string(kHeader) + R"(
void main() {
  ivec2 q = ivec2(gl_FragCoord.xy);
  float a[5];
  for (int i = 0; i < 5; ++i) a[i] = float(i * q.x);
  a[q.y - 4] = 100.0;            // out of range on some lanes: dropped
  vec4 m[3];
  m[0] = vec4(1.0); m[1] = vec4(v_uv, 2.0, 3.0); m[2] = vec4(q, 4, 5);
  m[q.x % 3][q.y % 4] = -1.0;
  float r = a[q.x - 6] + a[(q.x + q.y) % 5] + m[q.y % 3][q.x % 4] + m[q.x - 2].y;  // reads out of range give 0
  mat3 t = mat3(v_uv.x, 1, 2, 3, v_uv.y, 5, 6, 7, 8);
  vec3 col = t[q.x % 3] * inverse(t)[q.y % 3].x;
  o = vec4(r, col);
}
)");
}

TEST(CppEngine, VectorAndMatrixEs100) {
  const char* vs = R"(attribute vec4 position;
attribute vec2 texcoord;
varying vec2 v_uv;
uniform mat4 u_m;
void main() { v_uv = texcoord; gl_Position = position; }
)";
  testing::DrawSpec spec;
  expect_same(R"(precision mediump float;
varying vec2 v_uv;
void main() {
  mat2 m = mat2(v_uv.x, 2.0, v_uv.y, 4.0);
  vec2 r = m * v_uv + matrixCompMult(m, m)[1];
  vec3 n = normalize(vec3(r, 1.0));
  vec3 c = cross(n, vec3(0.3, 0.4, 0.5));
  vec4 t = faceforward(vec4(c, 1.0), vec4(n, 0.0), vec4(1.0));
  gl_FragColor = vec4(t.xyz, refract(n, vec3(0, 0, 1), 0.7).z);
}
)",
              spec, vs);
}

TEST(CppEngine, TextureLookupsInDivergentFlow) {
  std::mt19937 rng(5);
  std::vector<uint8_t> bytes(32 * 32 * 4);
  for (uint8_t& b : bytes) b = uint8_t(rng());
  texture::Texture tex = texture::Texture::from_unorm8(32, 32, 4, bytes.data());
  int level = 1;
  for (int s = 16; s >= 1; s /= 2, ++level) {
    std::vector<uint8_t> lv(size_t(s) * s * 4);
    for (uint8_t& b : lv) b = uint8_t(rng());
    tex.add_level_unorm8(s, s, lv.data());
  }
  tex.sampler.min_filter = texture::Filter::kLinearMipmapLinear;
  tex.sampler.mag_filter = texture::Filter::kLinear;
  testing::DrawSpec spec;
  spec.textures[0] = &tex;
  spec.uniforms = [](interp::UniformStore& u) { u.set("u_tex", {0.0}); };
  expect_same(std::string(kHeader) + R"(
uniform sampler2D u_tex;
void main() {
  ivec2 q = ivec2(gl_FragCoord.xy);
  vec2 uv = v_uv * vec2(3.7, 1.3) + vec2(v_uv.y * v_uv.y, 0.0);
  vec4 c = vec4(0.0);
  if ((q.x & 1) == 0) c = texture(u_tex, uv);            // implicit LOD in divergent flow
  else c = texture(u_tex, uv * 2.0, 0.7);                 // bias
  if (q.y > 8) c += textureLod(u_tex, uv, float(q.x) * 0.3) + textureGrad(u_tex, uv, vec2(0.1, 0.0), vec2(0.0, 0.05 * float(q.y)));
  for (int i = 0; i < q.x % 4; ++i) c += texture(u_tex, uv + float(i) * 0.1) * 0.25;
  o = c + vec4(textureSize(u_tex, q.y % 3), 0, 0) * 0.001 + texelFetch(u_tex, q, 1);
}
)",
              spec);
}

TEST(CppEngine, EndlessLoopGivesTheInterpretersErrorAndLine) {
  testing::DrawSpec spec;
  spec.state.budget.max_loop_iterations = 5000;
  testing::RenderOutput cpp = expect_same(std::string(kHeader) + R"(
void main() {
  float s = 0.0;
  int i = 0;
  while (v_uv.x < 2.0) {
    s += 1.0;
    if (gl_FragCoord.x > 100.0) break;
  }
  o = vec4(s);
}
)",
                                          spec);
  EXPECT_FALSE(cpp.ok);
  EXPECT_NE(cpp.log.find("loop ran more than 5000 iterations"), std::string::npos) << cpp.log;
  EXPECT_NE(cpp.log.find("test.frag:10:3: error: loop ran more than"), std::string::npos) << cpp.log;
}

TEST(CppEngine, InstructionBudgetGivesTheInterpretersError) {
  testing::DrawSpec spec;
  spec.state.budget.max_instructions = 20000;
  testing::RenderOutput cpp = expect_same(std::string(kHeader) + R"(
void main() {
  float s = 0.0;
  for (int i = 0; i < 100000; ++i) { s += sin(s); }
  o = vec4(s);
}
)",
                                          spec);
  EXPECT_FALSE(cpp.ok);
  EXPECT_NE(cpp.log.find("instruction budget of 20000 exceeded"), std::string::npos) << cpp.log;
}

TEST(CppEngine, VertexStageRunsCompiled) {
  const char* vs = R"(#version 300 es
in vec4 position;
in vec2 texcoord;
out vec2 v_uv;
out float v_w;
void main() {
  float s = 0.0;
  for (int i = 0; i < gl_VertexID + 2; ++i) s += sin(float(i) * texcoord.x);
  v_uv = texcoord;
  v_w = s;
  gl_Position = position * vec4(0.9, 0.8, 1.0, 1.0);
}
)";
  expect_same(R"(#version 300 es
precision highp float;
in vec2 v_uv;
in float v_w;
out vec4 o;
void main() { o = vec4(v_uv, v_w, 1.0); }
)",
              {}, vs);
}

TEST(CppEngine, ManyThreadsGiveTheSameWords) {
  testing::DrawSpec spec;
  spec.width = 72;
  spec.height = 40;
  spec.threads = 2;
  expect_same(std::string(kHeader) + R"(
void main() {
  float s = 0.0;
  for (int i = 0; i < int(gl_FragCoord.x) % 7; ++i) s += pow(v_uv.x + float(i), 1.7);
  if (fract(gl_FragCoord.y * 0.37) > 0.6) discard;
  o = vec4(s, dFdx(s), v_uv);
}
)",
              spec);
}

TEST(CppEngine, PrecisionPoliciesGiveTheSameWords) {
  // The policies are IR rewrites, so both engines must round every value alike: mediump and
  // lowp floats (with overflow past 65504 and values in lowp's fixed range), and 16-bit ints.
  const std::string fs = R"(#version 300 es
precision mediump float;
precision mediump int;
in vec2 v_uv;
uniform sampler2D unused_sampler;
out vec4 o;
void main() {
  float x = v_uv.x * 400.0;
  lowp float l = v_uv.y * 1.7 - 0.3;
  int k = int(gl_FragCoord.x) * 4099 + int(gl_FragCoord.y);
  float s = 0.0;
  for (int i = 0; i < int(gl_FragCoord.x) % 5; ++i) s += sqrt(x + float(i)) * 0.1;
  highp float h = x * x;
  o = vec4(h * 1e-5, l + s, float(k % 3000) * 0.001, pow(v_uv.y + 0.01, 2.2) + 1.0 / 3.0);
}
)";
  for (ir::PrecisionPolicy p : {ir::PrecisionPolicy::kFp32, ir::PrecisionPolicy::kFp16, ir::PrecisionPolicy::kEsMin,
                                ir::PrecisionPolicy::kFp64}) {
    SCOPED_TRACE(ir::precision_policy_name(p));
    testing::DrawSpec spec;
    spec.width = 40;
    spec.height = 24;
    spec.precision = p;
    expect_same(fs, spec);
  }
}

TEST(CppEngine, UndefinedOperationsGiveTheSameFindings) {
  // The kernels report Check sites through the executor's callback: the same counts and the
  // same first pixel as the interpreter, in divergent control flow and with discards, with
  // 32-bit and with fp64's 64-bit words.
  for (ir::PrecisionPolicy p : {ir::PrecisionPolicy::kFp32, ir::PrecisionPolicy::kFp64}) {
  SCOPED_TRACE(ir::precision_policy_name(p));
  testing::DrawSpec spec;
  spec.width = 24;
  spec.height = 16;
  spec.ub = ir::UbPolicy::kError;
  spec.precision = p;
  testing::RenderOutput cpp = expect_same(std::string(kHeader) + R"(
uniform float zero;
void main() {
  float r = 0.0;
  if (fract(gl_FragCoord.x * 0.3) > 0.5) r = pow(v_uv.x - 0.5, 2.0);
  else if (gl_FragCoord.y > 9.0) discard;
  for (int i = 0; i < int(gl_FragCoord.y) % 3; ++i) r += 1.0 / (zero * float(i));
  o = vec4(r, log(v_uv.y - 0.25), normalize(vec2(v_uv.x - 0.5, 0.0)).x, 1.0);
}
)",
                                         spec);
  EXPECT_FALSE(cpp.ok);
  EXPECT_NE(cpp.log.find("undefined: pow(x, y) with x < 0"), std::string::npos) << cpp.log;
  EXPECT_NE(cpp.log.find("undefined: x / y with y == 0"), std::string::npos) << cpp.log;
  EXPECT_NE(cpp.log.find("undefined: log(x) with x <= 0"), std::string::npos) << cpp.log;
  }
}

TEST(CppEngine, BundledScenesRenderTheSameWords) {
  for (const char* name : {"phong", "gouraud", "textured-sphere"})
  for (ir::PrecisionPolicy p : {ir::PrecisionPolicy::kFp32, ir::PrecisionPolicy::kFp16, ir::PrecisionPolicy::kEsMin,
                                ir::PrecisionPolicy::kFp64}) {
    SCOPED_TRACE(std::string(name) + " at " + ir::precision_policy_name(p));
    std::string path = std::string(FRAGCHECK_SOURCE_DIR) + "/examples/" + name + "/scene.json";
    scene::Scene scene;
    Diagnostics diags;
    ASSERT_TRUE(scene::load_scene(path, &scene, &diags)) << format_diagnostics(diags);
    scene.precision = p;
    interp::Framebuffer a, b;
    engines::StageTimes t;
    ASSERT_TRUE(engines::render_scene(scene, 1, &a, &t, &diags)) << format_diagnostics(diags);
    ASSERT_TRUE(engines::render_scene(scene, 1, &b, &t, &diags, &provider())) << format_diagnostics(diags);
    ASSERT_EQ(a.color.size(), b.color.size());
    for (size_t k = 0; k < a.color.size(); ++k)
      EXPECT_EQ(0, std::memcmp(a.color[k].data(), b.color[k].data(), a.color[k].size() * sizeof(float)));
    EXPECT_EQ(0, std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)));
  }
}

TEST(CppEngine, EmittedSourceNamesTheShaderLines) {
  frontend::StageResult r = frontend::compile_stage({std::string(kHeader) + "void main() {\n  o = vec4(v_uv, 0.0, 1.0);\n}\n", "lines.frag"},
                                                    ir::Stage::kFragment, {});
  ASSERT_TRUE(r.ok);
  interp::CompiledStage c = interp::compile_stage(r.module);
  std::string src = codegen::emit_batch_kernel(c, "k");
  EXPECT_NE(src.find("// lines.frag:7"), std::string::npos) << src;
  EXPECT_NE(src.find("extern \"C\" FC_KERNEL_CLONES int32_t k(fc::KernelContext* ctx)"), std::string::npos);
}

// ---- host compiler --------------------------------------------------------------------------

std::string fresh_dir(const std::string& tag) {
  auto d = std::filesystem::temp_directory_path() /
           ("fragcheck-hc-" + tag + "-" + std::to_string(getpid()) + "-" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(d);
  return d.string();
}

TEST(HostCompiler, CompileErrorIsAnInternalErrorNamingTheShader) {
  codegen::HostCompilerOptions o{"", fresh_dir("err"), 60};
  codegen::LoadedObject obj = codegen::compile_and_load("this is not C++;\n", "broken.frag", o);
  EXPECT_FALSE(obj.ok);
  EXPECT_NE(obj.error.find("internal error"), std::string::npos) << obj.error;
  EXPECT_NE(obj.error.find("broken.frag"), std::string::npos) << obj.error;
  EXPECT_NE(obj.error.find("error"), std::string::npos) << obj.error;
  std::filesystem::remove_all(o.cache_dir);
}

TEST(HostCompiler, TimeoutKillsTheCompiler) {
  std::string dir = fresh_dir("timeout");
  std::filesystem::create_directories(dir);
  std::string script = dir + "/slow-cxx";
  {
    std::ofstream f(script);
    f << "#!/bin/sh\nif [ \"$1\" = --version ]; then echo 'slow-cxx 1.0'; exit 0; fi\nsleep 30\n";
  }
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  codegen::HostCompilerOptions o{script, dir + "/cache", 0.5};
  auto t0 = std::chrono::steady_clock::now();
  codegen::LoadedObject obj = codegen::compile_and_load("int x;\n", "slow.frag", o);
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(obj.ok);
  EXPECT_NE(obj.error.find("did not finish"), std::string::npos) << obj.error;
  EXPECT_LT(s, 10.0);
  std::filesystem::remove_all(dir);
}

TEST(HostCompiler, CacheKeepsUnderItsSizeDroppingLeastRecentlyUsed) {
  namespace fs = std::filesystem;
  std::string dir = fresh_dir("prune");
  std::string base = codegen::emit_preamble() + "extern \"C\" int32_t probe(fc::KernelContext*) { return 7; }\n";
  // No limit: three entries stay.
  codegen::HostCompilerOptions keep_all{"", dir, 60, -1};
  std::vector<std::string> paths;
  for (int k = 0; k < 3; ++k) {
    codegen::LoadedObject o = codegen::compile_and_load(base + "// " + std::to_string(k) + "\n", "p.frag", keep_all);
    ASSERT_TRUE(o.ok) << o.error;
    paths.push_back(o.path);
  }
  for (const std::string& p : paths) EXPECT_TRUE(fs::exists(p)) << p;
  // Last used: entry 1 two hours ago, entry 2 one hour ago, entry 0 just now.
  fs::last_write_time(paths[1], fs::file_time_type::clock::now() - std::chrono::hours(2));
  fs::last_write_time(paths[2], fs::file_time_type::clock::now() - std::chrono::hours(1));
  // Room for about two entries: the least recently used goes, the others stay.
  int64_t one = int64_t(fs::file_size(paths[0]) + fs::file_size(fs::path(paths[0]).replace_extension(".cpp")));
  std::ofstream(dir + "/notes.txt") << "not a cache entry";
  EXPECT_EQ(codegen::prune_cache(dir, 2 * one + one / 2, ""), 1u);
  EXPECT_FALSE(fs::exists(paths[1]));
  EXPECT_FALSE(fs::exists(fs::path(paths[1]).replace_extension(".cpp")));
  EXPECT_TRUE(fs::exists(paths[0]));
  EXPECT_TRUE(fs::exists(paths[2]));
  EXPECT_TRUE(fs::exists(dir + "/notes.txt"));
  // A new build under a tiny limit keeps only itself.
  codegen::HostCompilerOptions tiny{"", dir, 60, 1};
  codegen::LoadedObject fresh = codegen::compile_and_load(base + "// new\n", "p.frag", tiny);
  ASSERT_TRUE(fresh.ok) << fresh.error;
  EXPECT_TRUE(fs::exists(fresh.path));
  EXPECT_FALSE(fs::exists(paths[0]));
  EXPECT_FALSE(fs::exists(paths[2]));
  fs::remove_all(dir);
}

/// What a new process makes of the cache entry for `src`, in a child: 0 rebuilt because
/// damaged, 1 loaded from the cache, 2 anything else. The child inherits the objects this
/// process loaded, so the test never loads the entry itself.
int child_verdict(const std::string& src, const codegen::HostCompilerOptions& o) {
  pid_t pid = fork();
  if (pid == 0) {
    codegen::LoadedObject c = codegen::compile_and_load(src, "probe.frag", o);
    auto fn = c.ok ? reinterpret_cast<interp::StageKernelFn>(c.symbol("probe")) : nullptr;
    const bool runs = fn && fn(nullptr) == 7;
    _exit(!runs ? 2 : c.rebuilt_damaged && !c.cached ? 0 : c.cached && !c.rebuilt_damaged ? 1 : 2);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 3;
}

TEST(HostCompiler, ADamagedCacheEntryIsRebuiltNotLoaded) {
  namespace fs = std::filesystem;
  // Built by a child, so that this process never loads the entry and each child looks at disk.
  codegen::HostCompilerOptions o{"", fresh_dir("damaged"), 60};
  const std::string src = codegen::emit_preamble() + "extern \"C\" int32_t probe(fc::KernelContext*) { return 7; }\n";
  ASSERT_EQ(child_verdict(src, o), 2);  // the first build: neither cached nor damaged
  std::string so;
  for (const auto& e : fs::directory_iterator(o.cache_dir))
    if (e.path().extension() == ".so") so = e.path().string();
  ASSERT_FALSE(so.empty());
  ASSERT_TRUE(fs::exists(so + ".sum"));
  EXPECT_EQ(child_verdict(src, o), 1);  // intact: loaded
  // Truncated (a full disk, a killed copy): detected and rebuilt.
  fs::resize_file(so, fs::file_size(so) / 2);
  EXPECT_EQ(child_verdict(src, o), 0);
  EXPECT_EQ(child_verdict(src, o), 1);
  // One byte changed in the middle, which dlopen would still map: detected and rebuilt.
  {
    std::fstream f(so, std::ios::in | std::ios::out | std::ios::binary);
    const std::streamoff middle = std::streamoff(fs::file_size(so) / 2);
    f.seekg(middle);
    const char old = char(f.get());
    f.seekp(middle);
    f.put(char(old ^ 0x5a));
  }
  EXPECT_EQ(child_verdict(src, o), 0);
  // No check beside the object (a cache from before checks existed): rebuilt.
  fs::remove(so + ".sum");
  EXPECT_EQ(child_verdict(src, o), 0);
  EXPECT_EQ(child_verdict(src, o), 1);
  fs::remove_all(o.cache_dir);
}

TEST(HostCompiler, SecondBuildIsACacheHit) {
  codegen::HostCompilerOptions o{"", fresh_dir("cache"), 60};
  std::string src = codegen::emit_preamble() + "extern \"C\" int32_t probe(fc::KernelContext*) { return 7; }\n";
  codegen::LoadedObject a = codegen::compile_and_load(src, "probe.frag", o);
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_FALSE(a.cached);
  EXPECT_GT(a.compile_ms, 0.0);
  EXPECT_TRUE(std::filesystem::exists(a.path));
  auto fn = reinterpret_cast<interp::StageKernelFn>(a.symbol("probe"));
  ASSERT_NE(fn, nullptr);
  EXPECT_EQ(fn(nullptr), 7);
  codegen::LoadedObject b = codegen::compile_and_load(src, "probe.frag", o);
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_TRUE(b.cached);
  EXPECT_EQ(b.path, a.path);
  EXPECT_EQ(b.compile_ms, 0.0);
  // A different source is a different entry.
  codegen::LoadedObject c = codegen::compile_and_load(src + "// changed\n", "probe.frag", o);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_FALSE(c.cached);
  EXPECT_NE(c.path, a.path);
  std::filesystem::remove_all(o.cache_dir);
}

}  // namespace
}  // namespace fragcheck
