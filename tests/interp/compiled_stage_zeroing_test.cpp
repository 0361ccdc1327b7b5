// CompiledStage::zeroed: a variable or output slot written before any read at the body's
// straight-line start is not zeroed per batch (every lane is written there); one read first,
// or first written under control flow, still is, and renders as 0 where nothing wrote it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "frontend/frontend.h"
#include "interp/compiled_stage.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace fragcheck {
namespace {

constexpr const char* kVS = "attribute vec4 p; varying float v; void main() { v = p.x; gl_Position = p; }";

interp::Program program(const std::string& fs) {
  frontend::BuildResult b = frontend::build_program(frontend::ShaderSource{kVS, "z.vert"},
                                                    frontend::ShaderSource{fs, "z.frag"}, frontend::CompileOptions{});
  EXPECT_TRUE(b.ok()) << format_diagnostics(b.diagnostics);
  return interp::Program(std::move(b.vertex), std::move(b.fragment));
}

/// Is the first slot of variable `name` among the zeroed ones?
bool zeroed(const interp::Program& p, const std::string& name) {
  const ir::Module& m = p.fragment();
  const interp::CompiledStage& c = p.compiled_fragment();
  for (const ir::Variable& v : m.vars)
    if (v.name == name && v.first != ir::kNoReg) {
      uint32_t slot = c.slot_of[v.first];
      return std::find(c.zeroed.begin(), c.zeroed.end(), slot) != c.zeroed.end();
    }
  ADD_FAILURE() << "no variable " << name;
  return true;
}

TEST(StageZeroing, WrittenFirstAtTheStartIsNotZeroed) {
  interp::Program p = program(R"(precision highp float;
varying float v;
void main() {
  float a = v * 2.0;      // written first, every lane
  float b;                // read before any write
  float c = b + a;
  float d;
  if (v > 0.0) d = 1.0;   // first written under control flow
  gl_FragColor = vec4(a, c, d, 1.0);
})");
  EXPECT_FALSE(zeroed(p, "a"));
  EXPECT_TRUE(zeroed(p, "b"));
  EXPECT_FALSE(zeroed(p, "c"));
  EXPECT_TRUE(zeroed(p, "d"));
}

TEST(StageZeroing, VariablesFirstWrittenUnderControlFlowStillReadAsZero) {
  // Two draws with the same executor state: lanes where the branch does not run must read 0,
  // not the previous batch's value.
  interp::Program p = program(R"(precision highp float;
varying float v;
void main() {
  float d;
  if (v > 0.0) d = 5.0;
  gl_FragColor = vec4(d, 0.0, 0.0, 1.0);
})");
  interp::UniformStore u(p);
  interp::Framebuffer fb(16, 16);
  interp::DrawCall call;
  call.uniforms = &u;
  call.count = 6;
  call.attribs = {{"p", 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1}}};
  ASSERT_TRUE(interp::draw(p, call, interp::RenderState{}, fb).ok);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      float v = (x + 0.5f) / 8.0f - 1.0f;  // p.x interpolated along x
      EXPECT_EQ(fb.pixel(x, y)[0], v > 0.0f ? 5.0f : 0.0f) << x << "," << y;
    }
}

}  // namespace
}  // namespace fragcheck
