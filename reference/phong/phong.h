// The analytic Phong oracle: the lecture's lighting model evaluated in double from its
// formula, with only the terms a scene enables. Two uses: on the engine's interpolated inputs
// (checks the shader's arithmetic) and on ray-cast analytic surfaces (raycast.h; checks the
// whole pipeline). It shares no code with the engine it checks.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "reference/texture/sampler2d.h"

namespace fragcheck::reference {

/// One light source, OpenGL fixed-function style.
struct Light {
  enum class Type { kPoint, kDirectional, kSpot };
  Type type = Type::kPoint;
  glm::dvec3 position{0};          // point, spot (world space)
  glm::dvec3 direction{0, 0, -1};  // directional: the direction the light travels; spot: axis
  glm::dvec3 ambient{0}, diffuse{1}, specular{1};
  double c1 = 1, c2 = 0, c3 = 0;  // attenuation 1/(c1 + c2 d + c3 d²), point and spot
  double spot_cutoff_deg = 180;   // 180 = no cone (GL's value for "not a spot")
  double spot_exponent = 0;
};

/// Material coefficients; an absent coefficient switches its term off entirely.
struct Material {
  std::optional<glm::dvec3> emissive, ka, kd, ks;
  double shininess = 0;  // n, >= 0
  double alpha = 1;      // the result's alpha
  /// When set, kd is the texture's rgb at the sample's texcoord (times kd if kd is also set).
  const Texture2D* diffuse_texture = nullptr;
  SamplerParams diffuse_sampler{};
};

struct PhongModel {
  Material material;
  std::vector<Light> lights;
  glm::dvec3 global_ambient{0};  // Ia
  bool blinn = false;            // specular (N·H)^n with H = normalize(L + V) instead of (R·V)^n
  /// Light the side facing the eye: N is flipped where N·V < 0, as two-sided lighting (and
  /// `faceforward`) does; the point-sample oracle has no primitive winding to decide by.
  bool two_sided = false;
};

/// One surface point in world space. The normal need not be unit length.
struct SurfaceSample {
  glm::dvec3 position, normal;
  glm::dvec2 texcoord;
};

/// I = emissive + ka·Ia + Σ att·spot·(ka·Ia_light + kd·Id·max(N·L, 0) + ks·Is·max(R·V, 0)^n),
/// per channel, unclamped (the comparer clamps where the engine's output is RGBA8); alpha is
/// material.alpha. R = reflect(-L, N), V = normalize(eye - position). Conventions, fixed here
/// because GLSL does not fix them:
///  - specular is 0 wherever N·L <= 0 (no highlight on the unlit side), for Phong and Blinn;
///  - x^0 is 1 for every x >= 0, including 0^0, which GLSL's pow leaves undefined, so n = 0
///    gives a specular term of ks·Is wherever N·L > 0; likewise for the spot exponent;
///  - a spot light is 0 outside its cutoff cone (dot(-L, axis) < cos(cutoff)), else
///    max(dot(-L, axis), 0)^exponent, the axis normalized; the factor scales all three terms;
///  - a directional light has L = -normalize(direction) and no attenuation.
/// The texture is sampled with λ = 0 (the magnification filter): there are no derivatives here.
/// Throws std::invalid_argument for a negative shininess or spot exponent (GL rejects them).
glm::dvec4 shade(const PhongModel& model, const SurfaceSample& sample, glm::dvec3 eye);

}  // namespace fragcheck::reference
