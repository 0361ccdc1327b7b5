// Mode (b) of the Phong oracle: analytic surfaces ray-cast through each pixel centre in double,
// so the oracle sees the exact surface where the engine sees a tessellated mesh. The object-space
// parameterizations below are a contract with the mesh generator: its vertices carry the same
// positions, normals and texcoords, so the two agree wherever the mesh is exact.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "reference/phong/phong.h"

namespace fragcheck::reference {

/// A GL camera: clip = projection * view * world, viewport (0, 0, width, height), glDepthRange
/// (0, 1). The far plane must be finite (window z = +1 must unproject to a point).
struct Camera {
  glm::dmat4 view{1}, projection{1};
  int width = 0, height = 0;
};

/// An analytic surface in object space, placed by an affine `model` matrix.
///  - kPlane: the object XY plane, normal +Z, centred at the origin, size.x by size.y (edges
///    included); texcoord u = x/size.x + 0.5, v = y/size.y + 0.5.
///  - kSphere: a UV sphere of the given radius at the origin; θ = π v, φ = 2π u,
///    p = r (sin θ cos φ, -cos θ, -sin θ sin φ), normal p/r, so v = 0 is the south pole
///    (-Y), v = 1 the north pole and u = 0 faces +X.
///  - kTorus: around the object Y axis, φ = 2π u around the ring, ψ = 2π v around the tube,
///    p = ((R + r cos ψ) cos φ, r sin ψ, -(R + r cos ψ) sin φ),
///    normal (cos ψ cos φ, sin ψ, -cos ψ sin φ); a ring torus, 0 < minor_radius < major_radius.
/// u and v are returned in [0, 1): the seam (u = 1 on the mesh) reads as u = 0.
struct AnalyticSurface {
  enum class Kind { kPlane, kSphere, kTorus };
  Kind kind = Kind::kSphere;
  glm::dmat4 model{1};
  double radius = 1;                             // sphere
  double major_radius = 1, minor_radius = 0.25;  // torus
  glm::dvec2 size{2, 2};                         // plane
  /// Visible only where front-facing, as the surface's mesh under GL back-face culling.
  /// Off by default: a plane is seen from both sides, and a closed surface seen from outside
  /// only ever shows its front faces anyway (from inside, or cut by the near plane, its
  /// inner side shows, as on an unculled mesh).
  bool one_sided = false;
};

struct RayHit {
  bool hit = false;
  double depth = 1;  // window z in [0, 1] (glDepthRange(0, 1)); 1 (the cleared depth) on a miss
  SurfaceSample sample{};  // world position, unit world normal, texcoord (u, v) in [0, 1)
  /// gl_FrontFacing of the surface's mesh: the window-space winding of the surface's
  /// (∂p/∂u, ∂p/∂v)-oriented tangent plane is counter-clockwise, assuming the mesh winds its
  /// triangles counter-clockwise around the outward normal.
  bool front_facing = true;
  int surface = -1;  // index into the surfaces vector
};

/// The nearest surface along the ray through window (px + 0.5, py + 0.5), row 0 = bottom: the
/// ray from the pixel's point on the near plane (NDC z = -1) to its point on the far plane
/// (NDC z = +1), both unprojected with inverse(projection * view). Hits on the near or far
/// plane count (GL's clip volume is closed); on equal depth the earlier surface wins, as with
/// GL_LESS in drawing order. Throws std::invalid_argument for a non-affine or singular model,
/// a non-positive size or radius, a torus that is not a ring torus, an empty viewport or a
/// camera whose far plane is at infinity.
RayHit cast_pixel(const Camera& camera, const std::vector<AnalyticSurface>& surfaces, int px,
                  int py);

}  // namespace fragcheck::reference
