#include "reference/phong/raycast.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fragcheck::reference {
namespace {

// A point where the ray crosses a surface: the ray parameter (0 = near plane, 1 = far plane)
// and the crossing in object space.
struct Crossing {
  double t;
  glm::dvec3 object_point;
};

// The object-space ray o + t d for t in [0, 1]. The parameter is the world ray's: affine maps
// preserve it, so crossings of different surfaces compare directly.
struct ObjectRay {
  glm::dvec3 origin, direction;
};

// Whether a ray parameter lies in the clip volume's depth range.
bool in_depth_range(double t) { return t >= 0.0 && t <= 1.0; }

// An angle in radians as a fraction of a turn in [0, 1). Rounding can make a tiny negative
// angle's 1 + f equal 1; the largest double below 1 keeps it on its side of the seam.
double turn_fraction(double angle) {
  double f = angle / (2.0 * std::numbers::pi) + 0.0;  // + 0.0 turns -0 into +0
  if (f < 0.0) f += 1.0;
  if (f >= 1.0) f = std::nextafter(1.0, 0.0);
  return f;
}

// The root of f in [a, b], where f changes sign, by Newton steps kept inside the shrinking
// bracket: a step that would leave the bracket, or that does not at least halve every other
// iteration, is replaced by bisection (Numerical Recipes' rtsafe). Newton converges in a few
// steps near a simple root; the bracket keeps it from ever diverging. Stops when a step is
// below `tolerance`.
template <typename Function, typename Derivative>
double find_root(Function f, Derivative df, double a, double b, double tolerance) {
  double low = a, high = b;  // f(low) <= 0 < f(high)
  if (f(a) > 0.0) std::swap(low, high);
  double x = 0.5 * (a + b);
  double step = std::abs(b - a), previous_step = step;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double fx = f(x);
    if (fx == 0.0) return x;
    if (fx < 0.0) {
      low = x;
    } else {
      high = x;
    }
    const double newton_step = fx / df(x);
    const double newton = x - newton_step;
    const bool inside_bracket = (newton - low) * (newton - high) < 0.0;  // false for NaN
    const bool converging = 2.0 * std::abs(newton_step) <= previous_step;
    previous_step = step;
    const double next = inside_bracket && converging ? newton : 0.5 * (low + high);
    step = std::abs(next - x);
    if (step <= tolerance || next == x) return next;
    x = next;
  }
  return x;
}

// Polynomials as coefficients, lowest degree first.
double evaluate(const std::vector<double>& poly, double x) {
  double value = 0.0;
  for (auto it = poly.rbegin(); it != poly.rend(); ++it) value = value * x + *it;
  return value;
}

std::vector<double> derivative(const std::vector<double>& poly) {
  std::vector<double> result;
  for (std::size_t i = 1; i < poly.size(); ++i) result.push_back(static_cast<double>(i) * poly[i]);
  return result;
}

// The real roots of `poly` in [lo, hi] at which it changes sign, ascending. Between consecutive
// roots of the derivative a polynomial is monotone, so the derivative's roots (found the same
// way, down to a linear polynomial) isolate each root in a bracket for find_root. Roots of even
// multiplicity (touching zero without crossing) are not reported: only crossings matter here.
std::vector<double> sign_changes(const std::vector<double>& poly, double lo, double hi,
                                 double tolerance) {
  std::size_t count = poly.size();  // coefficients up to the highest non-zero one
  while (count > 0 && poly[count - 1] == 0.0) --count;
  if (count <= 1) return {};  // constant
  if (count == 2) {
    const double root = -poly[0] / poly[1];
    if (root >= lo && root <= hi) return {root};
    return {};
  }
  const std::vector<double> trimmed(poly.begin(),
                                    poly.begin() + static_cast<std::ptrdiff_t>(count));
  const std::vector<double> slope = derivative(trimmed);
  std::vector<double> breakpoints{lo};
  for (double critical : sign_changes(slope, lo, hi, tolerance)) breakpoints.push_back(critical);
  breakpoints.push_back(hi);
  const auto value = [&](double x) { return evaluate(trimmed, x); };
  const auto value_slope = [&](double x) { return evaluate(slope, x); };
  std::vector<double> roots;
  for (std::size_t i = 0; i + 1 < breakpoints.size(); ++i) {
    if ((value(breakpoints[i]) > 0.0) != (value(breakpoints[i + 1]) > 0.0)) {
      roots.push_back(find_root(value, value_slope, breakpoints[i], breakpoints[i + 1], tolerance));
    }
  }
  return roots;
}

