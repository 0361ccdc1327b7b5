// A Program moved (into an optional, a vector, a return value) keeps compiled stages that
// point at its own modules: the cpp engine's emitter reads them through CompiledStage::module.
#include <gtest/gtest.h>

#include <optional>

#include "frontend/frontend.h"
#include "interp/compiled_stage.h"
#include "interp/program.h"

namespace fragcheck {
namespace {

interp::Program build() {
  frontend::BuildResult b = frontend::build_program(
      frontend::ShaderSource{"attribute vec4 p; void main() { gl_Position = p; }", "m.vert"},
      frontend::ShaderSource{"precision mediump float; void main() { gl_FragColor = vec4(1.0); }", "m.frag"},
      frontend::CompileOptions{});
  EXPECT_TRUE(b.ok());
  return interp::Program(std::move(b.vertex), std::move(b.fragment));
}

TEST(ProgramMove, CompiledStagesFollowTheirModules) {
  std::optional<interp::Program> moved(build());
  EXPECT_EQ(moved->compiled_vertex().module, &moved->vertex());
  EXPECT_EQ(moved->compiled_fragment().module, &moved->fragment());
  interp::Program assigned = build();
  assigned = std::move(*moved);
  EXPECT_EQ(assigned.compiled_vertex().module, &assigned.vertex());
  EXPECT_EQ(assigned.compiled_fragment().module, &assigned.fragment());
}

}  // namespace
}  // namespace fragcheck
