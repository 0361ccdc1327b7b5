// A GL implementation as an engine: the prepared scene becomes a plain-data request
// (reference/gl_renderer.h), so the GL side receives the same texts, vertices, uniform values
// and texels as the interpreter. Mesa's llvmpipe (default and "exact": fp16 lowering and 8-bit
// filtering off) and softpipe run in a persistent worker process each (reference/mesa).
#pragma once

#include <memory>

#include "engines/engine.h"
#include "reference/gl_renderer.h"
#include "reference/mesa/osmesa_renderer.h"

namespace fragcheck::engines {

/// The scene as a GL implementation receives it: the shader texts as written, vertex arrays,
/// uniform leaves, textures by unit with every level given explicitly.
reference::GlRenderRequest gl_request(const scene::Scene& scene, const scene::PreparedScene& prepared);

/// One render on `renderer`, its times and image as an engine run.
EngineRun run_gl(reference::GlRenderer& renderer, const scene::Scene& scene, const scene::PreparedScene& prepared);

/// The registry's factory: the renderer (and its worker process) is made on the first run and
/// kept for the engine's lifetime, so a runner that keeps the engine pays the start-up once.
std::unique_ptr<Engine> make_gl_engine(const EngineInfo& info, const reference::OsmesaOptions& options);

}  // namespace fragcheck::engines
