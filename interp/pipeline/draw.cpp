// draw(): vertex stage -> primitive assembly -> near/w clipping -> GL rasterization on 8x8
// tiles -> fragment stage -> depth test -> framebuffer. Each step is a unit of its own in
// interp/pipeline/; this file only runs them in order. Bands of tile rows go to the thread
// pool (bands.h); whoever shades a band walks the triangles in order, so the output does not
// depend on the thread count.
#include <string>
#include <vector>

#include "base/stopwatch.h"
#include "interp/pipeline/bands.h"
#include "interp/pipeline/fragment_interface.h"
#include "interp/pipeline/primitive_assembly.h"
#include "interp/pipeline/stage_setup.h"
#include "interp/pipeline/triangle_setup.h"
#include "interp/pipeline/vertex_stage.h"
#include "interp/renderer.h"

namespace fragcheck::interp {

namespace {

/// The compiled kernels of both stages when the state asks for them (else both stay nullptr:
/// interpreted). False, with the provider's message in `result`, when it cannot make them.
bool find_kernels(const Program& prog, const RenderState& state, StageKernels* kernels, DrawResult* result) {
  if (!state.kernels) return true;
  std::string why;
  if (state.kernels->kernels_for(prog, kernels, &why)) return true;
  result->ok = false;
  result->diagnostics.push_back(pipeline::module_error(prog.fragment(), why));
  return false;
}

}  // namespace

DrawResult draw(const Program& prog, const DrawCall& call, const RenderState& state, Framebuffer& fb) {
  DrawResult result;
  StageKernels kernels;  // built (or found) before the clock starts: stage times stay shading times
  if (!find_kernels(prog, state, &kernels, &result)) return result;

  Stopwatch vertex_clock;
  const std::vector<uint32_t> ids = pipeline::vertex_ids(call);
  pipeline::ShadedVertices vertices;
  if (!pipeline::run_vertex_stage(prog, call, state, kernels.vertex, ids, &vertices, &result)) return result;
  result.stats.vertex_ms = vertex_clock.ms();

  Stopwatch fragment_clock;  // rasterization and the fragment stage together
  pipeline::TriangleList triangles;
  pipeline::setup_triangles(pipeline::assemble_triangles(call.topology, ids), vertices,
                            pipeline::viewport_of(state, fb), state, &triangles);
  result.stats.triangles = triangles.triangles.size();

  pipeline::FragmentInterface io;
  if (!pipeline::resolve_fragment_interface(prog.fragment(), vertices.layout, call, state, fb, &io, &result))
    return result;
  pipeline::shade_bands(prog, call, state, kernels.fragment, io, triangles.triangles, fb, &result);
  result.stats.fragment_ms = fragment_clock.ms();
  return result;
}

}  // namespace fragcheck::interp
