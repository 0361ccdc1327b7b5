// emit-cpp end to end: which functions are generated and why others are not, the header's
// shape, bad input (broken, recursive, too large) giving file:line diagnostics and a
// non-zero exit instead of a header, and codegen/ depending on the IR, not the frontend.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "codegen/header/header_emitter.h"
#include "frontend/frontend.h"
#include "cli/emit_cpp_command.h"

namespace fragcheck {
namespace {

std::string shader_path(const std::string& name) {
  return std::string(FRAGCHECK_SOURCE_DIR) + "/tests/codegen/shaders/" + name;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const ir::FunctionModule* find(const frontend::FunctionsResult& r, const std::string& name) {
  for (const ir::FunctionModule& f : r.functions)
    if (f.name == name) return &f;
  return nullptr;
}

TEST(HeaderEmit, RefusesTexturesDiscardAndStageInterfacesWithAReason) {
  frontend::FunctionsResult r =
      frontend::lower_functions({read(shader_path("refused.frag")), "refused.frag"}, ir::Stage::kFragment, {});
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.functions.size(), 6u) << "main is never a function module";
  EXPECT_EQ(find(r, "lookup")->cannot_generate, "cannot generate: uses texture lookups");
  EXPECT_EQ(find(r, "kill")->cannot_generate, "cannot generate: uses discard");
  EXPECT_EQ(find(r, "varying_reader")->cannot_generate, "cannot generate: reads the stage input 'v_uv'");
  EXPECT_EQ(find(r, "writer")->cannot_generate, "cannot generate: writes the stage output 'o_colour'");
  EXPECT_EQ(find(r, "coord_reader")->cannot_generate, "cannot generate: reads the stage input 'gl_FragCoord'");
  EXPECT_EQ(find(r, "fine")->cannot_generate, "");
  codegen::header::HeaderOptions o;
  o.namespace_name = "refused";
  o.source_name = "refused.frag";
  codegen::header::HeaderResult h = codegen::header::emit_header(r.functions, o);
  EXPECT_EQ(h.generated, 1);
  ASSERT_EQ(h.skipped.size(), 5u);
  EXPECT_EQ(h.skipped[0], "lookup (line 9): cannot generate: uses texture lookups");
  EXPECT_NE(h.text.find("inline float fine([[maybe_unused]] float x)"), std::string::npos) << h.text;
  EXPECT_NE(h.text.find("//   kill (line 10): cannot generate: uses discard"), std::string::npos);
  EXPECT_NE(h.text.find("namespace refused {"), std::string::npos);
  EXPECT_NE(h.text.find("#define FRAGCHECK_GLSL_SCALAR_RUNTIME"), std::string::npos) << "self-contained";
  EXPECT_EQ(h.text.find("#include \"codegen"), std::string::npos) << "self-contained";
}

TEST(HeaderEmit, FunctionModuleInterfaceFollowsTheParameters) {
  frontend::FunctionsResult r =
      frontend::lower_functions({read(shader_path("control.frag")), "control.frag"}, ir::Stage::kFragment, {});
  ASSERT_TRUE(r.ok);
  const ir::FunctionModule* f = find(r, "only_out");  // (float x, out vec2 result, inout int counter)
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->params.size(), 3u);
  EXPECT_EQ(f->params[1].qualifier, ir::FunctionParam::Qualifier::kOut);
  ASSERT_EQ(f->module.inputs.size(), 2u);  // x, counter
  EXPECT_EQ(f->module.inputs[0].name, "x");
  EXPECT_EQ(f->module.inputs[1].name, "counter");
  ASSERT_EQ(f->module.outputs.size(), 2u);  // void: result, counter
  EXPECT_EQ(f->module.outputs[0].name, "result");
  EXPECT_EQ(f->module.outputs[1].name, "counter");
  const ir::FunctionModule* g = find(r, "accumulate");
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(g->module.outputs.size(), 2u);
  EXPECT_EQ(g->module.outputs[0].name, "return");
  EXPECT_EQ(g->module.outputs[1].name, "total");
}

TEST(HeaderEmit, VertexStageFunctionsAreGenerated) {
  const char* vs =
      "#version 300 es\nuniform mat4 u_mvp;\nin vec4 a_position;\n"
      "vec4 project(vec3 p) { return u_mvp * vec4(p, 1.0); }\n"
      "void main() { gl_Position = project(a_position.xyz); }\n";
  frontend::FunctionsResult r = frontend::lower_functions({vs, "project.vert"}, ir::Stage::kVertex, {});
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.functions.size(), 1u);
  EXPECT_EQ(r.functions[0].cannot_generate, "");
  EXPECT_EQ(r.functions[0].module.stage, ir::Stage::kVertex);
  codegen::header::HeaderOptions o;
  o.namespace_name = "vs";
  o.source_name = "project.vert";
  codegen::header::HeaderResult h = codegen::header::emit_header(r.functions, o);
  EXPECT_NE(h.text.find("inline glm::vec4 project([[maybe_unused]] glm::vec3 p, const Uniforms& uniforms)"),
            std::string::npos)
      << h.text;
  EXPECT_NE(h.text.find("  glm::mat4 u_mvp{};"), std::string::npos);
}

