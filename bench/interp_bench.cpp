// Interpreter throughput at 1024x1024 on the three bench/ shaders, one thread and all threads.
// Reported as Mpixels/s (counter "Mpix/s"). Run: build/fragcheck_bench
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "frontend/frontend.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace {

using namespace fragcheck;

std::string read(const std::string& name) {
  std::ifstream in(std::string(FRAGCHECK_SOURCE_DIR) + "/bench/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

interp::Texture2D make_texture() {
  std::vector<uint8_t> texels(256 * 256 * 4);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      uint8_t* p = &texels[(size_t(y) * 256 + x) * 4];
      bool odd = ((x / 16) ^ (y / 16)) & 1;
      p[0] = uint8_t(odd ? 230 : 40 + x / 2);
      p[1] = uint8_t(odd ? 120 : 90);
      p[2] = uint8_t(odd ? 40 : 200 - y / 2);
      p[3] = 255;
    }
  interp::Texture2D t = interp::Texture2D::from_unorm8(256, 256, 4, texels.data());
  t.sampler.min_filter = interp::Filter::kLinear;
  t.sampler.mag_filter = interp::Filter::kLinear;
  return t;
}

void run(benchmark::State& state, const char* fs_name, int threads) {
  frontend::BuildResult b = frontend::build_program({read("quad.vert"), "quad.vert"},
                                                    {read(fs_name), fs_name}, frontend::CompileOptions{});
  if (!b.ok()) {
    state.SkipWithError(format_diagnostics(b.diagnostics).c_str());
    return;
  }
  interp::Program prog(std::move(b.vertex), std::move(b.fragment));
  interp::UniformStore u(prog);
  u.set("color", {0.2, 0.4, 0.6, 1.0});
  u.set("light_pos", {0.5, 0.8, 2.0});
  u.set("eye_pos", {0.0, 0.0, 3.0});
  u.set("ka", {0.05, 0.05, 0.08});
  u.set("kd", {0.6, 0.5, 0.4});
  u.set("ks", {0.5, 0.5, 0.5});
  u.set("light_color", {1.0, 0.95, 0.9});
  u.set("tex", {0});
  interp::Texture2D tex = make_texture();
  interp::DrawCall call;
  call.uniforms = &u;
  call.textures[0] = &tex;
  call.attribs = {
      {"position", 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1}},
      {"normal", 3, {-0.6f, -0.6f, 0.5f, 0.6f, -0.6f, 0.5f, -0.6f, 0.6f, 0.5f, 0.6f, 0.6f, 0.5f}},
      {"texcoord", 2, {0, 0, 1, 0, 0, 1, 1, 1}},
  };
  call.indices = {0, 1, 2, 2, 1, 3};
  call.count = 6;
  interp::Framebuffer fb(1024, 1024);
  interp::RenderState rs;
  rs.threads = threads;
  for (auto _ : state) {
    interp::DrawResult r = interp::draw(prog, call, rs, fb);
    if (!r.ok) {
      state.SkipWithError(format_diagnostics(r.diagnostics).c_str());
      return;
    }
    benchmark::DoNotOptimize(fb.color[0].data());
  }
  state.counters["Mpix/s"] =
      benchmark::Counter(double(state.iterations()) * 1024 * 1024 / 1e6, benchmark::Counter::kIsRate);
}

int all_threads() { return int(std::max(1u, std::thread::hardware_concurrency())); }

}  // namespace

BENCHMARK_CAPTURE(run, flat_1thread, "flat.frag", 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run, flat_allthreads, "flat.frag", all_threads())->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run, phong_1thread, "phong.frag", 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run, phong_allthreads, "phong.frag", all_threads())->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run, phong_tex_1thread, "phong_tex.frag", 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run, phong_tex_allthreads, "phong_tex.frag", all_threads())->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
