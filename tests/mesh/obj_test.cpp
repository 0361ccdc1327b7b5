#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/generated_geometry.h"
#include "mesh/obj_loader.h"

namespace fragcheck::mesh {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

glm::dvec3 position(const Mesh& m, size_t v) {
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}
glm::dvec3 normal(const Mesh& m, size_t v) {
  return {m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]};
}
glm::dvec2 texcoord(const Mesh& m, size_t v) {
  return {m.texcoords[2 * v], m.texcoords[2 * v + 1]};
}

Mesh parse(const std::string& text) {
  Mesh mesh;
  std::string error;
  EXPECT_TRUE(parse_obj(text, "test.obj", &mesh, &error)) << error;
  return mesh;
}

std::string parse_error(const std::string& text) {
  Mesh mesh;
  std::string error;
  EXPECT_FALSE(parse_obj(text, "test.obj", &mesh, &error)) << text;
  return error;
}

// Consistent sizes and in-range indices: what any successful parse must return.
void expect_well_formed(const Mesh& m) {
  ASSERT_EQ(m.positions.size() % 3, 0u);
  ASSERT_TRUE(m.normals.empty() || m.normals.size() == m.positions.size());
  ASSERT_TRUE(m.texcoords.empty() || m.texcoords.size() / 2 == m.vertex_count());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  ASSERT_LE(m.vertex_count(), kMaxMeshVertices);
  for (uint32_t index : m.indices) ASSERT_LT(index, m.vertex_count());
  for (float x : m.positions) ASSERT_TRUE(std::isfinite(x));
}

// A unit cube with one normal per face and the texcoord square on each face; faces are quads
// listed counter-clockwise seen from outside.
const char* const kCube = R"(# cube
mtllib cube.mtl
o Cube
v -1 -1 -1
v  1 -1 -1
v  1  1 -1
v -1  1 -1
v -1 -1  1
v  1 -1  1
v  1  1  1
v -1  1  1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 -1
vn 0 0 1
vn -1 0 0
vn 1 0 0
vn 0 -1 0
vn 0 1 0
usemtl white
s off
g front_and_back
f 2/1/1 1/2/1 4/3/1 3/4/1
f 5/1/2 6/2/2 7/3/2 8/4/2
g sides
f 1/1/3 5/2/3 8/3/3 4/4/3
f 6/1/4 2/2/4 3/3/4 7/4/4
f 1/1/5 2/2/5 6/3/5 5/4/5
f 8/1/6 7/2/6 3/3/6 4/4/6
)";

TEST(ObjParse, CubeWithTexcoordsAndNormals) {
  const Mesh cube = parse(kCube);
  expect_well_formed(cube);
  EXPECT_EQ(cube.vertex_count(), 24u);  // 6 faces x 4 corners, each a distinct triple
  EXPECT_EQ(cube.indices.size(), 36u);
  ASSERT_EQ(cube.normals.size(), 72u);
  ASSERT_EQ(cube.texcoords.size(), 48u);
  for (size_t t = 0; t < cube.indices.size(); t += 3) {
    const uint32_t a = cube.indices[t], b = cube.indices[t + 1], c = cube.indices[t + 2];
    const glm::dvec3 face =
        glm::cross(position(cube, b) - position(cube, a), position(cube, c) - position(cube, a));
    EXPECT_GT(glm::dot(face, normal(cube, a)), 0) << "triangle " << t / 3;
    EXPECT_EQ(normal(cube, a), normal(cube, b));
    EXPECT_EQ(normal(cube, a), normal(cube, c));
  }
  // First vertex of the file's first face: v 2, vt 1, vn 1.
  EXPECT_EQ(position(cube, 0), glm::dvec3(1, -1, -1));
  EXPECT_EQ(texcoord(cube, 0), glm::dvec2(0, 0));
  EXPECT_EQ(normal(cube, 0), glm::dvec3(0, 0, -1));
}

TEST(ObjParse, QuadIsFannedIntoTwoTriangles) {
  const Mesh quad = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  expect_well_formed(quad);
  EXPECT_EQ(quad.vertex_count(), 4u);
  EXPECT_EQ(quad.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_TRUE(quad.normals.empty());
  EXPECT_TRUE(quad.texcoords.empty());
}

TEST(ObjParse, PentagonFan) {
  const Mesh pentagon = parse("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5");
  EXPECT_EQ(pentagon.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
}

TEST(ObjParse, NegativeIndicesAreRelativeToTheFaceLine) {
  const Mesh mesh = parse(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
      "v 5 0 0\nv 6 0 0\nv 5 1 0\nf -3 -2 -1\nf 1 -3 3\n");
  expect_well_formed(mesh);
  EXPECT_EQ(mesh.vertex_count(), 6u);
  EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 0, 3, 2}));
  EXPECT_EQ(position(mesh, 3), glm::dvec3(5, 0, 0));
}

