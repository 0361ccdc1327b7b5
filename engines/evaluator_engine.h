// The evaluators of fragcheck's own IR as engines: "interp" (the quad-batched interpreter) and
// "cpp" (the same renderer running the stages as C++ kernels the host compiler built,
// codegen/cpp_engine.h). Both draw through interp::draw, so they share rasterization,
// interpolation, texturing and output conversion, and differ only in how a stage runs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engines/engine.h"
#include "interp/framebuffer.h"
#include "interp/renderer.h"

namespace fragcheck::engines {

/// The interpreter's texture for a prepared one: the levels converted from their upload bytes
/// (texture/texel_convert.h). False with a message naming the level for malformed data.
bool interp_texture(const scene::PreparedTexture& t, texture::Texture* out, std::string* error);

/// The render state the interpreter uses for the scene (api, depth test, culling, threads).
interp::RenderState render_state(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads);

/// Draws the prepared scene into `fb` (created at the scene's size), with an optional per-pixel
/// capture of fragment inputs. `kernels` set: the stages run as compiled kernels.
interp::DrawResult draw_with_interpreter(const scene::Scene& scene, const scene::PreparedScene& prepared,
                                         int threads, interp::FragmentCapture* capture, interp::Framebuffer* fb,
                                         const interp::KernelProvider* kernels = nullptr,
                                         std::vector<uint8_t>* finding_map = nullptr);

/// The interpreter (or, with `kernels`, the cpp engine) as an engine run: compile time includes
/// building the kernels, render time is the draw. When `capture` is given, a second, untimed
/// draw records the fragment inputs it names (the same pixels: rendering is deterministic).
EngineRun run_interpreter(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads,
                          interp::FragmentCapture* capture, const interp::KernelProvider* kernels = nullptr);

/// One untimed draw that records `inputs` of the fragment shader per pixel, for the oracles that
/// recompute pixels from them. False with `error` when the draw fails or an input is not read.
bool capture_fragment_inputs(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads,
                             const std::vector<std::string>& inputs, interp::FragmentCapture* capture,
                             std::string* error, const interp::KernelProvider* kernels = nullptr);

struct StageTimes {
  double compile_ms = 0, textures_ms = 0, vertex_ms = 0, fragment_ms = 0;
};

/// Prepares the scene (compiling its shaders), binds everything and draws into `fb` (sized by
/// the scene). `kernels` set: the cpp engine.
bool render_scene(const scene::Scene& scene, int threads, interp::Framebuffer* fb, StageTimes* times,
                  Diagnostics* diags, const interp::KernelProvider* kernels = nullptr);

/// The registry's factory: `kernels` nullptr makes "interp", &codegen::cpp_engine() "cpp".
std::unique_ptr<Engine> make_evaluator_engine(const EngineInfo& info, const interp::KernelProvider* kernels);

}  // namespace fragcheck::engines
