// The fragcheck command line: ir, render, test, compare, emit-cpp.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "base/check.h"
#include "base/stopwatch.h"
#include "codegen/cpp_engine.h"
#include "frontend/frontend.h"
#include "harness/compare_command.h"
#include "harness/emit_cpp_command.h"
#include "scene/image_io.h"
#include "harness/engines.h"
#include "scene/scene.h"
#include "harness/test_command.h"
#include "ir/print.h"

using namespace fragcheck;

namespace {

void print_diags(const Diagnostics& d) {
  for (const Diagnostic& x : d) std::fprintf(stderr, "%s\n", x.str().c_str());
}

int cmd_ir(const std::string& file, const std::string& stage_name, bool no_opt) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "%s: error: cannot read file\n", file.c_str());
    return 2;
  }
  std::ostringstream s;
  s << in.rdbuf();
  ir::Stage stage = ir::Stage::kFragment;
  if (stage_name == "vertex" || (stage_name.empty() && (file.size() > 5 && file.substr(file.size() - 5) == ".vert")))
    stage = ir::Stage::kVertex;
  frontend::CompileOptions opts;
  opts.optimize = !no_opt;
  frontend::StageResult r = frontend::compile_stage({s.str(), file}, stage, opts);
  print_diags(r.diagnostics);
  if (!r.ok) return 1;
  std::fputs(ir::print_module(r.module).c_str(), stdout);
  return 0;
}