TEST(ObjParse, NegativeTexcoordAndNormalIndices) {
  const Mesh mesh = parse(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.5\nvt 0.75 1\nvn 0 0 1\nvn 0 1 0\n"
      "f -3/-2/-1 -2/-1/-2 -1/-2/-1\n");
  ASSERT_EQ(mesh.vertex_count(), 3u);
  EXPECT_EQ(texcoord(mesh, 0), glm::dvec2(0.25, 0.5));
  EXPECT_EQ(texcoord(mesh, 1), glm::dvec2(0.75, 1));
  EXPECT_EQ(normal(mesh, 0), glm::dvec3(0, 1, 0));
  EXPECT_EQ(normal(mesh, 1), glm::dvec3(0, 0, 1));
}

TEST(ObjParse, PositionAndNormalWithoutTexcoord) {
  const Mesh mesh = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
  expect_well_formed(mesh);
  EXPECT_TRUE(mesh.texcoords.empty());
  ASSERT_EQ(mesh.normals.size(), 9u);
  for (size_t v = 0; v < 3; ++v) EXPECT_EQ(normal(mesh, v), glm::dvec3(0, 0, 1));
}

TEST(ObjParse, PositionAndTexcoordWithoutNormal) {
  const Mesh mesh = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5\nvt 1 1 0\nf 1/1 2/2 3/1\n");
  expect_well_formed(mesh);
  EXPECT_TRUE(mesh.normals.empty());
  EXPECT_EQ(texcoord(mesh, 0), glm::dvec2(0.5, 0));  // v defaults to 0
  EXPECT_EQ(texcoord(mesh, 1), glm::dvec2(1, 1));
}

TEST(ObjParse, SharedTriplesBecomeOneVertex) {
  const Mesh mesh = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\nf 3 4 1\n");
  EXPECT_EQ(mesh.vertex_count(), 4u);
  EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 2, 3, 0}));
  // Same position with different texcoords stays two vertices.
  const Mesh split =
      parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 1\nf 1/1 2/1 3/1\nf 1/2 3/2 2/2\n");
  EXPECT_EQ(split.vertex_count(), 6u);
}

TEST(ObjParse, LineEndingsCommentsAndIgnoredStatements) {
  const std::string text =
      "# header\r\n"
      "\r\n"
      "mtllib a.mtl\r\n"
      "o thing\r"  // old Mac line end
      "g group\n"
      "  v 0 0 0   # trailing comment\n"
      "\tv\t1\t0\t0\n"
      "v 0 1 0 1.0\n"          // w, ignored
      "v 1 1 0 0.5 0.5 0.5\n"  // vertex colour, ignored
      "s 1\n"
      "usemtl red\n"
      "l 1 2\n"
      "p 1\n"
      "curv 0 1 1 2\n"  // unknown to this loader: skipped
      "vp 0.5\n"
      "f 1 2 3\r\n"
      "f 4 3 2";  // no final newline
  const Mesh mesh = parse(text);
  expect_well_formed(mesh);
  EXPECT_EQ(mesh.vertex_count(), 4u);
  EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 3, 2, 1}));
  EXPECT_EQ(position(mesh, 3), glm::dvec3(1, 1, 0));
}

TEST(ObjParse, NumberForms) {
  const Mesh mesh = parse("v +1.5 -2e-1 3E+2\nv .5 -0 1.\nv 1e-30 0 0\nf 1 2 3\n");
  EXPECT_EQ(position(mesh, 0), glm::dvec3(1.5, -0.2f, 300));
  EXPECT_EQ(position(mesh, 1), glm::dvec3(0.5, 0, 1));
  EXPECT_EQ(mesh.positions[6], 1e-30f);
}

struct ErrorCase {
  const char* text;
  const char* location;  // "test.obj:N: error: "
  const char* message;   // a part of the message
};

