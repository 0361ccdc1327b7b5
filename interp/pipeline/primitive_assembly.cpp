// Primitive assembly (primitive_assembly.h).
#include "interp/pipeline/primitive_assembly.h"

namespace fragcheck::interp::pipeline {

std::vector<TriangleIds> assemble_triangles(Topology topology, const std::vector<uint32_t>& ids) {
  // (a, b, c) with c as GL's provoking (last) vertex.
  std::vector<TriangleIds> tris;
  uint32_t count = uint32_t(ids.size());
  if (topology == Topology::kTriangles) {
    for (uint32_t k = 0; k + 2 < count; k += 3) tris.push_back({ids[k], ids[k + 1], ids[k + 2]});
  } else if (topology == Topology::kTriangleStrip) {
    for (uint32_t k = 0; k + 2 < count; ++k)
      tris.push_back(k % 2 == 0 ? TriangleIds{ids[k], ids[k + 1], ids[k + 2]}
                                : TriangleIds{ids[k + 1], ids[k], ids[k + 2]});
  } else {
    for (uint32_t k = 1; k + 1 < count; ++k) tris.push_back({ids[0], ids[k], ids[k + 1]});
  }
  return tris;
}

}  // namespace fragcheck::interp::pipeline
