// The Phong oracle's engines (phong_engine.h): the scene's model for reference/phong, and its
// two ways to find the surface point of a pixel.
#include "engines/phong_engine.h"

#include "base/stopwatch.h"
#include "engines/reference_texture.h"
#include "reference/phong/phong.h"
#include "reference/phong/raycast.h"
#include "texture/texel_format.h"

namespace fragcheck::engines {

namespace {

/// The scene's lighting as the oracle's model; `to_space` moves lights into the space the
/// shader's inputs are in (the view matrix for eye space, the identity for world space).
/// `texture` must outlive the model.
reference::PhongModel phong_model(const scene::Scene& scene, const scene::PreparedScene& prepared, const glm::dmat4& to_space,
                                  reference::Texture2D* texture) {
  reference::PhongModel m;
  const scene::MaterialDesc& mat = *scene.material;
  m.material.emissive = mat.emissive;
  m.material.ka = mat.ka;
  m.material.kd = mat.kd;
  m.material.ks = mat.ks;
  m.material.shininess = mat.shininess;
  m.material.alpha = mat.alpha;
  if (const scene::PreparedTexture* t = mat.diffuse_texture.empty() ? nullptr : prepared.texture(mat.diffuse_texture)) {
    // Level 0 only: texture_needs_lod refuses scenes whose lookups would need another level.
    const scene::PreparedLevel& l0 = t->levels.at(0);
    texture->levels = {to_reference_level(l0, t->format, 0, l0.width, l0.height, l0.depth)};
    m.material.diffuse_texture = texture;
    m.material.diffuse_sampler = {to_reference(t->state.min_filter), to_reference(t->state.mag_filter),
                                  to_reference(t->state.wrap_s), to_reference(t->state.wrap_t)};
  }
  m.global_ambient = scene.ambient_light;
  m.blinn = scene.phong.blinn;
  for (const scene::LightDesc& l : scene.lights) {
    reference::Light r;
    r.type = l.type == scene::LightDesc::Type::kPoint         ? reference::Light::Type::kPoint
             : l.type == scene::LightDesc::Type::kDirectional ? reference::Light::Type::kDirectional
                                                       : reference::Light::Type::kSpot;
    r.position = glm::dvec3(to_space * glm::dvec4(l.position, 1.0));
    r.direction = glm::dvec3(to_space * glm::dvec4(l.direction, 0.0));
    r.ambient = l.ambient;
    r.diffuse = l.diffuse;
    r.specular = l.specular;
    r.c1 = l.c1;
    r.c2 = l.c2;
    r.c3 = l.c3;
    r.spot_cutoff_deg = l.spot_cutoff_deg;
    r.spot_exponent = l.spot_exponent;
    m.lights.push_back(r);
  }
  return m;
}

/// The oracle's image starts as the clear colour, uncovered; shaded pixels overwrite it.
compare::EngineImage blank_image(const scene::Scene& scene) {
  compare::EngineImage img;
  img.width = scene.width;
  img.height = scene.height;
  img.exact_double = true;
  size_t n = size_t(scene.width) * scene.height;
  img.rgba.resize(n * 4);
  for (size_t p = 0; p < n; ++p)
    for (int k = 0; k < 4; ++k) img.rgba[p * 4 + k] = scene.clear_color[size_t(k)];
  img.covered.assign(n, 0);
  return img;
}

void put(compare::EngineImage* img, size_t pixel, const glm::dvec4& c) {
  for (int k = 0; k < 4; ++k) img->rgba[pixel * 4 + size_t(k)] = float(c[k]);
  img->covered[pixel] = 1;
}

bool texture_needs_lod(const scene::Scene& scene, const scene::PreparedScene& prepared, std::string* why) {
  if (!scene.material || scene.material->diffuse_texture.empty()) return false;
  const scene::PreparedTexture* t = prepared.texture(scene.material->diffuse_texture);
  if (!t) return false;
  // The oracle's diffuse texture is a 2D colour map: kd times its rgb.
  const texture::TexelFormatInfo& fi = texture::format_info(t->format);
  if (t->target != texture::TextureTarget::k2D || fi.kind != texture::TexelKind::kFloat || fi.depth) {
    *why = std::string("the diffuse texture is a ") + texture::target_name(t->target) + " " + fi.name +
           " texture; the oracle reads 2D colour textures only";
    return true;
  }
  texture::Filter min = t->state.min_filter;
  bool min_is_mag = (min == texture::Filter::kLinear && t->state.mag_filter == texture::Filter::kLinear) ||
                    (min == texture::Filter::kNearest && t->state.mag_filter == texture::Filter::kNearest);
  if (min_is_mag) return false;
  *why = "the diffuse texture's min and mag filters differ (or are mipmapped); the oracle has no level of detail";
  return true;
}

}  // namespace

std::vector<std::string> phong_capture_inputs(const scene::Scene& scene) {
  std::vector<std::string> in = {scene.phong.position_input, scene.phong.normal_input};
  if (scene.material && !scene.material->diffuse_texture.empty()) in.push_back(scene.phong.texcoord_input);
  return in;
}

bool phong_applies(const scene::Scene& scene, bool raycast, std::string* why) {
  if (scene.lights.empty() || !scene.material) {
    *why = "the scene has no lights and material for the Phong oracle";
    return false;
  }
  if (raycast) {
    if (!scene.camera.given) {
      *why = "ray casting needs the scene's camera";
      return false;
    }
    if (scene.shape.kind == scene::AnalyticShape::Kind::kNone) {
      *why = "ray casting needs generated geometry (plane, sphere or torus)";
      return false;
    }
  }
  return true;
}

bool phong_inputs_read(const scene::PreparedScene& prepared, const scene::Scene& scene, std::string* why) {
  for (const std::string& name : phong_capture_inputs(scene)) {
    bool found = false;
    for (const ir::InterfaceVar& in : prepared.program->fragment().inputs)
      if (in.name == name && in.used && in.first != ir::kNoReg) found = true;
    if (!found) {
      *why = "the fragment shader does not read '" + name + "' (phong.position/normal/texcoord name the inputs)";
      return false;
    }
  }
  return true;
}

EngineRun run_phong_interpolated(const scene::Scene& scene, const scene::PreparedScene& prepared,
                                 const interp::FragmentCapture& capture) {
  EngineRun run;
  run.name = "phong";
  run.detail = std::string("analytic ") + (scene.phong.blinn ? "Blinn-" : "") +
               "Phong in double on the interpreter's interpolated inputs";
  std::string why;
  if (!phong_applies(scene, false, &why) || texture_needs_lod(scene, prepared, &why)) {
    run.error = why;
    return run;
  }
  Stopwatch t0;
  glm::dmat4 to_space = scene.phong.eye_space ? scene.camera.view : glm::dmat4(1.0);
  glm::dvec3 eye = scene.phong.eye_space ? glm::dvec3(0.0) : scene.camera.eye;
  reference::Texture2D texture;
  reference::PhongModel model = phong_model(scene, prepared, to_space, &texture);
  run.setup_ms = t0.ms();
  Stopwatch t1;
  run.image = blank_image(scene);
  bool textured = capture.offsets.size() >= 3;
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      size_t pixel = size_t(y) * scene.width + x;
      if (!capture.covered[pixel]) continue;
      const float* rec = capture.at(x, y);
      const float* p = rec + capture.offsets[0];
      const float* n = rec + capture.offsets[1];
      reference::SurfaceSample s;
      s.position = {p[0], p[1], p[2]};
      s.normal = {n[0], n[1], n[2]};
      if (textured) s.texcoord = {rec[capture.offsets[2]], rec[capture.offsets[2] + 1]};
      put(&run.image, pixel, reference::shade(model, s, eye));
    }
  run.render_ms = t1.ms();
  run.total_ms = run.setup_ms + run.render_ms;
  run.ok = true;
  return run;
}