TEST(ObjError, EachErrorNamesItsLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";  // lines 1-3
  const std::vector<ErrorCase> cases = {
      {"f 0 1 2\n", "test.obj:4: error: ", "position index 0 in '0' is invalid"},
      {"f 1 2 4\n",
       "test.obj:4: error: ", "position index 4 in '4' is out of range (3 defined above)"},
      {"f -4 -2 -1\n", "test.obj:4: error: ", "position index -4 in '-4' is out of range"},
      {"f 1 2 3 4\nv 1 1 0\n", "test.obj:4: error: ", "position index 4"},  // forward reference
      {"vt 0 0\nf 1/1 2/2 3/1\n", "test.obj:5: error: ", "texture coordinate index 2 in '2/2'"},
      {"vn 0 0 1\nf 1//1 2//0 3//1\n", "test.obj:5: error: ", "normal index 0"},
      {"f 1 2\n", "test.obj:4: error: ", "face has 2 vertices; at least 3 are needed"},
      {"f\n", "test.obj:4: error: ", "face has 0 vertices"},
      {"v 1 2 x\n", "test.obj:4: error: ", "malformed number 'x'"},
      {"v 1 2 3.0.0\n", "test.obj:4: error: ", "malformed number '3.0.0'"},
      {"v 1 2\n", "test.obj:4: error: ", "v: expected at least 3 values, got 2"},
      {"v 1 2 3 4 5 6 7 8\n", "test.obj:4: error: ", "v: too many values"},
      {"vn 0 0 1 0\n", "test.obj:4: error: ", "vn: too many values"},
      {"vt\n", "test.obj:4: error: ", "vt: expected at least 1 values, got 0"},
      {"v nan 0 0\n", "test.obj:4: error: ", "number 'nan' is not a finite float"},
      {"v 0 -inf 0\n", "test.obj:4: error: ", "number '-inf' is not a finite float"},
      {"vn 0 0 1e39\n", "test.obj:4: error: ", "number '1e39' is not a finite float"},
      {"v 0 0 1e400\n", "test.obj:4: error: ", "number '1e400' is out of range"},
      {"f 1/ 2/ 3/\n", "test.obj:4: error: ", "malformed face vertex '1/'"},
      {"f 1/1/1/1 2 3\n", "test.obj:4: error: ", "malformed face vertex '1/1/1/1'"},
      {"f //1 2 3\n", "test.obj:4: error: ", "malformed face vertex '//1'"},
      {"f 1.5 2 3\n", "test.obj:4: error: ", "malformed face vertex '1.5'"},
      {"f 1 2 99999999999999999999999\n", "test.obj:4: error: ", "malformed face vertex"},
      {"vt 0 0\nf 1/1 2/1 3/1\n\nf 1 2 3\n", "test.obj:7: error: ",
       "mixed face attributes: '1' has the form v but the first face (line 5) uses v/vt"},
      {"vn 0 0 1\nf 1//1 2 3\n",
       "test.obj:5: error: ", "'2' has the form v but the first face (line 5) uses v//vn"},
      {"# only vertices\n", "test.obj: error: ", "no faces"},
  };
  for (const ErrorCase& c : cases) {
    const std::string error = parse_error(tri + c.text);
    EXPECT_THAT(error, StartsWith(c.location)) << c.text;
    EXPECT_THAT(error, HasSubstr(c.message)) << c.text;
  }
  EXPECT_EQ(parse_error(""), "test.obj: error: no faces (f statements)");
}

TEST(ObjError, LineNumbersCountEveryLineEnding) {
  EXPECT_THAT(parse_error("v 0 0 0\r\nv 1 0 0\rv 0 1 0\n\r\n# c\nf 1 2 5\n"),
              StartsWith("test.obj:6: error: "));
}

TEST(ObjError, HostileTokensAreQuotedSafely) {
  const std::string error = parse_error("v 1 2 \x01\x7f" + std::string(100, 'z') + "\n");
  EXPECT_THAT(error, HasSubstr("malformed number '??zzzz"));
  EXPECT_THAT(error, HasSubstr("...'"));
  EXPECT_LT(error.size(), 120u);
}

TEST(ObjError, TextLargerThanTheLimitIsRefusedUnread) {
  // An untouched anonymous mapping: the pages read as zeros but are never backed by memory.
  const size_t bytes = kMaxObjBytes + 1;
  void* memory =
      mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  ASSERT_NE(memory, MAP_FAILED);
  Mesh mesh;
  std::string error;
  EXPECT_FALSE(parse_obj(std::string_view(static_cast<const char*>(memory), bytes), "big.obj",
                         &mesh, &error));
  EXPECT_EQ(error, "big.obj: error: file is larger than 256 MiB");
  munmap(memory, bytes);
}

class ObjFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::path(::testing::TempDir()) /
                 ("fragcheck_obj_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (directory_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path directory_;
};

