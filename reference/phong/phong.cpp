#include "reference/phong/phong.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fragcheck::reference {
namespace {

// x^n with 0^0 = 1, spelled out because GLSL's pow(0, 0) is undefined and the oracle must
// not depend on what a C library happens to return.
double power(double base, double exponent) {
  if (exponent == 0.0) return 1.0;
  if (base == 0.0) return 0.0;  // exponent > 0: checked by the caller
  return std::pow(base, exponent);
}

struct Incidence {
  glm::dvec3 to_light;  // L, unit
  double attenuation = 1;
  double spot = 1;
};

Incidence incidence(const Light& light, glm::dvec3 position) {
  Incidence in;
  if (light.type == Light::Type::kDirectional) {
    in.to_light = -glm::normalize(light.direction);
    return in;
  }
  const glm::dvec3 offset = light.position - position;
  const double distance = glm::length(offset);
  in.to_light = offset / distance;
  in.attenuation = 1.0 / (light.c1 + light.c2 * distance + light.c3 * distance * distance);
  // GL treats a cutoff of 180 as "no cone" whatever the light is called.
  if (light.type == Light::Type::kSpot && light.spot_cutoff_deg != 180.0) {
    const double cos_angle = glm::dot(-in.to_light, glm::normalize(light.direction));
    const double cos_cutoff = std::cos(light.spot_cutoff_deg * std::numbers::pi / 180.0);
    in.spot = cos_angle < cos_cutoff ? 0.0 : power(std::max(cos_angle, 0.0), light.spot_exponent);
  }
  return in;
}

}  // namespace

glm::dvec4 shade(const PhongModel& model, const SurfaceSample& sample, glm::dvec3 eye) {
  const Material& material = model.material;
  if (material.shininess < 0.0) throw std::invalid_argument("shade: negative shininess");
  for (const Light& light : model.lights) {
    if (light.spot_exponent < 0.0) throw std::invalid_argument("shade: negative spot exponent");
  }

  glm::dvec3 n = glm::normalize(sample.normal);
  const glm::dvec3 v = glm::normalize(eye - sample.position);
  if (model.two_sided && glm::dot(n, v) < 0.0) n = -n;

  std::optional<glm::dvec3> kd = material.kd;
  if (material.diffuse_texture != nullptr) {
    const glm::dvec3 texel = glm::dvec3(
        sample_level0(*material.diffuse_texture, material.diffuse_sampler, sample.texcoord));
    kd = kd ? *kd * texel : texel;
  }

  glm::dvec3 color(0.0);
  if (material.emissive) color += *material.emissive;
  if (material.ka) color += *material.ka * model.global_ambient;

  for (const Light& light : model.lights) {
    const Incidence in = incidence(light, sample.position);
    const double n_dot_l = glm::dot(n, in.to_light);
    glm::dvec3 term(0.0);
    if (material.ka && light.ambient != glm::dvec3(0.0)) term += *material.ka * light.ambient;
    if (kd) term += *kd * light.diffuse * std::max(n_dot_l, 0.0);
    // No highlight where the surface faces away from the light: R·V (or N·H) can still be
    // positive there, but a surface lit from behind reflects nothing toward the eye. GL's
    // fixed-function lighting gates its specular term the same way (the f_i factor of
    // GL 2.1 §2.14.1), and so do shaders written after it.
    if (material.ks && n_dot_l > 0.0) {
      double cos_highlight;
      if (model.blinn) {
        cos_highlight = glm::dot(n, glm::normalize(in.to_light + v));
      } else {
        const glm::dvec3 r = 2.0 * n_dot_l * n - in.to_light;  // reflect(-L, N)
        cos_highlight = glm::dot(r, v);
      }
      term +=
          *material.ks * light.specular * power(std::max(cos_highlight, 0.0), material.shininess);
    }
    color += in.attenuation * in.spot * term;
  }
  return glm::dvec4(color, material.alpha);
}

}  // namespace fragcheck::reference
