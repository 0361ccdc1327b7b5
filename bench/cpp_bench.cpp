// The cpp engine's throughput (codegen/: the stages compiled to C++) at 1024x1024 on the
// bench/ shaders, one thread, next to interp_bench.cpp's interpreter rows in the same run.
// The kernels are built (or found in the cache) before timing starts. Counter "Mpix/s".
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "bench/bench_scene.h"
#include "codegen/cpp_engine.h"
#include "frontend/frontend.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace {

using namespace fragcheck;

void run_cpp(benchmark::State& state, const char* fs_name) {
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
  std::vector<uint8_t> texels = bench::bench_texels();
  interp::Texture tex = interp::Texture::from_unorm8(256, 256, 4, texels.data());
  tex.sampler.min_filter = interp::Filter::kLinear;
  if (bench::bench_mipmapped(fs_name)) {
    for (const interp::MipImage8& m : interp::generate_mipmaps(texels.data(), 256, 256))
      tex.add_level_unorm8(m.width, m.height, m.rgba8.data());
    tex.sampler.min_filter = interp::Filter::kLinearMipmapLinear;
  }
  tex.sampler.mag_filter = interp::Filter::kLinear;
  interp::DrawCall call;
  call.uniforms = &u;
  call.textures[0] = &tex;
  call.attribs = bench::bench_attributes();
  call.indices = bench::bench_indices();
  call.count = 6;
  interp::Framebuffer fb(1024, 1024);
  interp::RenderState rs;
  rs.threads = 1;
  rs.kernels = &codegen::cpp_engine();
  interp::DrawResult warm = interp::draw(prog, call, rs, fb);  // compile or load outside the timing
  if (!warm.ok) {
    state.SkipWithError(format_diagnostics(warm.diagnostics).c_str());
    return;
  }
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

/// Cold compile latency of a program: emit, host compiler, load, each time into a fresh cache.
void compile_cold(benchmark::State& state, const char* fs_name) {
  frontend::BuildResult b = frontend::build_program({bench::read_bench_file("quad.vert"), "quad.vert"},
                                                    {bench::read_bench_file(fs_name), fs_name},
                                                    frontend::CompileOptions{});
  if (!b.ok()) {
    state.SkipWithError(format_diagnostics(b.diagnostics).c_str());
    return;
  }
  interp::Program prog(std::move(b.vertex), std::move(b.fragment));
  std::string dir = (std::filesystem::temp_directory_path() / ("fragcheck-bench-cold-" + std::to_string(getpid()))).string();
  static int n = 0;  // a new cache directory every iteration of every repetition: always cold
  for (auto _ : state) {
    codegen::CppKernelProvider p(codegen::HostCompilerOptions{"", dir + "/" + std::to_string(n++), 120});
    interp::StageKernels k;
    std::string why;
    if (!p.kernels_for(prog, &k, &why)) {
      state.SkipWithError(why.c_str());
      break;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK_CAPTURE(compile_cold, cpp_compile_cold_phong, "phong.frag")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(run_cpp, cpp_flat_1thread, "flat.frag")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_cpp, cpp_phong_1thread, "phong.frag")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_cpp, cpp_phong_tex_1thread, "phong_tex.frag")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_cpp, cpp_phong_trilinear_1thread, "phong_trilinear.frag")->Unit(benchmark::kMillisecond)->UseRealTime();