std::vector<Crossing> intersect_plane(const AnalyticSurface& plane, const ObjectRay& ray) {
  if (ray.direction.z == 0.0) return {};  // edge-on: a plane has no width
  const double t = -ray.origin.z / ray.direction.z;
  if (!in_depth_range(t)) return {};
  glm::dvec3 p = ray.origin + t * ray.direction;
  p.z = 0.0;
  if (std::abs(p.x) > 0.5 * plane.size.x || std::abs(p.y) > 0.5 * plane.size.y) return {};
  return {Crossing{t, p}};
}

std::vector<Crossing> intersect_sphere(const AnalyticSurface& sphere, const ObjectRay& ray) {
  // Solved about the point of closest approach to the centre: the quadratic's roots are then
  // ±half-chord, without the cancellation of the textbook formula for a distant eye.
  const double dd = glm::dot(ray.direction, ray.direction);
  const double t_closest = -glm::dot(ray.origin, ray.direction) / dd;
  const glm::dvec3 closest = ray.origin + t_closest * ray.direction;
  const double half_chord_sq = sphere.radius * sphere.radius - glm::dot(closest, closest);
  if (half_chord_sq < 0.0) return {};
  const double half_chord_t = std::sqrt(half_chord_sq / dd);
  std::vector<Crossing> crossings;
  for (double offset : {-half_chord_t, half_chord_t}) {
    const double t = t_closest + offset;
    if (in_depth_range(t)) crossings.push_back({t, closest + offset * ray.direction});
    if (half_chord_t == 0.0) break;
  }
  return crossings;
}

// Signed distance to a ring torus around Y: well conditioned at the surface, unlike the
// quartic implicit form, so it decides inside/outside and pins each crossing down.
double torus_distance(glm::dvec3 p, double major, double minor) {
  return std::hypot(std::hypot(p.x, p.z) - major, p.y) - minor;
}

std::vector<Crossing> intersect_torus(const AnalyticSurface& torus, const ObjectRay& ray) {
  const double major = torus.major_radius, minor = torus.minor_radius;
  // Work in s, the distance along the unit direction from the ray's point closest to the
  // centre: the quartic's coefficients then stay of the torus's own size.
  const double length = glm::length(ray.direction);
  const glm::dvec3 unit = ray.direction / length;
  const double t_closest = -glm::dot(ray.origin, ray.direction) / (length * length);
  const glm::dvec3 closest = ray.origin + t_closest * ray.direction;
  // Only inside the bounding sphere can the ray meet the torus; the margin keeps points of
  // the outer equator, which lie on that sphere, strictly inside the searched interval.
  const double bound = (major + minor) * (1.0 + 1e-6);
  const double half_chord_sq = bound * bound - glm::dot(closest, closest);
  if (half_chord_sq <= 0.0) return {};
  const double half_chord = std::sqrt(half_chord_sq);
  const double lo = std::max(-half_chord, (0.0 - t_closest) * length);
  const double hi = std::min(half_chord, (1.0 - t_closest) * length);
  if (lo > hi) return {};

  // (|p|² + R² - r²)² - 4R²(x² + z²) along p = closest + s·unit, a quartic in s. Between the
  // roots of its derivative it is monotone, so each such interval holds at most one crossing;
  // the signed distance (same sign as the quartic for a ring torus) then locates it exactly.
  const double uu = glm::dot(unit, unit);
  const double b = glm::dot(closest, unit);
  const double c = glm::dot(closest, closest) + major * major - minor * minor;
  const double e2 = unit.x * unit.x + unit.z * unit.z;
  const double e1 = closest.x * unit.x + closest.z * unit.z;
  const double e0 = closest.x * closest.x + closest.z * closest.z;
  const double four_r2 = 4.0 * major * major;
  const std::vector<double> quartic{
      c * c - four_r2 * e0,
      4.0 * b * c - 2.0 * four_r2 * e1,
      4.0 * b * b + 2.0 * uu * c - four_r2 * e2,
      4.0 * uu * b,
      uu * uu,
  };
  const double scale = major + minor;
  std::vector<double> breakpoints{lo};
  for (double critical : sign_changes(derivative(quartic), lo, hi, 1e-13 * scale)) {
    breakpoints.push_back(critical);
  }
  breakpoints.push_back(hi);

  const auto distance = [&](double s) { return torus_distance(closest + s * unit, major, minor); };
  // d/ds of the distance: its gradient (unit, away from the core circle) along the ray. It is
  // singular on the axis and on the core circle, far from the surface: find_root then bisects.
  const auto distance_slope = [&](double s) {
    const glm::dvec3 p = closest + s * unit;
    const double ring = std::sqrt(p.x * p.x + p.z * p.z);
    const double from_core = ring - major;
    const double tube = std::sqrt(from_core * from_core + p.y * p.y);
    return (from_core * (p.x * unit.x + p.z * unit.z) / ring + p.y * unit.y) / tube;
  };
  std::vector<Crossing> crossings;
  for (std::size_t i = 0; i + 1 < breakpoints.size(); ++i) {
    if ((distance(breakpoints[i]) > 0.0) == (distance(breakpoints[i + 1]) > 0.0)) continue;
    const double s = find_root(distance, distance_slope, breakpoints[i], breakpoints[i + 1],
                               std::numeric_limits<double>::epsilon() * scale);
    crossings.push_back({t_closest + s / length, closest + s * unit});
  }
  return crossings;
}