TEST(HeaderEmit, BrokenShaderGivesFileLineAndNonZeroExit) {
  frontend::FunctionsResult r =
      frontend::lower_functions({read(shader_path("broken.frag")), "broken.frag"}, ir::Stage::kFragment, {});
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].file, "broken.frag");
  EXPECT_EQ(r.diagnostics[0].line, 5);
  EXPECT_NE(r.diagnostics[0].message.find("undeclared_thing"), std::string::npos);
  cli::EmitCppOptions o;
  o.shader = shader_path("broken.frag");
  o.output = (std::filesystem::temp_directory_path() / "fragcheck_broken_emit.hpp").string();
  std::filesystem::remove(o.output);
  EXPECT_EQ(cli::run_emit_cpp_command(o), 1);
  EXPECT_FALSE(std::filesystem::exists(o.output)) << "no header from a broken shader";
  o.shader = shader_path("does_not_exist.frag");
  EXPECT_EQ(cli::run_emit_cpp_command(o), 2);
  o.shader = shader_path("control.frag");
  o.namespace_name = "not a namespace";
  EXPECT_EQ(cli::run_emit_cpp_command(o), 1);
}

TEST(HeaderEmit, RecursionAndExponentialInliningAreDiagnosedNotCrashes) {
  const char* recursive =
      "#version 300 es\nprecision highp float;\nfloat f(float x);\nfloat g(float x) { return f(x) + 1.0; }\n"
      "float f(float x) { return x > 0.0 ? g(x - 1.0) : 0.0; }\n";
  frontend::FunctionsResult r = frontend::lower_functions({recursive, "rec.frag"}, ir::Stage::kFragment, {});
  EXPECT_FALSE(r.ok);
  bool located = false;
  for (const Diagnostic& d : r.diagnostics)
    located = located || (d.file == "rec.frag" && d.line > 0 && d.message.find("recursive call") != std::string::npos);
  EXPECT_TRUE(located) << (r.diagnostics.empty() ? "" : r.diagnostics[0].str());

  std::string big = "#version 300 es\nprecision highp float;\nfloat f0(float x) { return x * 1.5 + 1.0; }\n";
  for (int k = 1; k < 24; ++k)
    big += "float f" + std::to_string(k) + "(float x) { return f" + std::to_string(k - 1) + "(x) + f" +
           std::to_string(k - 1) + "(x + 1.0); }\n";
  frontend::FunctionsResult b = frontend::lower_functions({big, "big.frag"}, ir::Stage::kFragment, {});
  EXPECT_FALSE(b.ok);
  bool too_large = false;
  for (const Diagnostic& d : b.diagnostics) too_large = too_large || d.message.find("too large") != std::string::npos;
  EXPECT_TRUE(too_large);
}

TEST(HeaderEmit, WritesTheHeaderFileOnlyWhenItChanges) {
  cli::EmitCppOptions o;
  o.shader = shader_path("int_ops.frag");
  o.output = (std::filesystem::temp_directory_path() / "fragcheck_emit_int_ops.hpp").string();
  std::filesystem::remove(o.output);
  ASSERT_EQ(cli::run_emit_cpp_command(o), 0);
  std::string text = read(o.output);
  EXPECT_EQ(text.rfind("// Generated by `fragcheck emit-cpp` from int_ops.frag", 0), 0u);
  EXPECT_NE(text.find("namespace int_ops {"), std::string::npos) << "namespace from the file name";
  auto stamp = std::filesystem::last_write_time(o.output);
  ASSERT_EQ(cli::run_emit_cpp_command(o), 0);
  EXPECT_EQ(std::filesystem::last_write_time(o.output), stamp);
  std::filesystem::remove(o.output);
}

}  // namespace
}  // namespace fragcheck
