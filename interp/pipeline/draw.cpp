// draw(): vertex stage -> primitive assembly -> near/w clipping -> GL rasterization on 8x8
// tiles -> fragment stage -> depth test -> framebuffer. Bands of tile rows go to the thread
// pool (interp/thread_pool.h); whoever shades a band walks the triangles in order, so the
// output does not depend on the thread count.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "base/check.h"
#include "base/stopwatch.h"
#include "interp/executor.h"
#include "interp/kernel_clones.h"
#include "interp/policy.h"
#include "interp/pipeline/stage_setup.h"
#include "interp/pipeline/fragment_interface.h"
#include "interp/pipeline/primitive_assembly.h"
#include "interp/pipeline/tile_coverage.h"
#include "interp/pipeline/tile_lanes.h"
#include "interp/pipeline/triangle_setup.h"
#include "interp/pipeline/vertex_stage.h"
#include "interp/renderer.h"
#include "interp/thread_pool.h"

namespace fragcheck::interp {

namespace {

/// Interpolates one varying for all lanes: perspective-correct or linear weights.
FRAGCHECK_KERNEL_CLONES void interpolate(const float (*w)[kLanes], float a0, float a1, float a2,
                                         float* out) {
  for (int l = 0; l < kLanes; ++l) out[l] = w[0][l] * a0 + w[1][l] * a1 + w[2][l] * a2;
}

/// Writes one fully covered, fully live 8x8 tile of float outputs row by row: `src[k]` holds
/// component k of the 64 lanes, `lane_of_pixel[y * 8 + x]` the lane of pixel (x, y). Four
/// components go out as streaming stores: a row is 128 contiguous bytes that nothing reads
/// during the draw, so fetching its cache lines first (what a plain store does) is wasted
/// memory traffic. The caller fences once its band is done.
FRAGCHECK_KERNEL_CLONES void write_full_tile(float* row0, size_t row_stride, const float* const* src,
                                             uint32_t count, const uint8_t* lane_of_pixel) {
  for (int y = 0; y < 8; ++y) {
    float* row = row0 + size_t(y) * row_stride;
    const uint8_t* lanes = lane_of_pixel + y * 8;
#if defined(__SSE2__)
    if (count == 4) {
      for (int x = 0; x < 8; ++x) {
        int l = lanes[x];
        _mm_stream_ps(row + x * 4, _mm_setr_ps(src[0][l], src[1][l], src[2][l], src[3][l]));
      }
      continue;
    }
#endif
    for (int x = 0; x < 8; ++x)
      for (uint32_t k = 0; k < count; ++k) row[x * 4 + k] = src[k][lanes[x]];
  }
}

}  // namespace

DrawResult draw(const Program& prog, const DrawCall& call, const RenderState& state, Framebuffer& fb) {
  DrawResult result;
  StageKernels kernels;  // built (or found) before the clock starts: stage times stay shading times
  if (state.kernels) {
    std::string why;
    if (!state.kernels->kernels_for(prog, &kernels, &why)) {
      result.ok = false;
      result.diagnostics.push_back(pipeline::module_error(prog.fragment(), why));
      return result;
    }
  }
  Stopwatch t0;
  std::vector<uint32_t> ids = pipeline::vertex_ids(call);
  pipeline::ShadedVertices shaded;
  if (!pipeline::run_vertex_stage(prog, call, state, kernels.vertex, ids, &shaded, &result)) return result;
  result.stats.vertex_ms = t0.ms();
  Stopwatch t1;

  pipeline::TriangleList triangle_list;
  pipeline::setup_triangles(pipeline::assemble_triangles(call.topology, ids), shaded, pipeline::viewport_of(state, fb),
                            state, &triangle_list);
  const std::vector<pipeline::Triangle>& setup = triangle_list.triangles;
  result.stats.triangles = setup.size();

  const ir::Module& fs = prog.fragment();
  pipeline::FragmentInterface io;
  if (!pipeline::resolve_fragment_interface(fs, shaded.layout, call, state, fb, &io, &result)) return result;

  ThreadPool& pool = ThreadPool::shared();
  int tiles_y = (fb.height + 7) / 8;
  int threads = state.threads <= 0 ? pool.max_workers() : std::min(state.threads, pool.max_workers());
  threads = std::max(1, std::min(threads, tiles_y));
  // Bands of tile rows are the pool's tasks; a few per thread balance uneven scenes. Which
  // thread shades a band never changes a pixel, so the count is free to depend on `threads`.
  int bands = threads == 1 ? 1 : std::min(tiles_y, 4 * threads);
  std::vector<std::unique_ptr<Executor<Fp32Policy>>> executors(static_cast<size_t>(threads));
  std::mutex err_mutex;
  std::vector<std::pair<uint64_t, Diagnostic>> errors;
  std::vector<RenderStats> per_thread(static_cast<size_t>(threads));
  const int* lane_x = pipeline::kTileLanes.x;
  const int* lane_y = pipeline::kTileLanes.y;
  const uint8_t* lane_of_pixel = pipeline::kTileLanes.lane_of_pixel;
  /// Up to 16 quads waiting to be shaded together. Batches are assembled per tile row, in
  /// triangle order, so what shares a batch never depends on the thread count or the bands,
  /// and a row's batches run in order, which keeps GL's primitive order for every pixel.
  struct Batch {
    int quads = 0;
    uint64_t cover = 0;
    uint64_t first_key = 0;   // (triangle, tile) of the first quad, orders runtime errors
    std::vector<uint32_t> in; // io.inputs.size() * kLanes
    int px[kLanes], py[kLanes];
    float fz[kLanes];
    int tile_x = 0, tile_y = 0;  // of a whole tile shaded directly (px, py, fz not filled)
  };

  auto worker = [&](int band, int tid) {
    if (!executors[size_t(tid)]) {
      auto e = std::make_unique<Executor<Fp32Policy>>(prog.compiled_fragment(), state.budget);
      pipeline::bind_stage(*e, fs, call, state, kernels.fragment);
      for (ir::Reg r : io.unwritten) std::fill_n(e->reg(r), kLanes, 0u);
      if (io.point_coord != ir::kNoReg) std::fill_n(e->reg(io.point_coord), 2 * kLanes, 0u);
      executors[size_t(tid)] = std::move(e);
    }
    Executor<Fp32Policy>& ex = *executors[size_t(tid)];
    int ty0 = tiles_y * band / bands, ty1 = tiles_y * (band + 1) / bands;
    alignas(64) float b[3][kLanes], pw[3][kLanes], fz[kLanes], fw[kLanes];
    std::vector<float> tile_in(io.inputs.size() * kLanes);
    std::vector<Batch> rows(size_t(std::max(0, ty1 - ty0)));
    for (Batch& r : rows) r.in.assign(io.inputs.size() * kLanes, 0u);
    auto steps_store = std::make_unique<pipeline::EdgeSteps>();
    pipeline::EdgeSteps& steps = *steps_store;
    bool failed = false;
    std::vector<const uint32_t*> out_src(io.outputs.size() * 4);

    // Shade one batch and write its surviving fragments; a runtime error stops the band.
    // `loaded`: the inputs are already in the executor's registers (a full tile shaded directly).
    auto flush = [&](Batch& batch, bool loaded) {
      int lanes = batch.quads * 4;
      uint64_t cover = batch.cover;
      batch.quads = 0;  // emptied whatever happens: the caller keeps filling it
      batch.cover = 0;
      if (lanes == 0 || failed) return;
      for (size_t k = 0; k < io.inputs.size() && !loaded; ++k) {
        uint32_t* r = ex.reg(io.inputs[k].reg);
        std::copy_n(&batch.in[k * kLanes], lanes, r);
        std::fill(r + lanes, r + kLanes, 0u);  // unused lanes: masked off, but deterministic
      }
      // The interpreter may reuse any register once its value is dead, so constant inputs are
      // rewritten for every batch too.
      for (ir::Reg r : io.unwritten) std::fill_n(ex.reg(r), kLanes, 0u);
      if (io.point_coord != ir::kNoReg) std::fill_n(ex.reg(io.point_coord), 2 * kLanes, 0u);
      uint64_t quads = lanes == kLanes ? ~0ull : (1ull << lanes) - 1;
      uint64_t live;
      try {
        live = ex.run(quads) & cover;
      } catch (const RuntimeError& e) {
        std::lock_guard<std::mutex> lock(err_mutex);
        errors.push_back({batch.first_key, pipeline::runtime_diagnostic(fs, e)});
        failed = true;
        return;
      } catch (const std::exception& e) {
        // An internal check failed on a pool thread: report it instead of terminating.
        std::lock_guard<std::mutex> lock(err_mutex);
        errors.push_back({batch.first_key, pipeline::module_error(fs, std::string("internal error while shading: ") + e.what())});
        failed = true;
        return;
      }
      per_thread[size_t(tid)].batches++;
      if (loaded && live == ~0ull && io.whole_tile_writes) {
        for (const pipeline::OutputSlot& o : io.outputs) {
          const float* src[4];
          for (uint32_t k = 0; k < o.count; ++k) src[k] = ex.freg(o.reg[k]);
          write_full_tile(fb.pixel(batch.tile_x * 8, batch.tile_y * 8, o.buffer), size_t(fb.width) * 4, src,
                          o.count, lane_of_pixel);
        }
        per_thread[size_t(tid)].fragments += kLanes;
        return;
      }
      if (loaded) {  // a whole tile after all takes the per-lane path: its positions and depths
        for (int l = 0; l < kLanes; ++l) {
          batch.px[l] = batch.tile_x * 8 + lane_x[l];
          batch.py[l] = batch.tile_y * 8 + lane_y[l];
        }
        std::copy_n(fz, kLanes, batch.fz);
      }
      // Register of each output component, looked up once per batch.
      for (size_t oi = 0; oi < io.outputs.size(); ++oi)
        for (uint32_t k = 0; k < io.outputs[oi].count; ++k) out_src[oi * 4 + k] = ex.reg(io.outputs[oi].reg[k]);
      for (int l = 0; l < lanes; ++l) {
        if (!((live >> l) & 1)) continue;
        int px = batch.px[l], py = batch.py[l];
        float z = batch.fz[l];
        if (io.frag_depth != ir::kNoReg) z = std::clamp(ex.freg(io.frag_depth)[l], 0.0f, 1.0f);
        float& depth = fb.depth[size_t(py) * fb.width + px];
        if (state.depth_test) {
          if (!(z < depth)) continue;
          if (state.depth_write) depth = z;
        }
        per_thread[size_t(tid)].fragments++;
        if (FragmentCapture* cap = call.capture) {
          size_t pixel = size_t(py) * fb.width + px;
          cap->covered[pixel] = 1;
          float* rec = cap->values.data() + pixel * cap->stride;
          for (const auto& [slot, index] : io.captured)
            rec[index] = std::bit_cast<float>(batch.in[slot * kLanes + size_t(l)]);
        }
        for (size_t oi = 0; oi < io.outputs.size(); ++oi) {
          const pipeline::OutputSlot& o = io.outputs[oi];
          float* dst = fb.pixel(px, py, o.buffer);
          for (uint32_t k = 0; k < o.count; ++k) {
            uint32_t bits = out_src[oi * 4 + k][l];
            dst[k] = o.type[k] == ir::ScalarType::kFloat ? std::bit_cast<float>(bits)
                     : o.type[k] == ir::ScalarType::kInt ? float(int32_t(bits))
                                                         : float(bits);
          }
        }
      }
    };

    for (size_t ti = 0; ti < setup.size() && !failed; ++ti) {
      const pipeline::Triangle& tri = setup[ti];
      pipeline::edge_steps(tri, lane_x, lane_y, &steps);
      int tminy = std::max(ty0, tri.miny / 8), tmaxy = std::min(ty1 - 1, tri.maxy / 8);
      for (int ty = tminy; ty <= tmaxy && !failed; ++ty)
        for (int tx = tri.minx / 8; tx <= tri.maxx / 8 && !failed; ++tx) {
          uint64_t cover = pipeline::cover_tile(tri, steps, tx, ty, lane_x, lane_y, b, fz);
          if (!cover) continue;
          pipeline::perspective_weights(tri, b, pw, fw);
          Batch& batch = rows[size_t(ty - ty0)];
          // A fully covered tile is a batch by itself, lane for lane what packing would build:
          // its inputs go straight into the registers (the capture reads them from the batch,
          // so it takes the packing path).
          bool direct = cover == ~0ull && !call.capture;
          // Quads still waiting in the row's batch come from earlier triangles: shading them
          // first keeps GL's primitive order and lets this tile go straight to the registers.
          if (direct && batch.quads > 0) flush(batch, false);
          if (failed) break;
          // Every input of the whole tile, then the covered quads move into the row's batch.
          for (size_t k = 0; k < io.inputs.size(); ++k) {
            float* r = direct ? ex.freg(io.inputs[k].reg) : &tile_in[k * kLanes];
            const pipeline::InputSlot& in = io.inputs[k];
            switch (in.kind) {
              case pipeline::InputSlot::kVarying: {
                const pipeline::VaryingSlot& v = io.varyings[in.varying];
                float a0 = tri.var[0][v.offset], a1 = tri.var[1][v.offset], a2 = tri.var[2][v.offset];
                switch (v.mode) {
                  case pipeline::VaryingSlot::kPerspective: interpolate(pw, a0, a1, a2, r); break;
                  case pipeline::VaryingSlot::kLinear: interpolate(b, a0, a1, a2, r); break;
                  case pipeline::VaryingSlot::kFlat: std::fill_n(r, kLanes, tri.flat[v.offset]); break;
                }
                break;
              }
              case pipeline::InputSlot::kFragX:
                for (int l = 0; l < kLanes; ++l) r[l] = float(tx * 8 + lane_x[l]) + 0.5f;
                break;
              case pipeline::InputSlot::kFragY:
                for (int l = 0; l < kLanes; ++l) r[l] = float(ty * 8 + lane_y[l]) + 0.5f;
                break;
              case pipeline::InputSlot::kFragZ: std::copy_n(fz, kLanes, r); break;
              case pipeline::InputSlot::kFragW: std::copy_n(fw, kLanes, r); break;
              case pipeline::InputSlot::kFrontFacing:
                std::fill_n(reinterpret_cast<uint32_t*>(r), kLanes, tri.front ? 1u : 0u);
                break;
            }
          }
          if (direct) {
            batch.first_key = (uint64_t(ti) << 32) | uint64_t(ty * 65536 + tx);
            batch.tile_x = tx;
            batch.tile_y = ty;
            batch.cover = ~0ull;
            batch.quads = 16;
            flush(batch, true);
            continue;
          }
          for (int q = 0; q < 16 && !failed; ++q) {
            uint64_t qcover = (cover >> (4 * q)) & 0xf;
            if (!qcover) continue;
            if (batch.quads == 0) batch.first_key = (uint64_t(ti) << 32) | uint64_t(ty * 65536 + tx);
            int d = batch.quads * 4, src = q * 4;
            for (size_t k = 0; k < io.inputs.size(); ++k)
              std::memcpy(&batch.in[k * kLanes + size_t(d)], &tile_in[k * kLanes + size_t(src)], 4 * sizeof(float));
            for (int j = 0; j < 4; ++j) {
              batch.px[d + j] = tx * 8 + lane_x[src + j];
              batch.py[d + j] = ty * 8 + lane_y[src + j];
              batch.fz[d + j] = fz[src + j];
            }
            batch.cover |= qcover << d;
            if (++batch.quads == 16) flush(batch, false);
          }
        }
    }
    for (Batch& r : rows) flush(r, false);
#if defined(__SSE2__)
    _mm_sfence();  // streaming stores (write_full_tile) are visible before the band counts as done
#endif
  };
  pool.run(bands, threads, worker);
  for (const RenderStats& s : per_thread) {
    result.stats.fragments += s.fragments;
    result.stats.batches += s.batches;
  }
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    result.ok = false;
    result.diagnostics.push_back(errors.front().second);
  }
  result.stats.fragment_ms = t1.ms();
  return result;
}

}  // namespace fragcheck::interp