EngineRun run_phong_raycast(const scene::Scene& scene, const scene::PreparedScene& prepared) {
  EngineRun run;
  run.name = "phong-raycast";
  std::string why;
  if (!phong_applies(scene, true, &why) || texture_needs_lod(scene, prepared, &why)) {
    run.error = why;
    return run;
  }
  Stopwatch t0;
  reference::Texture2D texture;
  reference::PhongModel model = phong_model(scene, prepared, glm::dmat4(1.0), &texture);
  reference::Camera camera{scene.camera.view, scene.camera.projection, scene.width, scene.height};
  reference::AnalyticSurface surface;
  surface.kind = scene.shape.kind == scene::AnalyticShape::Kind::kPlane    ? reference::AnalyticSurface::Kind::kPlane
                 : scene.shape.kind == scene::AnalyticShape::Kind::kSphere ? reference::AnalyticSurface::Kind::kSphere
                                                                    : reference::AnalyticSurface::Kind::kTorus;
  surface.model = scene.model;
  surface.radius = scene.shape.radius;
  surface.major_radius = scene.shape.major_radius;
  surface.minor_radius = scene.shape.minor_radius;
  surface.size = scene.shape.size;
  // Culling back faces hides the inside of closed surfaces and the back of a plane, as the
  // rasterizer does.
  surface.one_sided = scene.cull == interp::RenderState::Cull::kBack;
  run.detail = std::string("analytic ") + (scene.phong.blinn ? "Blinn-" : "") + "Phong in double on the ray-cast " +
               (scene.shape.kind == scene::AnalyticShape::Kind::kSphere  ? "sphere"
                : scene.shape.kind == scene::AnalyticShape::Kind::kTorus ? "torus"
                                                                  : "plane");
  std::vector<reference::AnalyticSurface> surfaces = {surface};
  run.setup_ms = t0.ms();
  Stopwatch t1;
  run.image = blank_image(scene);
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      reference::RayHit hit = reference::cast_pixel(camera, surfaces, x, y);
      if (!hit.hit) continue;
      put(&run.image, size_t(y) * scene.width + x, reference::shade(model, hit.sample, scene.camera.eye));
    }
  run.render_ms = t1.ms();
  run.total_ms = run.setup_ms + run.render_ms;
  run.ok = true;
  return run;
}

