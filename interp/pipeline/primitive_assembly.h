// Primitive assembly: a draw's vertex ids, in draw order, become triangles for its topology.
// Each lists its corners (a, b, c) with c as GL's provoking vertex (the last one; flat
// varyings take their value from it) and strips alternate the order of a and b so that every
// triangle keeps the strip's winding.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interp/renderer.h"

namespace fragcheck::interp::pipeline {

/// A triangle's corners as vertex ids; the last is the provoking vertex.
using TriangleIds = std::array<uint32_t, 3>;

/// The triangles of `topology` over `ids` in primitive order (a trailing incomplete one is dropped).
std::vector<TriangleIds> assemble_triangles(Topology topology, const std::vector<uint32_t>& ids);

}  // namespace fragcheck::interp::pipeline
