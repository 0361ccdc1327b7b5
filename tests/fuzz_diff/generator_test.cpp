// fragcheck fuzz-diff's parts: the generator's shaders compile (in both versions, over many
// seeds) and are deterministic; the reducer shrinks a program while a property holds; a
// differential run of the interpreter and the cpp engine finds nothing on generated shaders.
#include <gtest/gtest.h>

#include <filesystem>

#include "frontend/frontend.h"
#include "fuzz_diff/differential.h"
#include "fuzz_diff/generator.h"
#include "fuzz_diff/reducer.h"

namespace fragcheck {
namespace {

using fuzz_diff::GeneratorOptions;
using fuzz_diff::ShaderProgram;

TEST(FuzzDiffGenerator, EveryShaderCompilesAndLinksInBothVersions) {
  int compiled = 0;
  for (int version : {100, 300})
    for (uint64_t seed = 1; seed <= 150; ++seed) {
      GeneratorOptions g;
      g.version = version;
      const ShaderProgram p = fuzz_diff::generate_shader(seed, g);
      const std::string fs = fuzz_diff::print_fragment(p);
      frontend::BuildResult b = frontend::build_program({fuzz_diff::print_vertex(version), "gen.vert"},
                                                        {fs, "gen.frag"}, frontend::CompileOptions{});
      EXPECT_TRUE(b.ok()) << "seed " << seed << " version " << version << "\n"
                          << format_diagnostics(b.diagnostics) << "\n"
                          << fs;
      compiled += b.ok() ? 1 : 0;
    }
  EXPECT_EQ(compiled, 300);
}

TEST(FuzzDiffGenerator, TheSameSeedGivesTheSameShader) {
  GeneratorOptions g;
  EXPECT_EQ(fuzz_diff::print_fragment(fuzz_diff::generate_shader(7, g)),
            fuzz_diff::print_fragment(fuzz_diff::generate_shader(7, g)));
  EXPECT_NE(fuzz_diff::print_fragment(fuzz_diff::generate_shader(7, g)),
            fuzz_diff::print_fragment(fuzz_diff::generate_shader(8, g)));
}

TEST(FuzzDiffReducer, ShrinksWhileThePropertyHolds) {
  // The property: the shader still calls sin. The reduced shader keeps one call and little else.
  GeneratorOptions g;
  ShaderProgram p;
  uint64_t seed = 1;
  for (; seed < 100; ++seed) {
    p = fuzz_diff::generate_shader(seed, g);
    if (fuzz_diff::print_fragment(p).find("sin(") != std::string::npos) break;
  }
  ASSERT_LT(seed, 100u);
  auto holds = [](const ShaderProgram& q) { return fuzz_diff::print_fragment(q).find("sin(") != std::string::npos; };
  fuzz_diff::ReduceStats st;
  const ShaderProgram r = fuzz_diff::reduce(p, holds, 5000, &st);
  EXPECT_TRUE(holds(r));
  EXPECT_GT(st.kept, 0);
  EXPECT_LT(fuzz_diff::print_fragment(r).size(), fuzz_diff::print_fragment(p).size() / 2)
      << fuzz_diff::print_fragment(r);
}

TEST(FuzzDiffDifferential, InterpreterAndCppEngineAgreeWithTheBoundsOnGeneratedShaders) {
  const std::string dir = (std::filesystem::path(::testing::TempDir()) / "fragcheck_fuzz_diff").string();
  fuzz_diff::Differential diff({"interp", "cpp"}, dir);
  std::string error;
  ASSERT_TRUE(diff.ok(&error)) << error;
  int judged = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    GeneratorOptions g;
    g.version = seed % 2 ? 100 : 300;
    const fuzz_diff::Outcome r = diff.run(fuzz_diff::generate_shader(seed, g));
    EXPECT_FALSE(r.disagreement) << "seed " << seed << ": " << r.kind << "\n" << r.detail;
    judged += r.judged ? 1 : 0;
  }
  EXPECT_GT(judged, 0);
}

}  // namespace
}  // namespace fragcheck
