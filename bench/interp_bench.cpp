// Interpreter throughput at 1024x1024 on the four bench/ shaders, one thread and all threads.
// Reported as Mpixels/s (counter "Mpix/s"). Run: build/fragcheck_bench (bench_main.cpp prints
// the ratios to Mesa measured in the same run).
#include <benchmark/benchmark.h>

#include <thread>

#include "bench/bench_draw.h"

namespace {

using namespace fragcheck;

void run(benchmark::State& state, const char* fs_name, int threads) {
  bench::time_draws(state, fs_name, threads, nullptr);
}

void run_at(benchmark::State& state, const char* fs_name, ir::PrecisionPolicy precision) {
  bench::time_draws(state, fs_name, 1, nullptr, precision);
}

/// With the undefined-operation checks of --ub warn compiled in (the benchmarks above run
/// without them, as --ub off does).
void run_checked(benchmark::State& state, const char* fs_name) {
  bench::time_draws(state, fs_name, 1, nullptr, ir::PrecisionPolicy::kFp32, ir::UbPolicy::kWarn);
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

// The precision policies on the mediump Phong shader: what rounding every value costs.
BENCHMARK_CAPTURE(run_at, phong_mediump_fp32_1thread, "phong_mediump.frag", ir::PrecisionPolicy::kFp32)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_at, phong_mediump_fp16_1thread, "phong_mediump.frag", ir::PrecisionPolicy::kFp16)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_at, phong_mediump_esmin_1thread, "phong_mediump.frag", ir::PrecisionPolicy::kEsMin)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
// fp64: the whole shader in binary64 (64-bit register words, double libm), the reference of
// `fragcheck stability`; on the plain Phong shader and its textured form.
BENCHMARK_CAPTURE(run_at, phong_fp64_1thread, "phong.frag", ir::PrecisionPolicy::kFp64)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_at, phong_tex_fp64_1thread, "phong_tex.frag", ir::PrecisionPolicy::kFp64)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
// What --ub warn costs: the same shaders with every check compiled in.
BENCHMARK_CAPTURE(run_checked, phong_ub_warn_1thread, "phong.frag")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run_checked, phong_tex_ub_warn_1thread, "phong_tex.frag")->Unit(benchmark::kMillisecond)->UseRealTime();
