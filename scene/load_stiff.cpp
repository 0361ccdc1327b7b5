// The "stiff" section of a scene: generators of the stiff and extreme cases that precision
// bugs hide in (docs/scene-format.md, "Stiff cases"). Each one moves what the rest of the file
// placed, the camera, the lights and the model, so that in exact arithmetic the picture is the
// one the scene describes, or changes only as the generator says (a grazing angle); what
// moves is only the numbers the shaders compute with. Every field is a plain number or
// vector, so `fragcheck stability --sweep stiff.light_angle=0,80,89.99` sweeps it.
//
// Order: light_distance, light_angle, view_angle, world_scale, world_offset. The angles are
// measured at the camera's target, from the direction towards the eye: the normal of a
// surface facing the camera there.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/fields.h"

namespace fragcheck::scene::detail {

using nlohmann::json;

namespace {

/// An angle in [0, 90) degrees (90 itself would put the light or eye in the surface's plane).
bool angle_field(SceneErrors& err, const json& s, const char* key, double* out) {
  if (!number_field(err, s, {"stiff", key}, 0, out)) return false;
  if (*out < 0 || *out >= 90) {
    err.error({"stiff", key}, std::string("stiff.") + key + " must be in [0, 90) degrees");
    return false;
  }
  return true;
}

/// A unit vector perpendicular to `axis`, from `hint` (the camera's up): the direction the
/// angles turn towards.
glm::dvec3 perpendicular(const glm::dvec3& axis, const glm::dvec3& hint) {
  glm::dvec3 p = hint - glm::dot(hint, axis) * axis;
  if (glm::length(p) < 1e-12) p = glm::cross(axis, glm::dvec3(1, 0, 0));
  if (glm::length(p) < 1e-12) p = glm::cross(axis, glm::dvec3(0, 1, 0));
  return glm::normalize(p);
}

}  // namespace

bool apply_stiff(SceneErrors& err, const json& s, Scene* scene) {
  if (!s.is_object()) {
    err.error("stiff", "stiff must be an object of generators (docs/scene-format.md)");
    return false;
  }
  static const char* const kKnown[] = {"light_distance", "light_angle", "view_angle", "world_scale", "world_offset"};
  for (auto it = s.begin(); it != s.end(); ++it)
    if (std::find(std::begin(kKnown), std::end(kKnown), it.key()) == std::end(kKnown)) {
      err.error({"stiff", it.key()}, "unknown stiff generator '" + it.key() +
                                          "' (light_distance, light_angle, view_angle, world_scale, world_offset)");
      return false;
    }
  Camera& cam = scene->camera;
  if (!cam.look_at) {
    err.error("stiff", "stiff cases move the camera: it needs the look-at form (eye, target, up), not matrices");
    return false;
  }
  const glm::dvec3 target = cam.target;
  const glm::dvec3 to_eye = glm::normalize(cam.eye - target);  // the facing surface's normal
  const glm::dvec3 up = perpendicular(to_eye, cam.up);

  if (s.contains("light_distance")) {
    // Light distances 10^-4 to 10^6: each point or spot light along its own direction from
    // the target.
    double d;
    if (!number_field(err, s, {"stiff", "light_distance"}, 1, &d, true)) return false;
    for (LightDesc& l : scene->lights) {
      if (l.type == LightDesc::Type::kDirectional) continue;
      glm::dvec3 dir = l.position - target;
      l.position = target + d * (glm::length(dir) > 0 ? glm::normalize(dir) : to_eye);
    }
  }
  if (s.contains("light_angle")) {
    // Grazing light: every light at this angle from the facing normal, turned towards the
    // camera's up, at its distance from the target.
    double a;
    if (!angle_field(err, s, "light_angle", &a)) return false;
    const double r = glm::radians(a);
    const glm::dvec3 dir = std::cos(r) * to_eye + std::sin(r) * up;
    for (LightDesc& l : scene->lights) {
      if (l.type == LightDesc::Type::kDirectional) {
        l.direction = -dir;
      } else {
        double d = glm::length(l.position - target);
        l.position = target + (d > 0 ? d : 1.0) * dir;
        if (l.type == LightDesc::Type::kSpot) l.direction = -dir;
      }
    }
  }
  if (s.contains("view_angle")) {
    // Grazing view: the eye turned about the target by this angle, towards the camera's right,
    // at its distance; a plane facing the camera is then seen at that angle from its normal.
    double a;
    if (!angle_field(err, s, "view_angle", &a)) return false;
    const double r = glm::radians(a);
    const glm::dvec3 right = glm::normalize(glm::cross(up, to_eye));
    const double d = glm::length(cam.eye - target);
    cam.eye = target + d * (std::cos(r) * to_eye + std::sin(r) * right);
  }
  if (s.contains("world_scale")) {
    // Everything scaled about the target (model, eye, lights, near and far), so the image is
    // the same in exact arithmetic: 1e-40 puts every position in binary32's subnormals.
    double k;
    if (!number_field(err, s, {"stiff", "world_scale"}, 1, &k, true)) return false;
    scene->model = glm::translate(glm::dmat4(1.0), target) * glm::scale(glm::dmat4(1.0), glm::dvec3(k)) *
                   glm::translate(glm::dmat4(1.0), -target) * scene->model;
    cam.eye = target + k * (cam.eye - target);
    cam.near *= k;
    cam.far *= k;
    for (LightDesc& l : scene->lights) l.position = target + k * (l.position - target);
  }
  if (s.contains("world_offset")) {
    // World offsets up to 10^6: model, camera and lights moved together, the picture unchanged.
    glm::dvec3 o;
    if (!vec3_field(err, s, {"stiff", "world_offset"}, {0, 0, 0}, &o)) return false;
    scene->model = glm::translate(glm::dmat4(1.0), o) * scene->model;
    cam.eye += o;
    cam.target += o;
    for (LightDesc& l : scene->lights) l.position += o;
  }
  if (glm::length(glm::cross(cam.target - cam.eye, cam.up)) == 0 || !(cam.near > 0) || !(cam.far > cam.near)) {
    err.error("stiff", "the stiff generators left no valid camera (eye on the up axis, or near/far out of range)");
    return false;
  }
  cam.view = glm::lookAt(cam.eye, cam.target, cam.up);
  cam.projection = glm::perspective(glm::radians(cam.fovy_deg), cam.aspect, cam.near, cam.far);
  return true;
}

}  // namespace fragcheck::scene::detail
