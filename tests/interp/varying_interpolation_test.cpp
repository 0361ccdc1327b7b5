// Varying interpolation in its plane form (interp/pipeline/tile_shader.cpp, interpolate): a
// varying whose three vertices agree arrives as exactly that value at every pixel, under
// perspective (w differing per vertex) and without; one that varies is interpolated between
// its vertex values.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/render.h"

namespace fragcheck {
namespace {

TEST(VaryingInterpolation, AConstantVaryingArrivesExactly) {
  const std::string fs = R"(#version 100
precision highp float;
varying vec2 v_uv;
void main() { gl_FragColor = vec4(v_uv, v_uv.x == 3.0 ? 1.0 : 0.0, v_uv.y == 0.1 ? 1.0 : 0.0); }
)";
  testing::DrawSpec spec;
  spec.width = 37;
  spec.height = 23;
  // One triangle with a different w at each vertex (perspective), odd coordinates, and the
  // same texcoord at all three: (3.0, 0.1).
  spec.positions = {-0.93f, -0.71f, 0.2f, 1.0f, 2.3f, -1.9f, 0.5f, 2.7f, -0.4f, 1.7f, 0.1f, 1.9f};
  spec.texcoords = {3.0f, 0.1f, 3.0f, 0.1f, 3.0f, 0.1f};
  spec.clear = {-1, -1, -1, -1};
  testing::RenderOutput out = testing::render(fs, spec);
  ASSERT_TRUE(out.ok) << out.log;
  int covered = 0;
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      auto p = testing::pixel(out, x, y);
      if (p[3] < 0) continue;  // not covered
      ++covered;
      ASSERT_EQ(p[0], 3.0f) << x << ", " << y;
      ASSERT_EQ(p[1], 0.1f) << x << ", " << y;
      ASSERT_EQ(p[2], 1.0f);
      ASSERT_EQ(p[3], 1.0f);
    }
  EXPECT_GT(covered, 100);
}

TEST(VaryingInterpolation, AVaryingVaryingStaysBetweenItsVertexValues) {
  const std::string fs = R"(#version 100
precision highp float;
varying vec2 v_uv;
void main() { gl_FragColor = vec4(v_uv, 0.0, 1.0); }
)";
  testing::DrawSpec spec;
  spec.width = 29;
  spec.height = 31;
  spec.positions = {-0.93f, -0.71f, 0.2f, 1.0f, 2.3f, -1.9f, 0.5f, 2.7f, -0.4f, 1.7f, 0.1f, 1.9f};
  spec.texcoords = {0.25f, 1.0f, 0.75f, 1.0f, 0.5f, 1.0f};  // v constant, u between 0.25 and 0.75
  spec.clear = {-1, -1, -1, -1};
  testing::RenderOutput out = testing::render(fs, spec);
  ASSERT_TRUE(out.ok) << out.log;
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      auto p = testing::pixel(out, x, y);
      if (p[3] < 0) continue;
      EXPECT_GE(p[0], 0.25f);
      EXPECT_LE(p[0], 0.75f);
      EXPECT_EQ(p[1], 1.0f);
    }
}

}  // namespace
}  // namespace fragcheck
