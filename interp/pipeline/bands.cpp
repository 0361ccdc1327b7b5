// Band scheduling and error collection (bands.h).
#include "interp/pipeline/bands.h"
#include "interp/pipeline/findings.h"

#include <algorithm>
#include <memory>
#include <optional>

#include "interp/executor.h"
#include "interp/pipeline/stage_setup.h"
#include "interp/pipeline/tile_shader.h"
#include "interp/policy.h"
#include "interp/thread_pool.h"

namespace fragcheck::interp::pipeline {

namespace {

struct BandPlan {
  int tiles_y;  // tile rows of the framebuffer
  int threads;
  int bands;
};

BandPlan plan_bands(const RenderState& state, const Framebuffer& fb, int max_workers) {
  int tiles_y = (fb.height + 7) / 8;
  int threads = state.threads <= 0 ? max_workers : std::min(state.threads, max_workers);
  threads = std::max(1, std::min(threads, tiles_y));
  // Bands of tile rows are the pool's tasks; a few per thread balance uneven scenes. Which
  // thread shades a band never changes a pixel, so the count is free to depend on `threads`.
  int bands = threads == 1 ? 1 : std::min(tiles_y, 4 * threads);
  return {tiles_y, threads, bands};
}

/// A fragment executor bound to the draw, made once per thread and kept over its bands.
std::unique_ptr<StageExecutor> make_fragment_executor(const Program& prog, const DrawCall& call,
                                                             const RenderState& state, StageKernelFn kernel,
                                                             const FragmentInterface& io, int fb_width) {
  std::unique_ptr<StageExecutor> e = make_executor(prog.compiled_fragment(), state.budget);
  bind_stage(*e, prog.fragment(), call, state, kernel);
  if (call.finding_map) e->set_finding_map(call.finding_map->data(), fb_width);
  for (ir::Reg r : io.unwritten) std::fill_n(e->reg(r), kLanes, 0u);
  if (io.point_coord != ir::kNoReg) std::fill_n(e->reg(io.point_coord), 2 * kLanes, 0u);
  return e;
}

/// What a band leaves behind. Each band writes its own, so the bands share no lock.
struct BandOutcome {
  RenderStats stats;
  std::optional<BandError> error;
};

void collect(const std::vector<BandOutcome>& outcomes, DrawResult* result) {
  const BandError* first = nullptr;
  for (const BandOutcome& o : outcomes) {
    result->stats.fragments += o.stats.fragments;
    result->stats.batches += o.stats.batches;
    // Keys are distinct (a band's batches lie in its own tile rows), so the smallest is the
    // one error a single thread would have stopped at.
    if (o.error && (!first || o.error->key < first->key)) first = &*o.error;
  }
  if (first) {
    result->ok = false;
    result->diagnostics.push_back(first->diagnostic);
  }
}

}  // namespace

void shade_bands(const Program& prog, const DrawCall& call, const RenderState& state, StageKernelFn kernel,
                 const FragmentInterface& io, const std::vector<Triangle>& triangles, Framebuffer& fb,
                 DrawResult* result) {
  ThreadPool& pool = ThreadPool::shared();
  const BandPlan plan = plan_bands(state, fb, pool.max_workers());
  std::vector<std::unique_ptr<StageExecutor>> executors(size_t(plan.threads));
  std::vector<BandOutcome> outcomes(size_t(plan.bands));
  if (call.finding_map) call.finding_map->assign(size_t(fb.width) * size_t(fb.height), 0);
  const ShadingContext ctx{io, prog.fragment(), state, call.capture, fb};
  pool.run(plan.bands, plan.threads, [&](int band, int worker) {
    std::unique_ptr<StageExecutor>& ex = executors[size_t(worker)];
    if (!ex) ex = make_fragment_executor(prog, call, state, kernel, io, fb.width);
    TileShader shader(ctx, *ex, plan.tiles_y * band / plan.bands, plan.tiles_y * (band + 1) / plan.bands);
    for (size_t ti = 0; ti < triangles.size() && !shader.failed(); ++ti) shader.shade_triangle(ti, triangles[ti]);
    shader.finish();
    outcomes[size_t(band)] = {shader.stats(), shader.error()};
  });
  collect(outcomes, result);
  std::vector<CheckCount> counts;
  for (const auto& ex : executors)
    if (ex) merge_check_counts(ex->check_counts(), &counts);
  report_findings(prog.fragment(), counts, state, result);
}

}  // namespace fragcheck::interp::pipeline
