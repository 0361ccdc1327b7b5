// Band scheduling over the thread pool (interp/thread_pool.h) and error collection. The
// framebuffer's tile rows are cut into bands, the pool's tasks. Whoever takes a band walks all
// triangles in order and shades only that band (a TileShader), with the executor of its
// thread, so a pixel is touched by one task only and in primitive order: the output does not
// depend on the thread count. A band stops at its first runtime error; the draw reports the
// first in primitive order over all bands, the one a single thread would have met first.
#pragma once

#include <vector>

#include "interp/framebuffer.h"
#include "interp/pipeline/fragment_interface.h"
#include "interp/pipeline/triangle_setup.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/stage_kernel.h"

namespace fragcheck::interp::pipeline {

/// Runs the fragment stage of `triangles` (in primitive order) into `fb`: adds the fragments
/// and batches to `result->stats`, and the first runtime error, if any, to `result`.
void shade_bands(const Program& prog, const DrawCall& call, const RenderState& state, StageKernelFn kernel,
                 const FragmentInterface& io, const std::vector<Triangle>& triangles, Framebuffer& fb,
                 DrawResult* result);

}  // namespace fragcheck::interp::pipeline