struct ObjectSpaceSample {
  glm::dvec3 normal;  // outward, unit
  glm::dvec2 texcoord;
};

// Normal and texcoord of a point on the surface, inverting the parameterizations in raycast.h.
// Angles come from atan2 of both coordinates, not acos of one: acos is ill-conditioned at the
// poles, where a 1e-16 error in p.y moves v by 1e-8.
ObjectSpaceSample object_space_sample(const AnalyticSurface& surface, glm::dvec3 p) {
  switch (surface.kind) {
    case AnalyticSurface::Kind::kPlane:
      return {glm::dvec3(0, 0, 1),
              glm::dvec2(p.x / surface.size.x + 0.5, p.y / surface.size.y + 0.5)};
    case AnalyticSurface::Kind::kSphere: {
      const double phi = std::atan2(-p.z, p.x);
      const double theta = std::atan2(std::hypot(p.x, p.z), -p.y);
      return {p / surface.radius, glm::dvec2(turn_fraction(phi), theta / std::numbers::pi)};
    }
    case AnalyticSurface::Kind::kTorus: {
      const double ring = std::hypot(p.x, p.z);              // R + r cos ψ
      const double from_core = ring - surface.major_radius;  // r cos ψ
      const double tube = std::hypot(from_core, p.y);        // r, up to rounding
      const double cos_psi = from_core / tube, sin_psi = p.y / tube;
      const double cos_phi = p.x / ring, sin_phi = -p.z / ring;
      return {glm::dvec3(cos_psi * cos_phi, sin_psi, -cos_psi * sin_phi),
              glm::dvec2(turn_fraction(std::atan2(-p.z, p.x)),
                         turn_fraction(std::atan2(p.y, from_core)))};
    }
  }
  throw std::invalid_argument("cast_pixel: unknown surface kind");
}

// GL decides facing by the winding of the projected triangle in window space. For the mesh's
// triangles around p that is the orientation of the tangent plane's image under the
// projective map's Jacobian: a tangent basis (t1, t2) with t1 × t2 = n, pushed through
// clip = m·(p, 1) and the division by w, is counter-clockwise iff front-facing. This holds for
// mirroring model or view matrices, where comparing the normal with the ray would be wrong.
bool is_front_facing(const glm::dmat4& object_to_clip, glm::dvec3 p, glm::dvec3 n) {
  const glm::dvec3 helper = std::abs(n.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 t1 = glm::normalize(glm::cross(helper, n));
  const glm::dvec3 t2 = glm::cross(n, t1);
  const glm::dvec4 clip = object_to_clip * glm::dvec4(p, 1.0);
  // d(xy/w) = (dxy·w - xy·dw)/w²; the positive 1/w² does not change the sign.
  const auto image = [&](glm::dvec3 tangent) {
    const glm::dvec4 d = object_to_clip * glm::dvec4(tangent, 0.0);
    return glm::dvec2(d.x * clip.w - clip.x * d.w, d.y * clip.w - clip.y * d.w);
  };
  const glm::dvec2 a = image(t1), b = image(t2);
  return a.x * b.y - a.y * b.x >= 0.0;
}

void validate(const AnalyticSurface& surface) {
  const glm::dmat4& m = surface.model;
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0) {
    throw std::invalid_argument("cast_pixel: a surface's model matrix is not affine");
  }
  if (glm::determinant(glm::dmat3(m)) == 0.0) {
    throw std::invalid_argument("cast_pixel: a surface's model matrix is singular");
  }
  switch (surface.kind) {
    case AnalyticSurface::Kind::kPlane:
      if (!(surface.size.x > 0.0 && surface.size.y > 0.0)) {
        throw std::invalid_argument("cast_pixel: a plane's size must be positive");
      }
      return;
    case AnalyticSurface::Kind::kSphere:
      if (!(surface.radius > 0.0)) {
        throw std::invalid_argument("cast_pixel: a sphere's radius must be positive");
      }
      return;
    case AnalyticSurface::Kind::kTorus:
      // A spindle torus (r >= R) passes through its axis, where (u, v) stop being unique.
      if (!(surface.minor_radius > 0.0 && surface.minor_radius < surface.major_radius)) {
        throw std::invalid_argument("cast_pixel: a torus needs 0 < minor_radius < major_radius");
      }
      return;
  }
  throw std::invalid_argument("cast_pixel: unknown surface kind");
}

