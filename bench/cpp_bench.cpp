// The cpp engine's throughput (codegen/: the stages compiled to C++) at 1024x1024 on the
// bench/ shaders, one thread, next to interp_bench.cpp's interpreter rows in the same run.
// The kernels are built (or found in the cache) before timing starts. Counter "Mpix/s".
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "bench/bench_draw.h"
#include "codegen/cpp_engine.h"

namespace {

using namespace fragcheck;

void run_cpp(benchmark::State& state, const char* fs_name) {
  bench::time_draws(state, fs_name, 1, &codegen::cpp_engine());
}

void run_cpp_at(benchmark::State& state, const char* fs_name, ir::PrecisionPolicy precision) {
  bench::time_draws(state, fs_name, 1, &codegen::cpp_engine(), precision);
}

void run_cpp_checked(benchmark::State& state, const char* fs_name) {
  bench::time_draws(state, fs_name, 1, &codegen::cpp_engine(), ir::PrecisionPolicy::kFp32, ir::UbPolicy::kWarn);
}

/// Cold compile latency of a program: emit, host compiler, load, each time into a fresh cache.
void compile_cold(benchmark::State& state, const char* fs_name) {
  std::optional<interp::Program> prog = bench::bench_program(state, fs_name);
  if (!prog) return;
  std::string dir = (std::filesystem::temp_directory_path() / ("fragcheck-bench-cold-" + std::to_string(getpid()))).string();
  static int n = 0;  // a new cache directory every iteration of every repetition: always cold
  for (auto _ : state) {
    codegen::CppKernelProvider p(codegen::HostCompilerOptions{"", dir + "/" + std::to_string(n++), 120});
    interp::StageKernels k;
    std::string why;
    if (!p.kernels_for(*prog, &k, &why)) {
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
BENCHMARK_CAPTURE(run_cpp_at, cpp_phong_mediump_fp32_1thread, "phong_mediump.frag", ir::PrecisionPolicy::kFp32)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_cpp_at, cpp_phong_mediump_fp16_1thread, "phong_mediump.frag", ir::PrecisionPolicy::kFp16)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_cpp_at, cpp_phong_fp64_1thread, "phong.frag", ir::PrecisionPolicy::kFp64)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_cpp_checked, cpp_phong_ub_warn_1thread, "phong.frag")->Unit(benchmark::kMillisecond)->UseRealTime();
