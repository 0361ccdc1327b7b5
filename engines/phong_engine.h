// The analytic Phong oracle as two engines: the scene's lights and material become
// reference/phong's model, evaluated in double either on the fragment inputs the interpreter's
// rasterizer produced ("phong", mode a: checks the shader's arithmetic alone) or on the
// analytic surface each pixel's ray hits ("phong-raycast", mode b: checks the whole pipeline,
// tessellation included).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engines/engine.h"

namespace fragcheck::engines {

/// Whether the scene describes what the oracle needs (lights and a material), and for mode b
/// also a camera and an analytic shape; `why` says what is missing.
bool phong_applies(const scene::Scene& scene, bool raycast, std::string* why);
/// The fragment inputs mode a reads: the surface position and normal, and the texture
/// coordinate when the material has a diffuse texture (named by the scene's "phong" section).
std::vector<std::string> phong_capture_inputs(const scene::Scene& scene);
/// Whether the fragment shader reads the inputs mode a needs (a Gouraud shader does not).
bool phong_inputs_read(const scene::PreparedScene& prepared, const scene::Scene& scene, std::string* why);

/// Mode a on `capture` (made with phong_capture_inputs()).
EngineRun run_phong_interpolated(const scene::Scene& scene, const scene::PreparedScene& prepared,
                                 const interp::FragmentCapture& capture);
/// Mode b: the model on the analytic surface hit by a ray through each pixel centre.
EngineRun run_phong_raycast(const scene::Scene& scene, const scene::PreparedScene& prepared);

/// The registry's factories.
std::unique_ptr<Engine> make_phong_engine(const EngineInfo& info);
std::unique_ptr<Engine> make_phong_raycast_engine(const EngineInfo& info);

}  // namespace fragcheck::engines
