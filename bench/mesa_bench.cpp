// Mesa (OSMesa) on the same four shaders and the same 1024x1024 scene as interp_bench.cpp:
// llvmpipe with one rasterizer thread and with its default (one per core), and softpipe. Each
// iteration is one request to the renderer's persistent worker process, which draws `kRepeat`
// times; the time is the worker's own per-draw render time (glFinish included, process start and shader JIT excluded, as the
// interpreter's excludes compiling), reported through manual timing.
#include <benchmark/benchmark.h>

#include "bench/bench_scene.h"
#include "reference/mesa/osmesa_renderer.h"

namespace {

using namespace fragcheck;

constexpr int kRepeat = 3;

void mesa(benchmark::State& state, const char* fs_name, reference::OsmesaOptions::Driver driver, int threads) {
  reference::OsmesaOptions o;
  o.driver = driver;
  o.llvmpipe_threads = threads;
  o.timeout_seconds = 300;
  auto renderer = reference::make_osmesa_renderer(o);
  reference::GlRenderRequest request = bench::bench_gl_request(fs_name, kRepeat);
  for (auto _ : state) {
    reference::GlRenderResult r = renderer->render(request);
    if (!r.ok) {
      state.SkipWithError(r.error.c_str());
      return;
    }
    state.SetIterationTime(r.render_ms / 1000.0);
    state.SetLabel(r.renderer);
  }
  state.counters["Mpix/s"] =
      benchmark::Counter(double(state.iterations()) * bench::kSize * bench::kSize / 1e6, benchmark::Counter::kIsRate);
}

constexpr auto kLlvmpipe = reference::OsmesaOptions::Driver::kLlvmpipe;
constexpr auto kSoftpipe = reference::OsmesaOptions::Driver::kSoftpipe;

}  // namespace

#define FRAGCHECK_MESA_BENCH(label, shader)                                                                   \
  BENCHMARK_CAPTURE(mesa, label##_llvmpipe_1thread, shader, kLlvmpipe, 1)                                    \
      ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);                                      \
  BENCHMARK_CAPTURE(mesa, label##_llvmpipe_allthreads, shader, kLlvmpipe, -1)                                \
      ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);                                      \
  BENCHMARK_CAPTURE(mesa, label##_softpipe, shader, kSoftpipe, -1)                                           \
      ->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(2)

FRAGCHECK_MESA_BENCH(flat, "flat.frag");
FRAGCHECK_MESA_BENCH(phong, "phong.frag");
FRAGCHECK_MESA_BENCH(phong_tex, "phong_tex.frag");
FRAGCHECK_MESA_BENCH(phong_trilinear, "phong_trilinear.frag");