glm::dvec3 unproject(const glm::dmat4& clip_to_world, glm::dvec3 ndc) {
  const glm::dvec4 world = clip_to_world * glm::dvec4(ndc, 1.0);
  if (world.w == 0.0) {
    throw std::invalid_argument("cast_pixel: the camera's near or far plane is at infinity");
  }
  return glm::dvec3(world) / world.w;
}

}  // namespace

RayHit cast_pixel(const Camera& camera, const std::vector<AnalyticSurface>& surfaces, int px,
                  int py) {
  if (camera.width <= 0 || camera.height <= 0) {
    throw std::invalid_argument("cast_pixel: the viewport is empty");
  }
  const glm::dmat4 world_to_clip = camera.projection * camera.view;
  const glm::dmat4 clip_to_world = glm::inverse(world_to_clip);
  const double ndc_x = 2.0 * (px + 0.5) / camera.width - 1.0;
  const double ndc_y = 2.0 * (py + 0.5) / camera.height - 1.0;
  const glm::dvec3 near_point = unproject(clip_to_world, glm::dvec3(ndc_x, ndc_y, -1.0));
  const glm::dvec3 far_point = unproject(clip_to_world, glm::dvec3(ndc_x, ndc_y, 1.0));

  RayHit best;
  double best_t = std::numeric_limits<double>::infinity();
  for (std::size_t index = 0; index < surfaces.size(); ++index) {
    const AnalyticSurface& surface = surfaces[index];
    validate(surface);
    const glm::dmat4 world_to_object = glm::inverse(surface.model);
    const ObjectRay ray{glm::dvec3(world_to_object * glm::dvec4(near_point, 1.0)),
                        glm::dvec3(world_to_object * glm::dvec4(far_point - near_point, 0.0))};
    std::vector<Crossing> crossings;
    switch (surface.kind) {
      case AnalyticSurface::Kind::kPlane:
        crossings = intersect_plane(surface, ray);
        break;
      case AnalyticSurface::Kind::kSphere:
        crossings = intersect_sphere(surface, ray);
        break;
      case AnalyticSurface::Kind::kTorus:
        crossings = intersect_torus(surface, ray);
        break;
    }
    const glm::dmat4 object_to_clip = world_to_clip * surface.model;
    for (const Crossing& crossing : crossings) {  // ascending t
      if (!(crossing.t < best_t)) break;
      const ObjectSpaceSample local = object_space_sample(surface, crossing.object_point);
      const bool front = is_front_facing(object_to_clip, crossing.object_point, local.normal);
      if (surface.one_sided && !front) continue;
      const glm::dvec3 world = glm::dvec3(surface.model * glm::dvec4(crossing.object_point, 1.0));
      const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(surface.model)));
      const glm::dvec4 clip = world_to_clip * glm::dvec4(world, 1.0);
      best.hit = true;
      best.depth = 0.5 * (clip.z / clip.w) + 0.5;
      best.sample =
          SurfaceSample{world, glm::normalize(normal_matrix * local.normal), local.texcoord};
      best.front_facing = front;
      best.surface = static_cast<int>(index);
      best_t = crossing.t;
      break;
    }
  }
  return best;
}

}  // namespace fragcheck::reference
