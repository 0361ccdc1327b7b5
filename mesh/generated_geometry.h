// Meshes generated from closed-form parameterizations. The analytic ray-cast oracle
// (reference/) intersects the same surfaces and evaluates the same formulas, so every vertex
// attribute here is the formula computed in double and rounded once to float: an interpolated
// attribute then differs from the oracle's only by interpolation, never by a different
// parameterization.
//
// Vertex layout of the grid meshes (plane, sphere, torus): vertex (i, j) has index
// j * (nu + 1) + i, where i runs along u and j along v. Each grid cell (i, j) contributes the
// triangles (i,j) (i+1,j) (i+1,j+1) and (i,j) (i+1,j+1) (i,j+1), minus those collapsed at the
// sphere's poles.
//
// Exact duplicates: the seam (u = 1) and the north pole (theta = pi) evaluate sin and cos at
// the exact angles 2 pi and pi (sin = 0) rather than at their double roundings, where sin is
// about 1e-16 instead of 0. So each seam and pole copy is bit-identical to its twin; the
// difference from evaluating the formula naively is below 3e-16 r.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace fragcheck::mesh {

/// Upper bound on any segment or tessellation count.
inline constexpr int kMaxSegments = 4096;

/// The quad (-1,-1,0)..(1,1,0) facing +Z, texcoords [0,1]^2: the same mesh as
/// make_plane({2, 2}, 1). Four vertices, two triangles.
Mesh make_fullscreen_quad();

/// A plane in z = 0 centred at the origin, extent size.x by size.y, normal +Z, split into
/// tessellation x tessellation quads ((tessellation + 1)^2 vertices).
/// Vertex (i, j): x = (i/N - 0.5) size.x, y = (j/N - 0.5) size.y,
/// texcoord u = x/size.x + 0.5, v = y/size.y + 0.5.
/// Fails (leaving *out untouched and setting *error) unless size is finite and positive and
/// tessellation is in [1, kMaxSegments] with at most kMaxMeshVertices vertices.
bool make_plane(glm::vec2 size, int tessellation, Mesh* out, std::string* error);

/// A sphere of the given radius about the origin, poles on the Y axis.
/// Vertex (i, j), i = 0..slices, j = 0..stacks (the seam i = slices duplicates i = 0 so that
/// texcoords do not wrap; each pole row keeps its slices + 1 coincident vertices):
///   u = i/slices, v = j/stacks, theta = pi v, phi = 2 pi u,
///   normal = (sin theta cos phi, -cos theta, -sin theta sin phi), position = radius * normal,
///   texcoord (u, v): v = 0 at the south pole (-Y), v = 1 at the north pole, u = 0 on +X.
/// The triangles that collapse at the poles are not emitted: 2 slices (stacks - 1) triangles.
/// Fails unless radius is finite and positive, slices is in [3, kMaxSegments], stacks in
/// [2, kMaxSegments], with at most kMaxMeshVertices vertices.
bool make_uv_sphere(float radius, int slices, int stacks, Mesh* out, std::string* error);

/// A torus about the Y axis. Vertex (i, j), i = 0..ring_segments, j = 0..tube_segments, both
/// seams duplicated: u = i/ring_segments, v = j/tube_segments, phi = 2 pi u, psi = 2 pi v,
///   position = ((R + r cos psi) cos phi, r sin psi, -(R + r cos psi) sin phi),
///   normal   = (cos psi cos phi, sin psi, -cos psi sin phi), texcoord (u, v),
/// with R = major_radius, r = minor_radius. v = 0 is the outer equator.
/// Fails unless both radii are finite and positive with minor < major (and R + r a finite
/// float), both counts are in [3, kMaxSegments], with at most kMaxMeshVertices vertices.
bool make_torus(float major_radius, float minor_radius, int ring_segments, int tube_segments,
                Mesh* out, std::string* error);

}  // namespace fragcheck::mesh
