// Interpreter throughput at 1024x1024 on the four bench/ shaders, one thread and all threads.
// Reported as Mpixels/s (counter "Mpix/s"). Run: build/fragcheck_bench (bench_main.cpp prints
// the ratios to Mesa measured in the same run).
#include <benchmark/benchmark.h>

#include <thread>

#include "frontend/frontend.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"
#include "bench/bench_scene.h"

namespace {

using namespace fragcheck;

interp::Texture make_texture(const char* fs_name) {
  std::vector<uint8_t> texels = bench::bench_texels();
  interp::Texture t = interp::Texture::from_unorm8(256, 256, 4, texels.data());
  t.sampler.min_filter = interp::Filter::kLinear;
  if (bench::bench_mipmapped(fs_name)) {
    for (const interp::MipImage8& m : interp::generate_mipmaps(texels.data(), 256, 256))
      t.add_level_unorm8(m.width, m.height, m.rgba8.data());
    t.sampler.min_filter = interp::Filter::kLinearMipmapLinear;
  }
  t.sampler.mag_filter = interp::Filter::kLinear;
  return t;
}

void run(benchmark::State& state, const char* fs_name, int threads) {
  frontend::BuildResult b = frontend::build_program({bench::read_bench_file("quad.vert"), "quad.vert"},
                                                    {bench::read_bench_file(fs_name), fs_name},
                                                    frontend::CompileOptions{});
  if (!b.ok()) {
    state.SkipWithError(format_diagnostics(b.diagnostics).c_str());
    return;
  }
  interp::Program prog(std::move(b.vertex), std::move(b.fragment));
  interp::UniformStore u(prog);
  for (const bench::BenchUniform& x : bench::bench_uniforms()) u.set(x.name, x.values);
  interp::Texture tex = make_texture(fs_name);
  interp::DrawCall call;
  call.uniforms = &u;
  call.textures[0] = &tex;
  call.attribs = bench::bench_attributes();
  call.indices = bench::bench_indices();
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
BENCHMARK_CAPTURE(run, phong_trilinear_1thread, "phong_trilinear.frag", 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run, phong_trilinear_allthreads, "phong_trilinear.frag", all_threads())
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

