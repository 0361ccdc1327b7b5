// Cube maps of the exact sampler (reference/texture/sampler_cube.h) against hand-worked values
// of ES 3.0.6 table 3.21 (= ES 2.0.25 table 3.21), per-face s/t, ES3 seamless edges and
// corners vs ES2 per-face clamping, LOD on a face and cube completeness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "reference/texture/sampler_cube.h"

namespace fragcheck::reference {
namespace {

// Face f of size n is constant red = 40 f + 10 unless `numbered`: then texel (i, j) of a 2x2
// face has red = 40 f + 10 (2 j + i) + 5, so face and texel can be read back.
TextureCube cube(int n, bool numbered = false, int levels = 1) {
  TextureCube texture;
  for (int f = 0; f < 6; ++f) {
    for (int l = 0, size = n; l < levels; ++l, size = std::max(1, size / 2)) {
      TextureLevel level{size, size, {}};
      for (int j = 0; j < size; ++j) {
        for (int i = 0; i < size; ++i) {
          const int red = numbered ? 40 * f + 10 * (2 * j + i) + 5 : 40 * f + 10 + l;
          level.rgba8.insert(level.rgba8.end(), {static_cast<uint8_t>(red), 0, 0, 255});
        }
      }
      texture.faces[static_cast<std::size_t>(f)].push_back(level);
    }
  }
  return texture;
}

SamplerState cube_sampler(Filter filter, Wrap wrap = Wrap::kClampToEdge) {
  SamplerState state;
  state.min = filter;
  // The mag filter has no mipmap variants (GL's INVALID_ENUM): its within-level part.
  state.mag = filter == Filter::kLinear || filter == Filter::kLinearMipmapLinear ||
                      filter == Filter::kLinearMipmapNearest
                  ? Filter::kLinear
                  : Filter::kNearest;
  state.s = state.t = state.r = wrap;
  return state;
}

void expect_face(glm::dvec3 r, CubeFace face, double s, double t) {
  const CubeFaceCoord c = select_cube_face(r);
  EXPECT_EQ(c.face, face) << r.x << "," << r.y << "," << r.z;
  EXPECT_NEAR(c.s, s, 1e-15);
  EXPECT_NEAR(c.t, t, 1e-15);
}

TEST(TextureRefCube, FaceSelectionAndStPerTable321) {
  // sc, tc per face: +X (-rz, -ry), -X (rz, -ry), +Y (rx, rz), -Y (rx, -rz), +Z (rx, -ry),
  // -Z (-rx, -ry); s = (sc/|ma| + 1) / 2.
  expect_face({1.0, 0.2, 0.4}, CubeFace::kPositiveX, 0.3, 0.4);
  expect_face({-1.0, 0.2, 0.4}, CubeFace::kNegativeX, 0.7, 0.4);
  expect_face({0.2, 1.0, 0.4}, CubeFace::kPositiveY, 0.6, 0.7);
  expect_face({0.4, -2.0, 0.8}, CubeFace::kNegativeY, 0.6, 0.3);
  expect_face({0.2, 0.4, 1.0}, CubeFace::kPositiveZ, 0.6, 0.3);
  expect_face({0.2, 0.4, -1.0}, CubeFace::kNegativeZ, 0.4, 0.3);
  // Ties: x beats y beats z.
  EXPECT_EQ(select_cube_face({1.0, 1.0, 0.0}).face, CubeFace::kPositiveX);
  EXPECT_EQ(select_cube_face({-1.0, 1.0, 1.0}).face, CubeFace::kNegativeX);
  EXPECT_EQ(select_cube_face({0.0, -1.0, 1.0}).face, CubeFace::kNegativeY);
  EXPECT_THROW(select_cube_face({0.0, 0.0, 0.0}), std::invalid_argument);
}

int read_back(glm::dvec4 c, int* face) {
  const int k = static_cast<int>(std::lround((c.r * 255.0 - 5.0) / 10.0));
  *face = k / 4;
  return k % 4;  // 2 j + i
}

TEST(TextureRefCube, NearestReadsTheSelectedFaceAtSt) {
  const TextureCube texture = cube(2, true);
  for (Api api : {Api::kGles2, Api::kGles3}) {
    int face = -1;
    // +X at s = 0.3, t = 0.4: texel (0, 0).
    EXPECT_EQ(read_back(sample_cube(texture, cube_sampler(Filter::kNearest), api,
                                    {1.0, 0.2, 0.4}, 0.0),
                        &face),
              0);
    EXPECT_EQ(face, 0);
    // +X at s = t = 0.8: texel (1, 1).
    EXPECT_EQ(read_back(sample_cube(texture, cube_sampler(Filter::kNearest), api,
                                    {1.0, -0.6, -0.6}, 0.0),
                        &face),
              3);
    EXPECT_EQ(face, 0);
    // -Y at s = 0.6, t = 0.3: texel (1, 0).
    EXPECT_EQ(read_back(sample_cube(texture, cube_sampler(Filter::kNearest), api,
                                    {0.4, -2.0, 0.8}, 0.0),
                        &face),
              1);
    EXPECT_EQ(face, 3);
    // -Z at s = 0.4, t = 0.3: texel (0, 0).
    EXPECT_EQ(read_back(sample_cube(texture, cube_sampler(Filter::kNearest), api,
                                    {0.2, 0.4, -1.0}, 0.0),
                        &face),
              0);
    EXPECT_EQ(face, 5);
  }
}

TEST(TextureRefCube, Es3SeamlessEdgeVsEs2PerFaceClamp) {
  const TextureCube texture = cube(2);  // +X red 10, +Y 90, +Z 170
  const SamplerState linear = cube_sampler(Filter::kLinear);
  // +X at sc = -0.99: s = 0.005, u = 0.01, i0 = -1 with α = 0.51; t = 1/2 keeps j inside.
  const glm::dvec3 edge(1.0, 0.0, 0.99);
  // ES2: CLAMP_TO_EDGE within +X only.
  EXPECT_NEAR(sample_cube(texture, linear, Api::kGles2, edge, 0.0).r * 255.0, 10.0, 1e-9);
  // ES3: column -1 comes from +Z (the face across +X's s = 0 edge).
  const double alpha = 0.51;
  EXPECT_NEAR(sample_cube(texture, linear, Api::kGles3, edge, 0.0).r * 255.0,
              (1 - alpha) * 170.0 + alpha * 10.0, 1e-9);
  // ES3 ignores the wraps of a cube map: REPEAT changes nothing.
  EXPECT_NEAR(sample_cube(texture, cube_sampler(Filter::kLinear, Wrap::kRepeat), Api::kGles3,
                          edge, 0.0)
                      .r *
                  255.0,
              (1 - alpha) * 170.0 + alpha * 10.0, 1e-9);
  // Corner: i0 = j0 = -1. (0, -1) is on +Y, (-1, 0) on +Z, (0, 0) on +X, and the corner texel
  // is the average of those three.
  const glm::dvec3 corner(1.0, 0.99, 0.99);
  const double a = 0.51, b = 0.51, avg = (90.0 + 170.0 + 10.0) / 3.0;
  EXPECT_NEAR(sample_cube(texture, linear, Api::kGles3, corner, 0.0).r * 255.0,
              (1 - a) * (1 - b) * avg + a * (1 - b) * 90.0 + (1 - a) * b * 170.0 + a * b * 10.0,
              1e-9);
  EXPECT_NEAR(sample_cube(texture, linear, Api::kGles2, corner, 0.0).r * 255.0, 10.0, 1e-9);
}

TEST(TextureRefCube, LodFromDirectionDerivativesOnTheFace) {
  const TextureCube texture = cube(8, false, 4);
  const SamplerState state = cube_sampler(Filter::kLinearMipmapLinear);
  // Face centre of +X: s = (-rz + 1) / 2, so ∂s/∂x = -∂rz/∂x / 2; ∂rz = 0.5 -> 0.25 * 8 = 2.
  EXPECT_DOUBLE_EQ(lambda_base_cube(texture, state, Api::kGles3, {1, 0, 0}, {0, 0, 0.5},
                                    {0, 0, 0}),
                   1.0);
  // Off centre the quotient rule matters: at (1, 0, 0.5), ∂rx = 0.5 moves s by
  // ½ · 0.5 · 0.5 = 0.125 -> 1 texel: λ = 0.
  EXPECT_NEAR(lambda_base_cube(texture, state, Api::kGles3, {1, 0, 0.5}, {0, 0, 0},
                               {0.5, 0, 0}),
              0.0, 1e-15);
  // Level l of face f has red 40 f + 10 + l: λ = 1.5 blends levels 1 and 2 of +X.
  EXPECT_NEAR(sample_cube(texture, state, Api::kGles3, {1, 0.1, 0.2}, 1.5).r * 255.0, 11.5, 1e-9);
}

TEST(TextureRefCube, ShadowCompareBeforeSeamlessFiltering) {
  // 2x2 DEPTH32F faces: +X all 0.25, +Z all 0.75. GREATER with dref 0.5: +X texels pass (1),
  // +Z texels fail (0); at the +X/+Z edge the filtered result is the weight of +X, α = 0.51.
  TextureCube texture;
  for (int f = 0; f < 6; ++f) {
    const float d = f == 4 ? 0.75f : 0.25f;
    texture.faces[static_cast<std::size_t>(f)].push_back(
        TextureLevel{2, 2, {}, Format::kDepth32f, {d, d, d, d}});
  }
  SamplerState s = cube_sampler(Filter::kLinear);
  s.compare = true;
  s.compare_func = CompareFunc::kGreater;
  EXPECT_NEAR(sample_cube(texture, s, Api::kGles3, {1.0, 0.0, 0.99}, 0.0, 0.5).r, 0.51, 1e-9);
  EXPECT_EQ(sample_cube(texture, s, Api::kGles3, {0.0, 0.0, 1.0}, 0.0, 0.5),
            glm::dvec4(0, 0, 0, 1));
}

TEST(TextureRefCube, CubeCompleteness) {
  const SamplerState linear = cube_sampler(Filter::kLinear);
  EXPECT_TRUE(is_complete_cube(cube(2), linear, Api::kGles2));
  TextureCube missing = cube(2);
  missing.faces[3].clear();
  EXPECT_FALSE(is_complete_cube(missing, linear, Api::kGles3));
  EXPECT_EQ(sample_cube(missing, linear, Api::kGles3, {0, -1, 0}, 0.0), glm::dvec4(0, 0, 0, 1));
  TextureCube different = cube(2);
  different.faces[5] = cube(4).faces[5];
  EXPECT_FALSE(is_complete_cube(different, linear, Api::kGles3));
  TextureCube rectangular = cube(2);
  for (auto& face : rectangular.faces) face[0] = TextureLevel{2, 1, {0, 0, 0, 255, 0, 0, 0, 255}};
  EXPECT_FALSE(is_complete_cube(rectangular, linear, Api::kGles3));
  // 3x3 NPOT with mipmaps: not in ES2, fine in ES3 (chain 3, 1).
  const SamplerState mip = cube_sampler(Filter::kNearestMipmapNearest);
  EXPECT_FALSE(is_complete_cube(cube(3, false, 2), mip, Api::kGles2));
  EXPECT_TRUE(is_complete_cube(cube(3, false, 2), mip, Api::kGles3));
  EXPECT_FALSE(is_complete_cube(cube(4, false, 2), mip, Api::kGles3));  // needs 4, 2, 1
}

}  // namespace
}  // namespace fragcheck::reference
