// The fragment stage's interface, resolved once per draw rather than per batch: which varying
// (and which interpolation) or builtin feeds each input register, which inputs nothing writes,
// which output register goes to which draw buffer, which inputs the capture records, and
// whether fully covered tiles may be written whole.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "interp/framebuffer.h"
#include "interp/pipeline/vertex_stage.h"
#include "interp/renderer.h"

namespace fragcheck::interp::pipeline {

/// One float of a varying: the input register it fills and how.
struct VaryingSlot {
  ir::Reg reg;
  uint32_t offset;  // into the vertex varyings
  enum Mode : uint8_t { kPerspective, kLinear, kFlat } mode;
};

/// One per-lane input value of a batch: a varying slot or a component of a builtin.
struct InputSlot {
  ir::Reg reg;
  enum Kind : uint8_t { kVarying, kFragX, kFragY, kFragZ, kFragW, kFrontFacing } kind;
  uint32_t varying = 0;  // index into FragmentInterface::varyings for kVarying
};

/// The registers of one draw buffer's components (up to four).
struct OutputSlot {
  int buffer;
  ir::Reg reg[4];
  ir::ScalarType type[4];
  uint32_t count;
};

/// The fragment shader's interface for one draw; shared read-only by every band.
struct FragmentInterface {
  std::vector<VaryingSlot> varyings;
  ir::Reg frag_coord = ir::kNoReg, front_facing = ir::kNoReg, point_coord = ir::kNoReg;
  std::vector<ir::Reg> unwritten;  // inputs the vertex shader does not provide: zero
  std::vector<OutputSlot> outputs;
  ir::Reg frag_depth = ir::kNoReg;
  // The fragment stage's per-lane inputs, in one list: each varying slot, then gl_FragCoord
  // (x, y, z, w) and gl_FrontFacing when read. A batch of 16 quads is assembled from these
  // before it runs, so quads of several small triangles share one batch.
  std::vector<InputSlot> inputs;
  // Captured inputs: (index into `inputs`, value index in the pixel record) pairs.
  std::vector<std::pair<size_t, uint32_t>> captured;
  // Whole tiles are written row by row when nothing between the shader and the framebuffer
  // looks at single fragments: no depth test, no gl_FragDepth, no capture, float outputs only.
  bool whole_tile_writes = false;
};

/// Resolves the interface of fragment shader `fs` against the vertex shader's `layout` and
/// the draw buffers of `fb`, and sizes `call.capture` (when set) for `fb`. False, with the
/// error in `result`, when a captured input is not read by the shader.
bool resolve_fragment_interface(const ir::Module& fs, const VaryingLayout& layout, const DrawCall& call,
                                const RenderState& state, const Framebuffer& fb, FragmentInterface* out,
                                DrawResult* result);

}  // namespace fragcheck::interp::pipeline
