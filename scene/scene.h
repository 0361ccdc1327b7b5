// Scene files: JSON (comments allowed) naming the shaders, geometry, uniforms, textures and
// output size.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "ir/precision_policy.h"
#include "ir/ub_policy.h"
#include "interp/renderer.h"
#include "texture/texel_format.h"
#include "base/diagnostic.h"

namespace fragcheck::scene {

/// Generated texels (docs/scene-format.md "pattern"): deterministic, no file.
struct TexturePattern {
  enum class Kind : uint8_t { kChecker, kGradient, kNoise, kNumbered } kind = Kind::kChecker;
  int width = 8, height = 8;
  int depth = 1;       // 3d slices / 2d_array layers at level 0 (cube: 6 faces, 2d: 1)
  uint32_t seed = 0;   // noise only
  int levels = 1;      // levels the pattern gives itself (0 = the full chain down to 1x1)
  bool levels_given = false;  // "levels" present: the chain is the pattern's, never generated
};

/// The files of one mip level: one (2d), six faces in GL's order (cube), or the slices/layers
/// (3d, 2d_array); resolved paths. `field` is the scene field that names them.
struct TextureLevelFiles {
  std::vector<std::string> files;
  std::string field;               // "samplers.s.image", "samplers.s.levels[2]", ...
  std::vector<std::string> names;  // the files as the scene spells them (to find their line)
};

struct SamplerBinding {
  std::string image;  // resolved path of "image" (2d), empty for the other sources
  texture::TextureTarget target = texture::TextureTarget::k2D;
  texture::TexelFormat format = texture::TexelFormat::kRgba8;
  /// Where the texels come from: exactly one of the scene's texel fields.
  enum class Source : uint8_t { kImage, kFaces, kLayers, kLevels, kPattern } source = Source::kImage;
  /// kImage/kFaces/kLayers: level 0 only (an image file may hold more levels); kLevels: every
  /// level, level 0 first.
  std::vector<TextureLevelFiles> levels;
  TexturePattern pattern;  // kPattern
  texture::SamplerState state;
  std::string field;  // "samplers.s_tex0", for diagnostics
  std::string name;   // "s_tex0"
};

/// The camera, in double so that the oracles see the exact matrices; the uniforms derived from
/// it are rounded to float only when they are bound.
struct Camera {
  bool given = false;
  glm::dmat4 view{1.0}, projection{1.0};
  glm::dvec3 eye{0.0};  // world-space eye position (from look-at, or the inverse view)
  // The look-at form's parameters (look_at false for a camera given as matrices), which the
  // stiff-case generators move.
  bool look_at = false;
  glm::dvec3 target{0.0}, up{0.0, 1.0, 0.0};
  double fovy_deg = 45, near = 0.1, far = 100, aspect = 1;
};

/// Scene lights and material: bound to shader uniforms by name ("light[0].position") and read
/// by the analytic Phong oracle. Absent material coefficients switch their term off.
struct LightDesc {
  enum class Type { kPoint, kDirectional, kSpot } type = Type::kPoint;
  glm::dvec3 position{0.0}, direction{0.0, 0.0, -1.0};
  glm::dvec3 ambient{0.0}, diffuse{1.0}, specular{1.0};
  double c1 = 1, c2 = 0, c3 = 0;  // attenuation 1 / (c1 + c2 d + c3 d^2)
  double spot_cutoff_deg = 180, spot_exponent = 0;
};
struct MaterialDesc {
  std::optional<glm::dvec3> emissive, ka, kd, ks;
  double shininess = 0, alpha = 1;
  std::string diffuse_texture;  // sampler name whose texture multiplies kd, or empty
};

/// How the Phong oracle reads a scene: which fragment inputs carry the surface point (mode a)
/// and in which space, and which analytic surface the geometry is (mode b).
struct PhongDesc {
  bool blinn = false;
  std::string position_input = "v_worldpos", normal_input = "v_normal", texcoord_input = "v_texcoord";
  bool eye_space = false;  // inputs in eye space: lights and eye are moved by the view matrix
};

/// A generated surface the ray caster can intersect exactly (object space, before `model`).
struct AnalyticShape {
  enum class Kind { kNone, kPlane, kSphere, kTorus } kind = Kind::kNone;
  double radius = 1, major_radius = 1, minor_radius = 0.25;
  glm::dvec2 size{2.0, 2.0};
};

struct ToleranceDesc {
  int rgba8_steps = 1;  // the spec's +-1 step
  double abs = -1;      // float tolerance, < 0: not checked
  int channels = 4;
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
  /// The precision fragcheck's evaluators run the shaders at (docs/precision.md); a command's
  /// --precision replaces it.
  ir::PrecisionPolicy precision = ir::PrecisionPolicy::kFp32;
  /// What the run does about undefined operations: the command's --ub (not a file field).
  ir::UbPolicy ub = ir::UbPolicy::kOff;
  /// Fragment shader places kept at binary32 under a lower precision (fragcheck stability).
  std::vector<ir::SourceLoc> precision_exempt;
  std::vector<std::string> precision_exempt_interface;  // and uniforms/inputs read at binary32
  std::vector<ir::SourceLoc> precision_exempt_vertex;   // vertex shader places so kept
  /// Float registers in binary64 under any precision (frontend::CompileOptions::binary64).
  bool binary64 = false;
  interp::RenderState::Cull cull = interp::RenderState::Cull::kNone;

  Camera camera;
  glm::dmat4 model{1.0};
  std::vector<LightDesc> lights;
  std::optional<MaterialDesc> material;
  glm::dvec3 ambient_light{0.0};  // global Ia
  PhongDesc phong;
  AnalyticShape shape;  // what the geometry tessellates, when generated
  std::string geometry_field = "geometry";  // for messages
  int tessellation = 0;                     // generated geometry's parameter (0 = none)
  ToleranceDesc tolerance;
  nlohmann::json raw;                       // the parsed file, for re-loading with overrides
};

/// A uniform value that names scene data instead of numbers: "model", "view", "projection",
/// "view_projection", "model_view", "model_view_projection", "normal_matrix" (world-space,
/// mat3), "eye_normal_matrix" (eye space), "eye_position", "ambient_light",
/// "light[i].position|direction|ambient|diffuse|specular|attenuation|spot_cutoff|spot_cos_cutoff|spot_exponent"
/// ("light." = light[0]), "material.emissive|ambient|diffuse|specular|shininess|alpha".
/// Returns false with `why` for an unknown name.
bool derived_uniform(const Scene& scene, const std::string& name, std::vector<double>* out, std::string* why);

/// Largest accepted image side, pixel count and vertex count (hostile scene files). The
/// framebuffer keeps float RGBA and depth: 20 bytes a pixel, 320 MB at the pixel limit.
constexpr int kMaxImageSize = 16384;
constexpr uint64_t kMaxPixels = uint64_t(4096) * 4096;
constexpr uint32_t kMaxVertices = 1u << 24;

bool load_scene(const std::string& path, Scene* scene, Diagnostics* diags);
/// The same from parsed JSON (sweeps re-load a scene with one field changed).
bool load_scene_json(const std::string& path, const std::string& text, const nlohmann::json& j, Scene* scene,
                     Diagnostics* diags);


}  // namespace fragcheck::scene
