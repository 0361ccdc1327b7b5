// The scene's world: camera, model transform, lights, material, the Phong oracle's reading of
// the shader, tolerances, and the uniforms derived from them.
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/fields.h"

namespace fragcheck::scene::detail {

using nlohmann::json;

namespace {

constexpr size_t kMaxLights = 16;

bool parse_camera(SceneErrors& err, const json& c, Scene* scene) {
  Camera& cam = scene->camera;
  cam.given = true;
  if (c.contains("view") || c.contains("projection")) {
    if (!c.contains("view") || !mat4_value(c["view"], &cam.view)) {
      err.error({"camera", "view"}, "camera.view must be a 4x4 matrix (16 numbers, column-major)");
      return false;
    }
    if (!c.contains("projection") || !mat4_value(c["projection"], &cam.projection)) {
      err.error({"camera", "projection"}, "camera.projection must be a 4x4 matrix (16 numbers, column-major)");
      return false;
    }
    glm::dmat4 inv = glm::inverse(cam.view);
    cam.eye = glm::dvec3(inv[3]) / inv[3][3];
    return true;
  }
  glm::dvec3 target, up;
  double fovy, near, far, aspect;
  if (!vec3_field(err, c, {"camera", "eye"}, {0, 0, 3}, &cam.eye) ||
      !vec3_field(err, c, {"camera", "target"}, {0, 0, 0}, &target) ||
      !vec3_field(err, c, {"camera", "up"}, {0, 1, 0}, &up) ||
      !number_field(err, c, {"camera", "fovy"}, 45, &fovy, true) ||
      !number_field(err, c, {"camera", "near"}, 0.1, &near, true) ||
      !number_field(err, c, {"camera", "far"}, 100, &far, true) ||
      !number_field(err, c, {"camera", "aspect"}, double(scene->width) / scene->height, &aspect, true))
    return false;
  if (fovy >= 180) {
    err.error({"camera", "fovy"}, "camera.fovy must be below 180 degrees");
    return false;
  }
  if (far <= near) {
    err.error({"camera", "far"}, "camera.far must be greater than camera.near");
    return false;
  }
  glm::dvec3 forward = target - cam.eye;
  if (glm::length(forward) == 0 || glm::length(glm::cross(forward, up)) == 0) {
    err.error({"camera", "target"}, "camera: eye, target and up must span a view (target != eye, up not along the view)");
    return false;
  }
  cam.view = glm::lookAt(cam.eye, target, up);
  cam.projection = glm::perspective(glm::radians(fovy), aspect, near, far);
  cam.look_at = true;
  cam.target = target;
  cam.up = up;
  cam.fovy_deg = fovy;
  cam.near = near;
  cam.far = far;
  cam.aspect = aspect;
  return true;
}

bool parse_model(SceneErrors& err, const json& m, Scene* scene) {
  if (!m.is_object()) {
    err.error("model", "model must be an object with translate / rotate / scale, or matrix");
    return false;
  }
  if (m.contains("matrix")) {
    if (!mat4_value(m["matrix"], &scene->model)) {
      err.error({"model", "matrix"}, "model.matrix must be a 4x4 matrix (16 numbers, column-major)");
      return false;
    }
    return true;
  }
  glm::dvec3 t, s;
  if (!vec3_field(err, m, {"model", "translate"}, {0, 0, 0}, &t)) return false;
  if (m.contains("scale") && m["scale"].is_number()) {
    double k;
    if (!number_field(err, m, {"model", "scale"}, 1, &k)) return false;
    s = glm::dvec3(k);
  } else if (!vec3_field(err, m, {"model", "scale"}, {1, 1, 1}, &s)) {
    return false;
  }
  glm::dmat4 r(1.0);
  if (m.contains("rotate")) {
    const json& a = m["rotate"];
    bool ok = a.is_array() && a.size() == 4 &&
              std::all_of(a.begin(), a.end(), [](const json& x) { return x.is_number() && std::isfinite(x.get<double>()); });
    glm::dvec3 axis = ok ? glm::dvec3(a[1].get<double>(), a[2].get<double>(), a[3].get<double>()) : glm::dvec3(0);
    if (!ok || glm::length(axis) == 0) {
      err.error({"model", "rotate"}, "model.rotate must be [degrees, axis x, axis y, axis z] with a non-zero axis");
      return false;
    }
    r = glm::rotate(glm::dmat4(1.0), glm::radians(a[0].get<double>()), glm::normalize(axis));
  }
  scene->model = glm::translate(glm::dmat4(1.0), t) * r * glm::scale(glm::dmat4(1.0), s);
  return true;
}

bool parse_light(SceneErrors& err, const json& l, size_t i, LightDesc* out) {
  if (!l.is_object()) {
    err.error("lights", "lights[" + std::to_string(i) + "] must be an object");
    return false;
  }
  std::string type = l.value("type", "point");
  if (type == "point") out->type = LightDesc::Type::kPoint;
  else if (type == "directional") out->type = LightDesc::Type::kDirectional;
  else if (type == "spot") out->type = LightDesc::Type::kSpot;
  else {
    err.error({"lights", "type"}, "lights[" + std::to_string(i) + "].type must be point, directional or spot");
    return false;
  }
  if (!vec3_field(err, l, {"lights", "position"}, {0, 0, 0}, &out->position) ||
      !vec3_field(err, l, {"lights", "direction"}, {0, 0, -1}, &out->direction) ||
      !vec3_field(err, l, {"lights", "ambient"}, {0, 0, 0}, &out->ambient) ||
      !vec3_field(err, l, {"lights", "diffuse"}, {1, 1, 1}, &out->diffuse) ||
      !vec3_field(err, l, {"lights", "specular"}, {1, 1, 1}, &out->specular) ||
      !number_field(err, l, {"lights", "spot_cutoff"}, 180, &out->spot_cutoff_deg) ||
      !number_field(err, l, {"lights", "spot_exponent"}, 0, &out->spot_exponent))
    return false;
  if (out->type != LightDesc::Type::kPoint && glm::length(out->direction) == 0) {
    err.error({"lights", "direction"}, "lights[" + std::to_string(i) + "].direction must not be zero");
    return false;
  }
  if (out->spot_cutoff_deg < 0 || (out->spot_cutoff_deg > 90 && out->spot_cutoff_deg != 180)) {
    err.error({"lights", "spot_cutoff"}, "spot_cutoff must be in [0, 90] degrees, or 180 (no cutoff), as in GL");
    return false;
  }
  glm::dvec3 att{1, 0, 0};
  if (!vec3_field(err, l, {"lights", "attenuation"}, att, &att)) return false;
  if (att.x < 0 || att.y < 0 || att.z < 0 || att == glm::dvec3(0)) {
    err.error({"lights", "attenuation"}, "attenuation [c1, c2, c3] must be non-negative and not all zero");
    return false;
  }
  out->c1 = att.x;
  out->c2 = att.y;
  out->c3 = att.z;
  return true;
}

bool parse_material(SceneErrors& err, const json& m, Scene* scene) {
  if (!m.is_object()) {
    err.error("material", "material must be an object");
    return false;
  }
  MaterialDesc mat;
  auto opt = [&](const char* key, std::optional<glm::dvec3>* out) {
    if (!m.contains(key)) return true;
    glm::dvec3 v;
    if (!vec3_field(err, m, {"material", key}, {0, 0, 0}, &v)) return false;
    *out = v;
    return true;
  };
  if (!opt("emissive", &mat.emissive) || !opt("ambient", &mat.ka) || !opt("diffuse", &mat.kd) ||
      !opt("specular", &mat.ks) || !number_field(err, m, {"material", "shininess"}, 0, &mat.shininess) ||
      !number_field(err, m, {"material", "alpha"}, 1, &mat.alpha))
    return false;
  if (mat.shininess < 0) {
    err.error({"material", "shininess"}, "material.shininess must not be negative");
    return false;
  }
  if (m.contains("diffuse_texture")) {
    if (!m["diffuse_texture"].is_string()) {
      err.error({"material", "diffuse_texture"}, "material.diffuse_texture must name a sampler");
      return false;
    }
    mat.diffuse_texture = m["diffuse_texture"].get<std::string>();
  }
  scene->material = mat;
  return true;
}

bool parse_phong(SceneErrors& err, const json& p, Scene* scene) {
  if (!p.is_object()) {
    err.error("phong", "phong must be an object");
    return false;
  }
  PhongDesc& d = scene->phong;
  std::string model = p.value("model", "phong");
  if (model != "phong" && model != "blinn") {
    err.error({"phong", "model"}, "phong.model must be phong or blinn");
    return false;
  }
  d.blinn = model == "blinn";
  d.position_input = p.value("position", d.position_input);
  d.normal_input = p.value("normal", d.normal_input);
  d.texcoord_input = p.value("texcoord", d.texcoord_input);
  std::string space = p.value("space", "world");
  if (space != "world" && space != "eye") {
    err.error({"phong", "space"}, "phong.space must be world or eye");
    return false;
  }
  d.eye_space = space == "eye";
  return true;
}

bool parse_tolerance(SceneErrors& err, const json& t, Scene* scene) {
  if (!t.is_object()) {
    err.error("tolerance", "tolerance must be an object");
    return false;
  }
  int64_t steps, channels;
  if (!int_field(err, t, {"tolerance", "rgba8_steps"}, 1, 0, 255, &steps) ||
      !int_field(err, t, {"tolerance", "channels"}, 4, 3, 4, &channels) ||
      !number_field(err, t, {"tolerance", "abs"}, -1, &scene->tolerance.abs))
    return false;
  scene->tolerance.rgba8_steps = int(steps);
  scene->tolerance.channels = int(channels);
  return true;
}

}  // namespace

bool parse_world(SceneErrors& err, const json& j, Scene* scene) {
  if (j.contains("camera")) {
    if (!j["camera"].is_object()) {
      err.error("camera", "camera must be an object");
      return false;
    }
    if (!parse_camera(err, j["camera"], scene)) return false;
  }
  if (j.contains("model") && !parse_model(err, j["model"], scene)) return false;
  if (!vec3_field(err, j, {"ambient_light"}, {0, 0, 0}, &scene->ambient_light)) return false;
  if (j.contains("lights")) {
    const json& ls = j["lights"];
    if (!ls.is_array() || ls.size() > kMaxLights) {
      err.error("lights", "lights must be an array of at most " + std::to_string(kMaxLights) + " lights");
      return false;
    }
    for (size_t i = 0; i < ls.size(); ++i) {
      LightDesc l;
      if (!parse_light(err, ls[i], i, &l)) return false;
      scene->lights.push_back(l);
    }
  }
  if (j.contains("material") && !parse_material(err, j["material"], scene)) return false;
  if (scene->material && !scene->material->diffuse_texture.empty() &&
      !scene->samplers.count(scene->material->diffuse_texture)) {
    err.error({"material", "diffuse_texture"},
              "material.diffuse_texture names '" + scene->material->diffuse_texture + "', which is not in samplers");
    return false;
  }
  if (j.contains("phong") && !parse_phong(err, j["phong"], scene)) return false;
  if (j.contains("tolerance") && !parse_tolerance(err, j["tolerance"], scene)) return false;
  if (j.contains("stiff") && !apply_stiff(err, j["stiff"], scene)) return false;
  return true;
}

}  // namespace fragcheck::scene::detail