int cmd_render(const std::string& scene_path, const std::string& out, int threads, const std::string& engine) {
  scene::Scene scene;
  Diagnostics diags;
  if (!scene::load_scene(scene_path, &scene, &diags)) {
    print_diags(diags);
    return 1;
  }
  interp::Framebuffer fb;
  harness::StageTimes t;
  const codegen::CppKernelProvider* cpp = engine == "cpp" ? &codegen::cpp_engine() : nullptr;
  bool ok = harness::render_scene(scene, threads, &fb, &t, &diags, cpp);
  print_diags(diags);
  if (!ok) return 1;
  std::string err;
  Stopwatch t0;
  if (!out.empty() && !scene::write_image(out, fb, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  double write_ms = t0.ms();
  double px = double(fb.width) * fb.height;
  std::printf("rendered %dx%d  compile %.2f ms  textures %.2f ms  vertex %.2f ms  raster+fragment %.2f ms (%.1f Mpixels/s)  write %.2f ms\n",
              fb.width, fb.height, t.compile_ms, t.textures_ms, t.vertex_ms, t.fragment_ms,
              t.fragment_ms > 0 ? px / (t.fragment_ms * 1000.0) : 0.0, write_ms);
  if (cpp) {
    codegen::CppEngineStats s = cpp->stats();
    std::printf("engine cpp: %llu program(s), %llu cold (host compiler %.1f ms), %llu cached; emit %.2f ms, load %.2f ms, "
                "total %.1f ms\n",
                static_cast<unsigned long long>(s.programs), static_cast<unsigned long long>(s.cold), s.compile_ms,
                static_cast<unsigned long long>(s.cached), s.emit_ms, s.load_ms, s.total_ms);
  }
  if (!out.empty()) std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fragcheck: GLSL ES reference evaluator and test harness"};
  app.require_subcommand(1);

  std::string ir_file, ir_stage;
  bool ir_no_opt = false;
  auto* ir_cmd = app.add_subcommand("ir", "print a shader's IR after passes");
  ir_cmd->add_option("file", ir_file, "shader file (.vert = vertex, else fragment)")->required();
  ir_cmd->add_option("--stage", ir_stage, "vertex or fragment")->check(CLI::IsMember({"vertex", "fragment"}));
  ir_cmd->add_flag("--no-opt", ir_no_opt, "skip constant folding and DCE");

  std::string scene_path, out_path;
  int threads = 0;
  auto* render_cmd = app.add_subcommand("render", "render a scene with the interpreter");
  render_cmd->add_option("scene", scene_path, "scene JSON file")->required();
  render_cmd->add_option("-o,--output", out_path, "output image (.png RGBA8, .exr float)");
  render_cmd->add_option("--threads", threads, "threads (0 = one per core)");
  std::string render_engine = "interp";
  render_cmd->add_option("--engine", render_engine, "interp, or cpp: the stages compiled to C++ by the host compiler")
      ->check(CLI::IsMember({"interp", "cpp"}));

  harness::TestOptions topts;
  auto* test_cmd = app.add_subcommand("test", "run dEQP .test, piglit .shader_test and texture case .json files");
  test_cmd->add_option("files", topts.files, "test files")->required();
  test_cmd->add_option("--junit", topts.junit, "write a JUnit XML report");
  test_cmd->add_option("--expected-failures", topts.expected_fail, "list of expected failures with reasons");
  test_cmd->add_flag("-v,--verbose", topts.verbose, "print every case");
  test_cmd->add_option("--threads", topts.threads, "renderer threads per draw");
  test_cmd->add_option("--results", topts.results, "texture cases: write the per-case engine table (.md or .json)");
  test_cmd->add_option("--mesa-timeout", topts.mesa_timeout_s, "texture cases: seconds before a Mesa render is killed");
  test_cmd->add_option("--engine", topts.engine, "interp, or cpp: the stages compiled to C++ by the host compiler")
      ->check(CLI::IsMember({"interp", "cpp"}));

  harness::CompareOptions copts;
  std::string engines_csv;
  auto* compare_cmd = app.add_subcommand("compare", "render a scene on several engines and compare them");
  compare_cmd->add_option("scene", copts.scene, "scene JSON file")->required();
  compare_cmd->add_option("--engines", engines_csv,
                          "comma-separated: interp, cpp, mesa-llvmpipe, mesa-llvmpipe-exact, mesa-softpipe, phong, "
                          "phong-raycast (default: all that apply)");
  compare_cmd->add_option("--against", copts.against, "reference engine (default: phong, else mesa-softpipe)");
  compare_cmd->add_option("--out", copts.out_dir, "directory for images, report.json and error_vs_time.svg");
  compare_cmd->add_option("--threads", copts.threads, "interpreter threads (0 = one per core)");
  compare_cmd->add_option("--sweep", copts.sweep, "tessellation=8,16,32,...: error against cost per tessellation");
  compare_cmd->add_option("--mesa-timeout", copts.mesa_timeout_s, "seconds before a Mesa render is killed");
  compare_cmd->add_flag("--strict", copts.strict, "exit 1 when an engine exceeds the tolerance");

  harness::EmitCppOptions eopts;
  auto* emit_cmd = app.add_subcommand("emit-cpp", "write a C++/GLM header of the shader's functions for unit tests");
  emit_cmd->add_option("file", eopts.shader, "shader or shader library file")->required();
  emit_cmd->add_option("-o,--output", eopts.output, "header to write (default: standard output)");
  emit_cmd->add_option("--namespace", eopts.namespace_name, "C++ namespace (default: the file's name)");
  emit_cmd->add_option("--stage", eopts.stage, "vertex or fragment")->check(CLI::IsMember({"vertex", "fragment"}));
  emit_cmd->add_flag("--entry-table", eopts.entry_table, "also emit word-level entry points (differential tests)");

  CLI11_PARSE(app, argc, argv);
  if (!engines_csv.empty()) {
    std::stringstream ss(engines_csv);
    for (std::string e; std::getline(ss, e, ',');)
      if (!e.empty()) copts.engines.push_back(e);
  }
  try {
    if (*ir_cmd) return cmd_ir(ir_file, ir_stage, ir_no_opt);
    if (*render_cmd) return cmd_render(scene_path, out_path, threads, render_engine);
    if (*test_cmd) return harness::run_test_command(topts);
    if (*compare_cmd) return harness::run_compare_command(copts);
    if (*emit_cmd) return harness::run_emit_cpp_command(eopts);
  } catch (const InternalError& e) {
    std::fprintf(stderr, "fragcheck: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fragcheck: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
