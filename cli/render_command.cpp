// `fragcheck render SCENE -o OUT [--engine interp|cpp] [--threads N]`: draws a scene with an
// evaluator and writes draw buffer 0 (.exr keeps floats, other extensions RGBA8), printing the
// time of each stage.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "base/stopwatch.h"
#include "cli/commands.h"
#include "cli/output.h"
#include "cli/precision_option.h"
#include "codegen/cpp_engine.h"
#include "engines/evaluator_engine.h"
#include "engines/registry.h"
#include "scene/image_io.h"
#include "scene/scene.h"

namespace fragcheck::cli {

namespace {

struct RenderOptions {
  std::string scene, output;
  int threads = 0;
  std::string engine = "interp";
  std::optional<ir::PrecisionPolicy> precision;
  ir::UbPolicy ub = ir::UbPolicy::kWarn;
};

int run_render(const RenderOptions& o) {
  const interp::KernelProvider* kernels = nullptr;
  std::string error;
  if (!engines::evaluator_kernels(o.engine, &kernels, &error)) {
    std::fprintf(stderr, "fragcheck render: %s\n", error.c_str());
    return 1;
  }
  scene::Scene scene;
  Diagnostics diags;
  if (!scene::load_scene(o.scene, &scene, &diags)) {
    print_diagnostics(diags);
    return 1;
  }
  if (o.precision) scene.precision = *o.precision;
  scene.ub = o.ub;
  interp::Framebuffer fb;
  engines::StageTimes t;
  bool ok = engines::render_scene(scene, o.threads, &fb, &t, &diags, kernels);
  print_diagnostics(diags);
  if (!ok) return 1;
  Stopwatch write_time;
  if (!o.output.empty() && !scene::write_image(o.output, fb, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  double write_ms = write_time.ms();
  double px = double(fb.width) * fb.height;
  std::printf("rendered %dx%d  compile %.2f ms  textures %.2f ms  vertex %.2f ms  raster+fragment %.2f ms (%.1f "
              "Mpixels/s)  write %.2f ms\n",
              fb.width, fb.height, t.compile_ms, t.textures_ms, t.vertex_ms, t.fragment_ms,
              t.fragment_ms > 0 ? px / (t.fragment_ms * 1000.0) : 0.0, write_ms);
  if (kernels) {
    codegen::CppEngineStats s = codegen::cpp_engine().stats();
    std::printf("engine cpp: %llu program(s), %llu cold (host compiler %.1f ms), %llu cached; emit %.2f ms, load %.2f "
                "ms, total %.1f ms\n",
                static_cast<unsigned long long>(s.programs), static_cast<unsigned long long>(s.cold), s.compile_ms,
                static_cast<unsigned long long>(s.cached), s.emit_ms, s.load_ms, s.total_ms);
  }
  if (!o.output.empty()) std::printf("wrote %s\n", o.output.c_str());
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "render a scene with the interpreter (or the cpp engine)");
  cmd->add_option("scene", o->scene, "scene JSON file")->required();
  cmd->add_option("-o,--output", o->output, "output image (.png RGBA8, .exr float)");
  cmd->add_option("--threads", o->threads, "threads (0 = one per core)");
  add_precision_option(cmd, &o->precision);
  add_ub_option(cmd, &o->ub);
  cmd->add_option("--engine", o->engine, "evaluator: " + engines::engine_list(engines::is_evaluator))
      ->check(CLI::IsMember(engines::engine_names(engines::is_evaluator)));
  return {cmd, [o] { return run_render(*o); }};
}

}  // namespace fragcheck::cli