TEST_F(ObjFileTest, LoadsAFile) {
  const std::string path = write("cube.obj", kCube);
  Mesh mesh;
  std::string error;
  ASSERT_TRUE(load_obj(path, &mesh, &error)) << error;
  EXPECT_EQ(mesh.vertex_count(), 24u);
}

TEST_F(ObjFileTest, ErrorsNameThePath) {
  const std::string path = write("bad.obj", "v 0 0 0\nf 1 1 2\n");
  Mesh mesh;
  std::string error;
  EXPECT_FALSE(load_obj(path, &mesh, &error));
  EXPECT_THAT(error, StartsWith(path + ":2: error: position index 2"));
  EXPECT_FALSE(load_obj((directory_ / "missing.obj").string(), &mesh, &error));
  EXPECT_THAT(error, HasSubstr("missing.obj: error: cannot open"));
  EXPECT_FALSE(load_obj(directory_.string(), &mesh, &error));
  EXPECT_THAT(error, HasSubstr("not a regular file"));
}

TEST_F(ObjFileTest, FileLargerThanTheLimitIsRefusedUnread) {
  const std::string path = write("huge.obj", "");
  std::filesystem::resize_file(path, kMaxObjBytes + 1);  // sparse: no disk space used
  Mesh mesh;
  std::string error;
  EXPECT_FALSE(load_obj(path, &mesh, &error));
  EXPECT_EQ(error, path + ": error: file is larger than 256 MiB");
}

TEST(ObjSmoothNormals, OctahedronVerticesPointAlongTheAxes) {
  Mesh mesh = parse(
      "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
      "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n");
  ASSERT_TRUE(mesh.normals.empty());
  compute_smooth_normals(mesh);
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NEAR(glm::length(normal(mesh, v) - position(mesh, v)), 0, 1e-7) << v;
  }
}

TEST(ObjSmoothNormals, WeightsByArea) {
  // Both triangles share the origin: one of area 2 facing +Z, one of area 1/2 facing +Y.
  Mesh mesh = parse("v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 0 1\nv 1 0 0\nf 1 2 3\nf 1 4 5\n");
  compute_smooth_normals(mesh);
  const glm::dvec3 expected = glm::normalize(glm::dvec3(0, 1, 4));
  EXPECT_NEAR(glm::length(normal(mesh, 0) - expected), 0, 1e-7);
  EXPECT_EQ(normal(mesh, 1), glm::dvec3(0, 0, 1));
  EXPECT_EQ(normal(mesh, 3), glm::dvec3(0, 1, 0));
}

TEST(ObjSmoothNormals, DegenerateAndUnusedVerticesGetPlusZ) {
  Mesh mesh;
  // Vertices 0-2 are collinear, vertex 3 is in no triangle.
  mesh.positions = {0, 0, 0, 1, 1, 1, 2, 2, 2, 5, 5, 5};
  mesh.indices = {0, 1, 2, 0, 1, 77};  // the second triangle is out of range: ignored
  compute_smooth_normals(mesh);
  ASSERT_EQ(mesh.normals.size(), 12u);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) EXPECT_EQ(normal(mesh, v), glm::dvec3(0, 0, 1));
}

TEST(ObjSmoothNormals, CoincidentVerticesShareOneNormal) {
  // A strip folded along x = 1: quad A flat (normal +Z), quad B sloping down (normal
  // (1, 0, 1)/sqrt 2). The fold's vertices are split by texcoords, yet both copies must get
  // the area-weighted normal of all four triangles around the position.
  Mesh mesh = parse(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 -1\nv 2 1 -1\nvt 0 0\nvt 1 1\n"
      "f 1/1 2/1 3/1 4/1\nf 2/2 5/2 6/2 3/2\n");
  ASSERT_EQ(mesh.vertex_count(), 8u);
  compute_smooth_normals(mesh);
  // Output order is first use: 1/1 2/1 3/1 4/1 2/2 5/2 6/2 3/2.
  EXPECT_EQ(normal(mesh, 1), normal(mesh, 4));
  EXPECT_EQ(normal(mesh, 2), normal(mesh, 7));
  // (1,0,0) touches one triangle of A (cross (0,0,1)) and both of B (each (1,0,1)).
  EXPECT_NEAR(glm::length(normal(mesh, 1) - glm::normalize(glm::dvec3(2, 0, 3))), 0, 1e-7);
  // (1,1,0) touches both triangles of A and one of B.
  EXPECT_NEAR(glm::length(normal(mesh, 2) - glm::normalize(glm::dvec3(1, 0, 3))), 0, 1e-7);
  EXPECT_EQ(normal(mesh, 0), glm::dvec3(0, 0, 1));
}

