// The thread pool over tile bands: any thread count gives the same bits, including where
// overlapping triangles, the depth test, discard, texturing with implicit LOD and derivatives
// make the result depend on the order fragments arrive in.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "frontend/frontend.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "texture/texture.h"
#include "interp/uniforms.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

constexpr int kW = 77, kH = 69;  // 10 x 9 tiles, partial tiles on the right and top

uint32_t lcg(uint32_t& s) {
  s = s * 1664525u + 1013904223u;
  return s >> 8;
}

texture::Texture make_texture() {
  std::vector<uint8_t> data(16 * 16 * 4);
  uint32_t s = 7;
  for (uint8_t& b : data) b = uint8_t(lcg(s) & 0xff);
  texture::Texture t = texture::Texture::from_unorm8(16, 16, 4, data.data());
  t.sampler.min_filter = texture::Filter::kLinear;
  t.sampler.mag_filter = texture::Filter::kLinear;
  return t;
}

// 400 small triangles at random depths (and both windings) over the target.
void make_scene(std::vector<float>& pos, std::vector<float>& uv) {
  uint32_t s = 99;
  auto unit = [&s]() { return float(lcg(s) % 20001) / 10000.0f - 1.0f; };  // [-1, 1]
  for (int t = 0; t < 400; ++t) {
    float cx = unit() * 1.1f, cy = unit() * 1.1f, z = unit() * 0.9f;
    for (int k = 0; k < 3; ++k) {
      float w = 1.0f + 0.5f * (unit() + 1.0f);  // perspective: w in [1, 2]
      pos.insert(pos.end(), {(cx + unit() * 0.25f) * w, (cy + unit() * 0.25f) * w, (z + unit() * 0.05f) * w, w});
      uv.insert(uv.end(), {unit() * 2.0f, unit() * 2.0f});
    }
  }
}

const char* const kSceneFS = R"(#extension GL_OES_standard_derivatives : enable
precision highp float;
varying vec2 v_uv;
uniform sampler2D u_tex;
void main() {
  vec4 t = texture2D(u_tex, v_uv);
  if (t.g > 0.75) discard;
  float ramp = fract(gl_FragCoord.x * 0.37 + gl_FragCoord.y * 0.11);
  gl_FragColor = vec4(t.rgb * (0.5 + ramp), gl_FragCoord.z + 8.0 * (abs(dFdx(v_uv.x)) + abs(dFdy(v_uv.y))));
}
)";

testing::RenderOutput render_scene(int threads, const texture::Texture& tex, bool depth_test) {
  testing::DrawSpec spec;
  spec.width = kW;
  spec.height = kH;
  make_scene(spec.positions, spec.texcoords);
  spec.textures[0] = &tex;
  spec.uniforms = [](interp::UniformStore& u) { u.set("u_tex", {0}); };
  spec.threads = threads;
  spec.state.depth_test = depth_test;
  spec.clear = {0.25f, -1.0f, 0.5f, -2.0f};
  return testing::render(kSceneFS, spec);
}

TEST(Threads, AnyThreadCountGivesBitIdenticalFramebuffers) {
  texture::Texture tex = make_texture();
  for (bool depth : {false, true}) {
    SCOPED_TRACE(depth ? "depth test on" : "depth test off");
    testing::RenderOutput ref = render_scene(1, tex, depth);
    ASSERT_TRUE(ref.ok) << ref.log;
    // the scene must be non-trivial: many pixels drawn, some kept clear by discard or gaps
    int drawn = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) drawn += testing::pixel(ref, x, y)[1] != -1.0f;
    EXPECT_GT(drawn, kW * kH / 2);
    EXPECT_LT(drawn, kW * kH);
    for (int threads : {2, 3, 7}) {
      SCOPED_TRACE(threads);
      testing::RenderOutput out = render_scene(threads, tex, depth);
      ASSERT_TRUE(out.ok) << out.log;
      ASSERT_EQ(out.fb.color[0].size(), ref.fb.color[0].size());
      int diffs = 0;
      for (size_t k = 0; k < ref.fb.color[0].size(); ++k)
        diffs += std::memcmp(&ref.fb.color[0][k], &out.fb.color[0][k], sizeof(float)) != 0;
      EXPECT_EQ(diffs, 0) << "float channels differing from the single-threaded render";
      EXPECT_EQ(std::memcmp(ref.fb.depth.data(), out.fb.depth.data(), ref.fb.depth.size() * sizeof(float)), 0);
    }
  }
}

// Two runaway loops in different tile bands: every thread count reports the same one, the
// first in (triangle, tile) order, not whichever thread failed first.
TEST(Threads, RuntimeErrorIsTheSameForAnyThreadCount) {
  const std::string fs = R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float v = 0.0;
  if (p.y > 60 && p.x < 5) {
    while (v >= 0.0) v += 1.0;
  }
  if (p.y < 4 && p.x > 70) {
    for (int i = 0; i >= 0; i += 0) v += 1.0;
  }
  o = vec4(v);
}
)";
  const char* vs = R"(#version 300 es
in vec4 position;
void main() { gl_Position = position; }
)";
  frontend::BuildResult b = frontend::build_program({vs, "t.vert"}, {fs, "t.frag"}, frontend::CompileOptions{});
  ASSERT_TRUE(b.ok()) << format_diagnostics(b.diagnostics);
  interp::Program prog(std::move(b.vertex), std::move(b.fragment));
  interp::UniformStore store(prog);
  interp::DrawCall call;
  call.uniforms = &store;
  call.attribs = {{"position", 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1}}};
  call.count = 6;
  int for_line = 1;
  for (size_t k = 0; k < fs.find("for ("); ++k) for_line += fs[k] == '\n';
  for (int threads : {1, 2, 3, 7}) {
    SCOPED_TRACE(threads);
    interp::Framebuffer fb(kW, kH);
    interp::RenderState st;
    st.threads = threads;
    st.budget.max_loop_iterations = 500;
    interp::DrawResult r = interp::draw(prog, call, st, fb);
    EXPECT_FALSE(r.ok);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    // the lower-left triangle comes first and meets the loop at the bottom right first
    EXPECT_EQ(r.diagnostics[0].line, for_line) << r.diagnostics[0].str();
  }
}

}  // namespace
}  // namespace fragcheck
