// One band's fragment work. A TileShader walks the draw's triangles in primitive order over its
// band of tile rows: it rasterizes each 8x8 tile (tile_coverage.h), interpolates the fragment
// inputs of all 64 lanes, packs the covered quads into per-row batches of 16, shades each
// batch with its thread's executor and writes what survives. A whole tile goes straight to
// the registers and, when nothing looks at single fragments, out row by row; everything else
// goes lane by lane through the depth test, the capture and the output conversions. The band's
// state (executor, batches, scratch) lives in the object, so each step is a method.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "base/diagnostic.h"
#include "interp/executor.h"
#include "interp/framebuffer.h"
#include "interp/pipeline/fragment_interface.h"
#include "interp/pipeline/tile_coverage.h"
#include "interp/pipeline/triangle_setup.h"
#include "interp/policy.h"
#include "interp/renderer.h"

namespace fragcheck::interp::pipeline {

/// What the bands of one draw share. Read-only but for the framebuffer and the capture, whose
/// pixels the bands split between them.
struct ShadingContext {
  const FragmentInterface& io;
  const ir::Module& fs;  // names the shader in diagnostics
  const RenderState& state;
  FragmentCapture* capture;
  Framebuffer& fb;
};

/// A band's runtime error and the (triangle, tile) key of the batch that raised it: the
/// draw reports the error with the smallest key, the first in primitive order.
struct BandError {
  uint64_t key;
  Diagnostic diagnostic;
};

/// Shades tile rows [row_begin, row_end) of a draw with one thread's executor.
class TileShader {
 public:
  /// `ex` is bound to the draw (bands.cpp) and used by this band alone while it runs.
  TileShader(const ShadingContext& ctx, StageExecutor& ex, int row_begin, int row_end);

  /// Rasterizes triangle number `index` of the draw over the band and shades what it covers
  /// (batched quads may wait for later triangles of the same tile row).
  void shade_triangle(size_t index, const Triangle& tri);
  /// Shades the quads still waiting and fences the streaming stores; call once, at the end.
  void finish();

  /// True once a batch failed: the band stops there, and error() says why.
  bool failed() const { return failed_; }
  /// The runtime error that stopped the band, if one did.
  const std::optional<BandError>& error() const { return error_; }
  /// Fragments written and batches shaded (the other fields stay 0).
  const RenderStats& stats() const { return stats_; }

 private:
  /// Up to 16 quads waiting to be shaded together. Batches are assembled per tile row, in
  /// triangle order, so what shares a batch never depends on the thread count or the bands,
  /// and a row's batches run in order, which keeps GL's primitive order for every pixel.
  struct Batch {
    int quads = 0;
    uint64_t cover = 0;
    uint64_t first_key = 0;    // (triangle, tile) of the first quad, orders runtime errors
    std::vector<uint32_t> in;  // io.inputs.size() * kLanes
    int px[kLanes], py[kLanes];
    float fz[kLanes];
  };

  // The steps of a tile, defined in tile_shader.cpp (their only caller). `inline` lets GCC
  // merge them back into shade_triangle as it did the lambdas they replace, so that a whole
  // tile calls nothing but the kernels and the executor.

  /// Tile (tx, ty), `cover` its covered lanes and `key` its (triangle, tile): shaded
  /// directly when whole, else its covered quads packed into the row's batch.
  inline void shade_tile(uint64_t key, const Triangle& tri, int tx, int ty, uint64_t cover);
  /// Every input of the tile's 64 lanes: into the executor's registers (`direct`), or into
  /// tile_in_ for pack_quads.
  inline void load_inputs(const Triangle& tri, int tx, int ty, bool direct);
  /// Moves the covered quads of tile_in_ into `batch`, shading it each time it fills up.
  inline void pack_quads(Batch& batch, uint64_t key, int tx, int ty, uint64_t cover);
  /// Shades a whole tile whose inputs are in the registers and writes it.
  inline void shade_whole_tile(Batch& batch, uint64_t key, int tx, int ty);
  /// Shades the quads packed into `batch`, writes their surviving fragments, empties it.
  void flush(Batch& batch);
  /// Runs the shader over the first `lanes` lanes; `live` gets the lanes of `cover` it did
  /// not discard. False on a runtime error, kept under `key` (the band stops).
  /// (px, py): the lanes' pixels, for the Check findings' first place.
  inline bool run(uint64_t key, int lanes, uint64_t cover, uint64_t* live, const int* px, const int* py);
  /// Writes the outputs of a fully live tile (tx, ty) row by row.
  inline void write_whole_tile(int tx, int ty);
  /// Writes the `live` lanes of a shaded batch one by one: depth test, capture, outputs.
  void write_lanes(const Batch& batch, int lanes, uint64_t live);

  const FragmentInterface& io_;
  const ir::Module& fs_;
  const RenderState& state_;
  FragmentCapture* const capture_;
  Framebuffer& fb_;
  StageExecutor& ex_;
  const int row_begin_, row_end_;
  std::vector<Batch> rows_;               // one per tile row of the band
  std::vector<float> tile_in_;            // inputs of the tile being packed: io.inputs.size() * kLanes
  std::vector<const uint32_t*> out_src_;  // register of each output component, per batch
  bool failed_ = false;
  std::optional<BandError> error_;
  RenderStats stats_;
  // Scratch of the tile being rasterized: barycentrics, perspective weights, window z, 1/w.
  alignas(64) float b_[3][kLanes], pw_[3][kLanes], fz_[kLanes], fw_[kLanes];
  EdgeSteps steps_;  // of the triangle being rasterized
};

}  // namespace fragcheck::interp::pipeline
