// The vertex stage of a draw: the vertex ids in draw order, each distinct vertex shaded once
// (the interpreter with lanes = vertices, 64 at a time), attributes fetched with GL's
// (0, 0, 0, 1) defaults, and gl_Position and the user outputs copied out as each vertex's clip
// position and varyings for primitive assembly and the fragment interface.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/stage_kernel.h"

namespace fragcheck::interp::pipeline {

/// A shaded vertex, or one clipping made: clip-space position and varyings (VaryingLayout).
struct Vertex {
  float clip[4];
  std::vector<float> varyings;
};

/// Where the vertex shader's outputs land in Vertex::varyings: every user output (gl_Position
/// is Vertex::clip, other builtins go nowhere), flattened in declaration order.
struct VaryingLayout {
  struct Output {
    ir::Reg vs_first;
    uint32_t count;
    uint32_t offset;        // into the per-vertex varying array
    std::string link_name;  // ir::varying_link_name of the output
  };
  std::vector<Output> outputs;
  uint32_t floats = 0;  // varyings per vertex
  ir::Reg position = ir::kNoReg;

  /// Offset of the output a fragment input named `name` links to (the last one declared with
  /// that link name), -1 when the vertex shader has none.
  int offset_of(const std::string& name) const;
};

/// The draw's vertices after the vertex stage: each distinct id shaded once.
struct ShadedVertices {
  VaryingLayout layout;
  std::vector<uint32_t> ids;     // sorted, distinct
  std::vector<Vertex> vertices;  // vertices[k] is vertex ids[k]

  /// The vertex of `id`, which must be one of `ids`.
  const Vertex& of(uint32_t id) const;
};

/// Vertex ids in draw order: first .. first + count - 1, read through `call.indices` when it is
/// not empty (an index past its end reads vertex 0).
std::vector<uint32_t> vertex_ids(const DrawCall& call);

/// Runs the vertex shader once for every distinct id of `ids`. False, with the error in
/// `result`, when it fails (a budget, or an internal check).
bool run_vertex_stage(const Program& prog, const DrawCall& call, const RenderState& state, StageKernelFn kernel,
                      const std::vector<uint32_t>& ids, ShadedVertices* out, DrawResult* result);

}  // namespace fragcheck::interp::pipeline