namespace {

class PhongEngine : public Engine {
 public:
  using Engine::Engine;

  bool applies(const EngineInput& in, std::string* why) const override {
    return phong_applies(in.scene, false, why) && phong_inputs_read(in.prepared, in.scene, why);
  }
  std::vector<std::string> capture_inputs(const EngineInput& in) const override {
    return phong_capture_inputs(in.scene);
  }
  EngineRun run(const EngineInput& in) override {
    std::string why;
    if (!phong_inputs_read(in.prepared, in.scene, &why)) return failed(why);
    if (!in.capture || in.capture->covered.empty())
      return failed("the interpreter produced no inputs for the oracle");
    return run_phong_interpolated(in.scene, in.prepared, *in.capture);
  }
};

class PhongRaycastEngine : public Engine {
 public:
  using Engine::Engine;

  bool applies(const EngineInput& in, std::string* why) const override { return phong_applies(in.scene, true, why); }
  EngineRun run(const EngineInput& in) override { return run_phong_raycast(in.scene, in.prepared); }
};

}  // namespace

std::unique_ptr<Engine> make_phong_engine(const EngineInfo& info) { return std::make_unique<PhongEngine>(info); }
std::unique_ptr<Engine> make_phong_raycast_engine(const EngineInfo& info) {
  return std::make_unique<PhongRaycastEngine>(info);
}

}  // namespace fragcheck::engines
