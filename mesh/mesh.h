// Triangle meshes in object space, as the engines and the Mesa oracle consume them: one flat
// array per attribute so they bind as vertex attributes without conversion. The model matrix
// stays a uniform, so nothing here is ever transformed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fragcheck::mesh {

/// Upper bound on the vertices of any generated or loaded mesh: keeps a hostile parameter or
/// file to a few hundred MiB of attributes.
inline constexpr size_t kMaxMeshVertices = size_t{1} << 24;

/// An indexed triangle list. Triangles are counter-clockwise when seen from the side their
/// normals point to (outside, for closed surfaces).
struct Mesh {
  std::vector<float> positions;   ///< xyz per vertex
  std::vector<float> normals;     ///< xyz per vertex, or empty
  std::vector<float> texcoords;   ///< uv per vertex, or empty
  std::vector<uint32_t> indices;  ///< three per triangle

  /// Number of vertices (positions.size() / 3).
  size_t vertex_count() const { return positions.size() / 3; }
};

}  // namespace fragcheck::mesh
