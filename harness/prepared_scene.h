// A scene made ready for any engine: shader texts read, the program compiled once (its types
// and DCE decide which uniforms and textures matter), uniform values flattened, the textures
// live samplers use loaded as RGBA8 and given units. The interpreter, the Mesa renderer and the
// oracles all start from this, so they receive the same numbers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "harness/image_io.h"
#include "harness/scene.h"
#include "interp/program.h"
#include "interp/renderer.h"

namespace fragcheck::harness {

struct PreparedUniform {
  std::string name;            // top-level GLSL name
  ir::Type type;
  std::vector<double> values;  // slot_count() numbers in register order (matrices column-major)
};

struct PreparedTexture {
  std::string sampler;  // sampler uniform name
  int unit = 0;
  Image8 image;              // level 0, as loaded
  // Levels 1..n down to 1x1, built with Mesa's glGenerateMipmap arithmetic (texture_mipmap.h)
  // when the min filter is mipmapped, else empty; every engine receives these same texels.
  std::vector<Image8> mips;
  interp::SamplerState state;
};

struct PreparedScene {
  std::string vertex_text, fragment_text;
  std::unique_ptr<interp::Program> program;
  std::vector<PreparedUniform> uniforms;
  std::vector<PreparedTexture> textures;
  interp::Api api = interp::Api::kGles2;
  double read_ms = 0, compile_ms = 0, textures_ms = 0;

  const PreparedTexture* texture(const std::string& sampler) const;
};

/// Errors name the scene field; warnings (a uniform the shaders do not declare) go to `diags`
/// as well and do not fail.
bool prepare_scene(const Scene& scene, PreparedScene* out, Diagnostics* diags);

/// A uniform's GL leaves ("lights[1].color", "m") with their values, for GL implementations
/// that set uniforms leaf by leaf.
struct UniformLeaf {
  std::string name;
  std::vector<double> values;
};
std::vector<UniformLeaf> uniform_leaves(const PreparedUniform& u);

/// The render state the interpreter uses for the scene (api, depth, cull, threads).
interp::RenderState render_state(const Scene& scene, const PreparedScene& prepared, int threads);

}  // namespace fragcheck::harness
