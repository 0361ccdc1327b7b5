// One band's fragment work (tile_shader.h): rasterize, batch, shade, write.
#include "interp/pipeline/tile_shader.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <exception>
#include <string>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "interp/kernel_clones.h"
#include "interp/pipeline/stage_setup.h"
#include "interp/pipeline/tile_lanes.h"

namespace fragcheck::interp::pipeline {

namespace {

/// Interpolates one varying for all lanes: perspective-correct or linear weights. In the plane
/// form a0 + w1 (a1 - a0) + w2 (a2 - a0), as GPUs and Mesa set up attribute planes, so that a
/// varying with the same value at the three vertices arrives as exactly that value: the sum
/// w0 a0 + w1 a1 + w2 a2 misses it by the weights' rounding (3 became 2.9999998, and a
/// shader's `m[1][1] == vec2(3.0, 4.0)` failed).
FRAGCHECK_KERNEL_CLONES void interpolate(const float (*w)[kLanes], float a0, float a1, float a2,
                                         float* out) {
  const float d1 = a1 - a0, d2 = a2 - a0;
  for (int l = 0; l < kLanes; ++l) out[l] = a0 + (w[1][l] * d1 + w[2][l] * d2);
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

TileShader::TileShader(const ShadingContext& ctx, StageExecutor& ex, int row_begin, int row_end)
    : io_(ctx.io),
      fs_(ctx.fs),
      state_(ctx.state),
      capture_(ctx.capture),
      fb_(ctx.fb),
      ex_(ex),
      row_begin_(row_begin),
      row_end_(row_end),
      rows_(size_t(std::max(0, row_end - row_begin))),
      tile_in_(io_.inputs.size() * kLanes),
      out_src_(io_.outputs.size() * 4) {
  for (Batch& r : rows_) r.in.assign(io_.inputs.size() * kLanes, 0u);
}

void TileShader::shade_triangle(size_t index, const Triangle& tri) {
  const int* lane_x = kTileLanes.x;
  const int* lane_y = kTileLanes.y;
  edge_steps(tri, lane_x, lane_y, &steps_);
  int tminy = std::max(row_begin_, tri.miny / 8), tmaxy = std::min(row_end_ - 1, tri.maxy / 8);
  for (int ty = tminy; ty <= tmaxy && !failed_; ++ty)
    for (int tx = tri.minx / 8; tx <= tri.maxx / 8 && !failed_; ++tx) {
      uint64_t cover = cover_tile(tri, steps_, tx, ty, lane_x, lane_y, b_, fz_);
      if (cover) shade_tile((uint64_t(index) << 32) | uint64_t(ty * 65536 + tx), tri, tx, ty, cover);
    }
}

void TileShader::finish() {
  for (Batch& r : rows_) flush(r);
#if defined(__SSE2__)
  _mm_sfence();  // streaming stores (write_full_tile) are visible before the band counts as done
#endif
}

void TileShader::shade_tile(uint64_t key, const Triangle& tri, int tx, int ty, uint64_t cover) {
  perspective_weights(tri, b_, pw_, fw_);
  Batch& batch = rows_[size_t(ty - row_begin_)];
  // A fully covered tile is a batch by itself, lane for lane what packing would build:
  // its inputs go straight into the registers (the capture reads them from the batch,
  // so it takes the packing path).
  bool direct = cover == ~0ull && !capture_;
  if (!direct) {
    load_inputs(tri, tx, ty, false);
    pack_quads(batch, key, tx, ty, cover);
    return;
  }
  // Quads still waiting in the row's batch come from earlier triangles: shading them
  // first keeps GL's primitive order and lets this tile go straight to the registers.
  if (batch.quads > 0) flush(batch);
  if (failed_) return;
  load_inputs(tri, tx, ty, true);
  shade_whole_tile(batch, key, tx, ty);
}

void TileShader::load_inputs(const Triangle& tri, int tx, int ty, bool direct) {
  const int* lane_x = kTileLanes.x;
  const int* lane_y = kTileLanes.y;
  for (size_t k = 0; k < io_.inputs.size(); ++k) {
    float* r = direct ? ex_.freg(io_.inputs[k].reg) : &tile_in_[k * kLanes];
    const InputSlot& in = io_.inputs[k];
    switch (in.kind) {
      case InputSlot::kVarying: {
        const VaryingSlot& v = io_.varyings[in.varying];
        float a0 = tri.var[0][v.offset], a1 = tri.var[1][v.offset], a2 = tri.var[2][v.offset];
        switch (v.mode) {
          case VaryingSlot::kPerspective: interpolate(pw_, a0, a1, a2, r); break;
          case VaryingSlot::kLinear: interpolate(b_, a0, a1, a2, r); break;
          case VaryingSlot::kFlat: std::fill_n(r, kLanes, tri.flat[v.offset]); break;
        }
        break;
      }
      case InputSlot::kFragX:
        for (int l = 0; l < kLanes; ++l) r[l] = float(tx * 8 + lane_x[l]) + 0.5f;
        break;
      case InputSlot::kFragY:
        for (int l = 0; l < kLanes; ++l) r[l] = float(ty * 8 + lane_y[l]) + 0.5f;
        break;
      case InputSlot::kFragZ: std::copy_n(fz_, kLanes, r); break;
      case InputSlot::kFragW: std::copy_n(fw_, kLanes, r); break;
      case InputSlot::kFrontFacing:
        std::fill_n(reinterpret_cast<uint32_t*>(r), kLanes, tri.front ? 1u : 0u);
        break;
    }
  }
}

void TileShader::pack_quads(Batch& batch, uint64_t key, int tx, int ty, uint64_t cover) {
  const int* lane_x = kTileLanes.x;
  const int* lane_y = kTileLanes.y;
  for (int q = 0; q < 16 && !failed_; ++q) {
    uint64_t qcover = (cover >> (4 * q)) & 0xf;
    if (!qcover) continue;
    if (batch.quads == 0) batch.first_key = key;
    int d = batch.quads * 4, src = q * 4;
    for (size_t k = 0; k < io_.inputs.size(); ++k)
      std::memcpy(&batch.in[k * kLanes + size_t(d)], &tile_in_[k * kLanes + size_t(src)], 4 * sizeof(float));
    for (int j = 0; j < 4; ++j) {
      batch.px[d + j] = tx * 8 + lane_x[src + j];
      batch.py[d + j] = ty * 8 + lane_y[src + j];
      batch.fz[d + j] = fz_[src + j];
    }
    batch.cover |= qcover << d;
    if (++batch.quads == 16) flush(batch);
  }
}

// Should the tile take the per-lane path after all, the row's batch (empty: shade_tile
// flushed it) holds its positions and depths.
void TileShader::shade_whole_tile(Batch& batch, uint64_t key, int tx, int ty) {
  uint64_t live;
  int xs[kLanes], ys[kLanes];
  if (!fs_.checks.empty())
    for (int l = 0; l < kLanes; ++l) {
      xs[l] = tx * 8 + kTileLanes.x[l];
      ys[l] = ty * 8 + kTileLanes.y[l];
    }
  if (!run(key, kLanes, ~0ull, &live, xs, ys)) return;
  if (live == ~0ull && io_.whole_tile_writes) {
    write_whole_tile(tx, ty);
    return;
  }
  // a whole tile after all takes the per-lane path: its positions and depths
  for (int l = 0; l < kLanes; ++l) {
    batch.px[l] = tx * 8 + kTileLanes.x[l];
    batch.py[l] = ty * 8 + kTileLanes.y[l];
  }
  std::copy_n(fz_, kLanes, batch.fz);
  write_lanes(batch, kLanes, live);
}

void TileShader::flush(Batch& batch) {
  int lanes = batch.quads * 4;
  uint64_t cover = batch.cover;
  batch.quads = 0;  // emptied whatever happens: the caller keeps filling it
  batch.cover = 0;
  if (lanes == 0 || failed_) return;
  for (size_t k = 0; k < io_.inputs.size(); ++k) {
    uint32_t* r = ex_.reg(io_.inputs[k].reg);
    std::copy_n(&batch.in[k * kLanes], lanes, r);
    std::fill(r + lanes, r + kLanes, 0u);  // unused lanes: masked off, but deterministic
  }
  uint64_t live;
  if (run(batch.first_key, lanes, cover, &live, batch.px, batch.py)) write_lanes(batch, lanes, live);
}

bool TileShader::run(uint64_t key, int lanes, uint64_t cover, uint64_t* live, const int* px, const int* py) {
  // The interpreter may reuse any register once its value is dead, so constant inputs are
  // rewritten for every batch too.
  for (ir::Reg r : io_.unwritten) std::fill_n(ex_.reg(r), kLanes, 0u);
  if (io_.point_coord != ir::kNoReg) std::fill_n(ex_.reg(io_.point_coord), 2 * kLanes, 0u);
  uint64_t quads = lanes == kLanes ? ~0ull : (1ull << lanes) - 1;
  if (!fs_.checks.empty()) ex_.set_lane_context(cover & quads, px, py, key);  // helper lanes are not findings
  try {
    *live = ex_.run(quads) & cover;
  } catch (const RuntimeError& e) {
    error_ = BandError{key, runtime_diagnostic(fs_, e)};
    failed_ = true;
    return false;
  } catch (const std::exception& e) {
    // An internal check failed on a pool thread: report it instead of terminating.
    error_ = BandError{key, module_error(fs_, std::string("internal error while shading: ") + e.what())};
    failed_ = true;
    return false;
  }
  stats_.batches++;
  return true;
}

void TileShader::write_whole_tile(int tx, int ty) {
  for (const OutputSlot& o : io_.outputs) {
    const float* src[4];
    for (uint32_t k = 0; k < o.count; ++k) src[k] = ex_.freg(o.reg[k]);
    write_full_tile(fb_.pixel(tx * 8, ty * 8, o.buffer), size_t(fb_.width) * 4, src, o.count,
                    kTileLanes.lane_of_pixel);
  }
  stats_.fragments += kLanes;
}

// The per-lane path: depth test (against the interpolated z or gl_FragDepth), capture, and
// each output converted to float (integer outputs by value) into its draw buffer.
void TileShader::write_lanes(const Batch& batch, int lanes, uint64_t live) {
  // Register of each output component, looked up once per batch.
  for (size_t oi = 0; oi < io_.outputs.size(); ++oi)
    for (uint32_t k = 0; k < io_.outputs[oi].count; ++k) out_src_[oi * 4 + k] = ex_.reg(io_.outputs[oi].reg[k]);
  for (int l = 0; l < lanes; ++l) {
    if (!((live >> l) & 1)) continue;
    int px = batch.px[l], py = batch.py[l];
    float z = batch.fz[l];
    if (io_.frag_depth != ir::kNoReg) z = std::clamp(ex_.freg(io_.frag_depth)[l], 0.0f, 1.0f);
    float& depth = fb_.depth[size_t(py) * fb_.width + px];
    if (state_.depth_test) {
      if (!(z < depth)) continue;
      if (state_.depth_write) depth = z;
    }
    stats_.fragments++;
    if (FragmentCapture* cap = capture_) {
      size_t pixel = size_t(py) * fb_.width + px;
      cap->covered[pixel] = 1;
      float* rec = cap->values.data() + pixel * cap->stride;
      for (const auto& [slot, index] : io_.captured)
        rec[index] = std::bit_cast<float>(batch.in[slot * kLanes + size_t(l)]);
    }
    for (size_t oi = 0; oi < io_.outputs.size(); ++oi) {
      const OutputSlot& o = io_.outputs[oi];
      float* dst = fb_.pixel(px, py, o.buffer);
      for (uint32_t k = 0; k < o.count; ++k) {
        uint32_t bits = out_src_[oi * 4 + k][l];
        dst[k] = o.type[k] == ir::ScalarType::kFloat ? std::bit_cast<float>(bits)
                 : o.type[k] == ir::ScalarType::kInt ? float(int32_t(bits))
                                                     : float(bits);
      }
    }
  }
}

}  // namespace fragcheck::interp::pipeline
