// Wavefront OBJ meshes (polygonal subset) read from untrusted files: every failure is a
// diagnostic "file:line: error: message", and the work is bounded by the file-size, vertex and
// triangle limits below.
//
// Supported: v (x y z, optionally followed by w or an r g b [a] colour, which are ignored),
// vt (u [v [w]], v defaults to 0, w ignored), vn (x y z, kept as written, not renormalized),
// f with v, v/vt, v//vn and v/vt/vn references, 1-based or negative (relative to the elements
// defined so far), polygons split into fans (0, k, k+1) that keep the polygon's winding,
// '#' comments (to the end of any line), blank lines, and \n, \r\n or \r line ends.
//
// Decisions:
// - Every reference must name an element defined above the face, as exporters write them;
//   a forward reference is an out-of-range error.
// - All face vertices of the file must use the same form (all with vt or none, all with vn or
//   none). Mixing is an error rather than filling zeros: a zero texcoord or normal renders
//   plausibly wrong pixels, which in a checking harness is worse than a refusal.
// - Statements other than v, vt, vn and f (o, g, s, usemtl, mtllib, l, p, and anything
//   unknown, free-form geometry included) are skipped silently; a file without any face is
//   an error.
// - Each distinct (v, vt, vn) triple becomes one output vertex, in order of first use.
// - Meshes without vn come back with empty normals; call compute_smooth_normals if needed.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace fragcheck::mesh {

/// Files (and texts) larger than this are refused before parsing.
inline constexpr size_t kMaxObjBytes = size_t{256} << 20;
/// Upper bound on the triangles of a loaded mesh: what a closed grid of the vertex limit has.
inline constexpr size_t kMaxObjTriangles = size_t{1} << 25;

/// Reads and parses the OBJ file at `path`. On failure *out is untouched and *error holds one
/// diagnostic naming `path`.
bool load_obj(const std::string& path, Mesh* out, std::string* error);

/// Parses OBJ text; `name` is the file name used in diagnostics.
bool parse_obj(std::string_view text, const std::string& name, Mesh* out, std::string* error);

/// Replaces mesh.normals by area-weighted vertex normals: each triangle adds its unnormalized
/// face normal (length = twice its area) to its corners, so degenerate triangles add nothing.
/// Vertices with bit-identical positions share one normal, so texcoord seams and the
/// coincident pole vertices of a UV sphere do not show as creases. A vertex whose sum has no
/// direction gets (0, 0, 1). Triangles with an out-of-range index are ignored.
void compute_smooth_normals(Mesh& mesh);

}  // namespace fragcheck::mesh
