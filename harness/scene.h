// Scene files: JSON (comments allowed) naming the shaders, geometry, uniforms, textures and
// output size. `render_scene` draws one with the interpreter.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "interp/renderer.h"
#include "ir/diagnostic.h"

namespace fragcheck::harness {

struct SamplerBinding {
  std::string image;  // resolved path
  interp::SamplerState state;
  std::string field;  // "samplers.s_tex0", for diagnostics
};

struct Scene {
  std::string path;                 // the scene file
  std::string text;                 // its contents, for locating fields in diagnostics
  int width = 256, height = 256;
  std::string vertex_shader, fragment_shader;  // resolved paths
  std::array<float, 4> clear_color{0, 0, 0, 1};
  interp::Topology topology = interp::Topology::kTriangles;
  std::vector<interp::VertexAttrib> attribs;
  std::vector<uint32_t> indices;
  uint32_t vertex_count = 0;
  nlohmann::json uniforms = nlohmann::json::object();
  std::map<std::string, SamplerBinding> samplers;
  bool depth_test = false;
  std::string api;  // "gles2", "gles3", "gl"; empty = from the fragment shader's version
  interp::RenderState::Cull cull = interp::RenderState::Cull::kNone;
};

/// Largest accepted image side, pixel count and vertex count (hostile scene files). The
/// framebuffer keeps float RGBA and depth: 20 bytes a pixel, 320 MB at the pixel limit.
constexpr int kMaxImageSize = 16384;
constexpr uint64_t kMaxPixels = uint64_t(4096) * 4096;
constexpr uint32_t kMaxVertices = 1u << 24;

bool load_scene(const std::string& path, Scene* scene, Diagnostics* diags);

struct StageTimes {
  double compile_ms = 0, textures_ms = 0, vertex_ms = 0, fragment_ms = 0;
};

/// Compile the scene's shaders, bind everything and draw into `fb` (sized by the scene).
bool render_scene(const Scene& scene, int threads, interp::Framebuffer* fb, StageTimes* times,
                  Diagnostics* diags);

}  // namespace fragcheck::harness