TEST(ObjSmoothNormals, MatchTheAnalyticSphere) {
  Mesh mesh;
  std::string error;
  ASSERT_TRUE(make_uv_sphere(1.0f, 64, 32, &mesh, &error)) << error;
  const std::vector<float> analytic = mesh.normals;
  mesh.normals.clear();
  compute_smooth_normals(mesh);
  // Area weighting tilts the normals next to a pole towards the wider cells on their far side
  // by a fraction of the stack angle; the welded poles themselves are exact.
  const double stack_angle = std::numbers::pi / 32;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const glm::dvec3 expected(analytic[3 * v], analytic[3 * v + 1], analytic[3 * v + 2]);
    const double angle = std::acos(std::min(1.0, glm::dot(normal(mesh, v), expected)));
    const bool pole = std::abs(expected.y) == 1.0;
    EXPECT_LE(angle, pole ? 1e-7 : 0.25 * stack_angle) << v;
  }
}

// Random bytes, OBJ-flavoured random text, truncations and line shuffles: every input must
// either parse into a well-formed mesh or fail with a diagnostic naming the file.
void expect_survives(const std::string& text) {
  Mesh mesh;
  std::string error;
  if (parse_obj(text, "fuzz.obj", &mesh, &error)) {
    expect_well_formed(mesh);
  } else {
    EXPECT_THAT(error, StartsWith("fuzz.obj")) << error;
  }
}

TEST(ObjRobustness, RandomBytes) {
  std::mt19937 random(12345);
  for (int round = 0; round < 3000; ++round) {
    std::string text(random() % 512, '\0');
    for (char& c : text) c = char(random() & 0xFF);
    expect_survives(text);
  }
}

TEST(ObjRobustness, RandomObjLikeText) {
  const std::vector<std::string> keywords = {"v", "vt", "vn", "f", "f",  "f",
                                             "g", "#",  "",   "s", "vx", "\t"};
  const std::vector<std::string> tokens = {"1",
                                           "2",
                                           "3",
                                           "-1",
                                           "-3",
                                           "0",
                                           "4",
                                           "1/1",
                                           "2/1",
                                           "3/1",
                                           "1//1",
                                           "2//1",
                                           "1/1/1",
                                           "3/1/1",
                                           "-1/-1/-1",
                                           "0.5",
                                           "-2e3",
                                           "nan",
                                           "inf",
                                           "1e39",
                                           "1e400",
                                           "x",
                                           "/",
                                           "//",
                                           "1/",
                                           "1/1/1/1",
                                           "99999999999",
                                           "-99999999999",
                                           "+1",
                                           "+-1",
                                           ".",
                                           "e5",
                                           std::string(1, '\0'),
                                           "\xff",
                                           "#"};
  const std::vector<std::string> ends = {"\n", "\r\n", "\r", " \n", "\t\r\n"};
  std::mt19937 random(777);
  int successes = 0;
  for (int round = 0; round < 5000; ++round) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
    const int lines = int(random() % 6);
    for (int line = 0; line < lines; ++line) {
      text += keywords[random() % keywords.size()];
      const int count = int(random() % 6);
      for (int k = 0; k < count; ++k) text += " " + tokens[random() % tokens.size()];
      text += ends[random() % ends.size()];
    }
    if (random() % 2) text += "f 1 2 3\n";
    Mesh mesh;
    std::string error;
    if (parse_obj(text, "fuzz.obj", &mesh, &error)) ++successes;
    expect_survives(text);
  }
  EXPECT_GT(successes, 100);  // the generator reaches the success path too
}

TEST(ObjRobustness, TruncatedAndShuffledFiles) {
  const std::string cube = kCube;
  for (size_t length = 0; length <= cube.size(); ++length) expect_survives(cube.substr(0, length));
  std::vector<std::string> lines;
  for (size_t pos = 0; pos < cube.size();) {
    const size_t end = cube.find('\n', pos);
    lines.push_back(cube.substr(pos, end - pos));
    pos = end + 1;
  }
  std::mt19937 random(99);
  for (int round = 0; round < 500; ++round) {
    std::shuffle(lines.begin(), lines.end(), random);
    std::string text;
    for (const std::string& line : lines) {
      // Cut some lines short mid-token.
      text += (random() % 4 == 0) ? line.substr(0, random() % (line.size() + 1)) : line;
      text += '\n';
    }
    expect_survives(text);
  }
}

}  // namespace
}  // namespace fragcheck::mesh
