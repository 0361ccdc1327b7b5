// The engines `fragcheck compare` runs on one scene, each producing an image and its stage
// times: the interpreter, a GL implementation (Mesa through reference/gl_renderer.h), and the
// analytic Phong oracle on the interpreter's own inputs (mode a) or on ray-cast analytic
// surfaces (mode b).
#pragma once

#include <string>
#include <vector>

#include "compare/metrics.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "interp/renderer.h"
#include "reference/gl_renderer.h"

namespace fragcheck::harness {

struct EngineRun {
  std::string name;    // "interp", "mesa-llvmpipe", "phong", "phong-raycast", ...
  std::string detail;  // GL renderer string, settings, what the oracle evaluated
  bool ok = false;
  std::string error;   // why the engine produced no image
  compare::EngineImage image;
  // Wall times, milliseconds. setup: what precedes compiling (context, scene preparation);
  // render: the draw (or the oracle's evaluation); readback: getting the pixels out.
  double setup_ms = 0, compile_ms = 0, render_ms = 0, readback_ms = 0, total_ms = 0;
};

/// The render state the interpreter uses for the scene (api, depth, cull, threads).
interp::RenderState render_state(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads);

struct StageTimes {
  double compile_ms = 0, textures_ms = 0, vertex_ms = 0, fragment_ms = 0;
};

/// Compile the scene's shaders, bind everything and draw into `fb` (sized by the scene).
/// `kernels` set: the cpp engine (codegen/cpp_engine.h).
bool render_scene(const scene::Scene& scene, int threads, interp::Framebuffer* fb, StageTimes* times,
                  Diagnostics* diags, const interp::KernelProvider* kernels = nullptr);

struct InterpDraw {
  interp::DrawResult result;
};

/// Draw the prepared scene with the interpreter into `fb` (created at the scene's size), with
/// an optional per-pixel capture of fragment inputs.
/// `kernels` set: the stages run as compiled kernels (the cpp engine, codegen/cpp_engine.h).
InterpDraw draw_with_interpreter(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads,
                                 interp::FragmentCapture* capture, interp::Framebuffer* fb,
                                 const interp::KernelProvider* kernels = nullptr);

/// The interpreter as an engine. When `capture` is given, a second, untimed draw records the
/// fragment inputs it names (the same pixels: rendering is deterministic).
EngineRun run_interpreter(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads,
                          interp::FragmentCapture* capture, const interp::KernelProvider* kernels = nullptr);

/// The scene as a GL implementation receives it: the shader texts as written, vertex arrays,
/// uniform leaves, textures by unit.
reference::GlRenderRequest gl_request(const scene::Scene& scene, const scene::PreparedScene& prepared);
EngineRun run_gl(reference::GlRenderer& renderer, const scene::Scene& scene, const scene::PreparedScene& prepared);

/// Whether the scene describes what the Phong oracle needs (lights and a material), and for
/// mode b also a camera and an analytic shape; `why` says what is missing.
bool phong_applies(const scene::Scene& scene, bool raycast, std::string* why);
/// Mode a: the Phong model evaluated in double on the inputs the interpreter's rasterizer
/// produced per pixel (`capture` from run_interpreter with phong_capture_inputs()).
EngineRun run_phong_interpolated(const scene::Scene& scene, const scene::PreparedScene& prepared,
                                 const interp::FragmentCapture& capture);
std::vector<std::string> phong_capture_inputs(const scene::Scene& scene);
/// Whether the fragment shader reads the inputs mode a needs (a Gouraud shader does not).
bool phong_inputs_read(const scene::PreparedScene& prepared, const scene::Scene& scene, std::string* why);
/// Mode b: the Phong model on the analytic surface hit by a ray through each pixel centre.
EngineRun run_phong_raycast(const scene::Scene& scene, const scene::PreparedScene& prepared);

struct TextureCaseSpec;  // harness/texture_case.h
/// The exact reference sampler (reference/texture) per covered pixel, on the coordinates the
/// interpreter captured (`capture` from run_interpreter with texture_capture_inputs(spec)).
EngineRun run_texture_reference(const scene::Scene& scene, const scene::PreparedScene& prepared, const TextureCaseSpec& spec,
                                const interp::FragmentCapture& capture);

}  // namespace fragcheck::harness
