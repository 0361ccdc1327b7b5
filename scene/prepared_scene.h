// A scene made ready for any engine: shader texts read, the program compiled once (its types
// and DCE decide which uniforms and textures matter), uniform values flattened, the textures
// live samplers use loaded in their formats and given units. The interpreter, the Mesa renderer and the
// oracles all start from this, so they receive the same numbers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/image_io.h"
#include "scene/scene.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "texture/texel_format.h"

namespace fragcheck::scene {

struct PreparedUniform {
  std::string name;            // top-level GLSL name
  ir::Type type;
  std::vector<double> values;  // slot_count() numbers in register order (matrices column-major)
};

/// One mip level as glTexImage2D / glTexImage3D receives it: `depth` slices (3D), layers (2D
/// array) or 6 faces (cube, GL's order +X -X +Y -Y +Z -Z) of width x height texels, row 0 = t
/// near 0, tightly packed in the format's storage layout (texture/texel_format.h).
struct PreparedLevel {
  int width = 0, height = 0;
  std::vector<uint8_t> data;
  int depth = 1;
};

struct PreparedTexture {
  std::string sampler;  // sampler uniform name
  int unit = 0;
  texture::TextureTarget target = texture::TextureTarget::k2D;
  texture::TexelFormat format = texture::TexelFormat::kRgba8;
  // Level 0 first. Levels beyond 0 are the scene's own (loaded level by level) or built with
  // Mesa's glGenerateMipmap arithmetic (texture_mipmap.h) when a live sampler's min filter is
  // mipmapped; every engine receives these same texels.
  std::vector<PreparedLevel> levels;
  texture::SamplerState state;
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


}  // namespace fragcheck::scene