namespace fragcheck::scene {

namespace {

void push(std::vector<double>* out, const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out->push_back(m[c][r]);
}
void push(std::vector<double>* out, const glm::dmat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out->push_back(m[c][r]);
}
void push(std::vector<double>* out, const glm::dvec3& v) { out->insert(out->end(), {v.x, v.y, v.z}); }

}  // namespace

bool derived_uniform(const Scene& scene, const std::string& name, std::vector<double>* out, std::string* why) {
  const Camera& cam = scene.camera;
  out->clear();
  if (name == "model") push(out, scene.model);
  else if (name == "view") push(out, cam.view);
  else if (name == "projection") push(out, cam.projection);
  else if (name == "view_projection") push(out, cam.projection * cam.view);
  else if (name == "model_view") push(out, cam.view * scene.model);
  else if (name == "model_view_projection") push(out, cam.projection * cam.view * scene.model);
  else if (name == "normal_matrix") push(out, glm::inverseTranspose(glm::dmat3(scene.model)));
  else if (name == "eye_normal_matrix") push(out, glm::inverseTranspose(glm::dmat3(cam.view * scene.model)));
  else if (name == "eye_position") push(out, cam.eye);
  else if (name == "ambient_light") push(out, scene.ambient_light);
  else if (name.rfind("light", 0) == 0) {
    // light[i].field, or light.field for light[0]
    size_t i = 0, dot = name.find('.');
    std::string head = name.substr(0, dot);
    if (head != "light") {
      if (head.size() < 8 || head.compare(0, 6, "light[") != 0 || head.back() != ']') {
        *why = "unknown light binding '" + name + "' (light[i].field)";
        return false;
      }
      std::string idx = head.substr(6, head.size() - 7);
      if (idx.empty() || idx.size() > 2 || !std::all_of(idx.begin(), idx.end(), ::isdigit)) {
        *why = "bad light index in '" + name + "'";
        return false;
      }
      i = size_t(std::stoi(idx));
    }
    if (i >= scene.lights.size()) {
      *why = "'" + name + "' names light " + std::to_string(i) + " but the scene has " +
             std::to_string(scene.lights.size()) + " light(s)";
      return false;
    }
    const LightDesc& l = scene.lights[i];
    std::string f = dot == std::string::npos ? "" : name.substr(dot + 1);
    if (f == "position") push(out, l.position);
    else if (f == "direction") push(out, l.direction);
    else if (f == "ambient") push(out, l.ambient);
    else if (f == "diffuse") push(out, l.diffuse);
    else if (f == "specular") push(out, l.specular);
    else if (f == "attenuation") push(out, glm::dvec3(l.c1, l.c2, l.c3));
    else if (f == "spot_cutoff") out->push_back(l.spot_cutoff_deg);
    else if (f == "spot_cos_cutoff") out->push_back(std::cos(glm::radians(l.spot_cutoff_deg)));
    else if (f == "spot_exponent") out->push_back(l.spot_exponent);
    else {
      *why = "unknown light field in '" + name +
             "' (position, direction, ambient, diffuse, specular, attenuation, spot_cutoff, spot_cos_cutoff, spot_exponent)";
      return false;
    }
  } else if (name.rfind("material.", 0) == 0) {
    if (!scene.material) {
      *why = "'" + name + "' is bound but the scene has no material";
      return false;
    }
    const MaterialDesc& m = *scene.material;
    std::string f = name.substr(9);
    auto colour = [&](const std::optional<glm::dvec3>& c) {
      if (!c) {
        *why = "'" + name + "' is bound but the material does not set it";
        return false;
      }
      push(out, *c);
      return true;
    };
    if (f == "emissive") return colour(m.emissive);
    if (f == "ambient") return colour(m.ka);
    if (f == "diffuse") return colour(m.kd);
    if (f == "specular") return colour(m.ks);
    if (f == "shininess") out->push_back(m.shininess);
    else if (f == "alpha") out->push_back(m.alpha);
    else {
      *why = "unknown material field in '" + name + "' (emissive, ambient, diffuse, specular, shininess, alpha)";
      return false;
    }
  } else {
    *why = "unknown binding '" + name +
           "' (model, view, projection, view_projection, model_view, model_view_projection, normal_matrix, "
           "eye_normal_matrix, eye_position, ambient_light, light[i].*, material.*)";
    return false;
  }
  return true;
}

}  // namespace fragcheck::scene
