// Resolving the fragment stage's interface (fragment_interface.h).
#include "interp/pipeline/fragment_interface.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include "interp/pipeline/stage_setup.h"

namespace fragcheck::interp::pipeline {

namespace {

void resolve_inputs(const ir::Module& fs, const VaryingLayout& layout, FragmentInterface& io) {
  for (const ir::InterfaceVar& in : fs.inputs) {
    if (in.first == ir::kNoReg || !in.used) continue;
    if (in.builtin == ir::Builtin::kFragCoord) io.frag_coord = in.first;
    else if (in.builtin == ir::Builtin::kFrontFacing) io.front_facing = in.first;
    else if (in.builtin == ir::Builtin::kPointCoord) io.point_coord = in.first;
    if (in.builtin != ir::Builtin::kNone) continue;
    int off = layout.offset_of(in.name);
    for (uint32_t k = 0; k < in.type.slot_count(); ++k) {
      if (off < 0) {
        io.unwritten.push_back(in.first + k);
        continue;
      }
      // Integer varyings are flat by rule (GLSL ES 3.00 §4.3.4); they travel as their bits.
      bool is_float = in.type.slot_scalar(k) == ir::ScalarType::kFloat;
      VaryingSlot::Mode mode = !is_float || in.interpolation == ir::Interpolation::kFlat ? VaryingSlot::kFlat
                               : in.interpolation == ir::Interpolation::kNoPerspective ? VaryingSlot::kLinear
                                                                                       : VaryingSlot::kPerspective;
      io.varyings.push_back({in.first + k, uint32_t(off) + k, mode});
    }
  }
}

void resolve_outputs(const ir::Module& fs, int buffers, FragmentInterface& io) {
  for (const ir::InterfaceVar& o : fs.outputs) {
    if (o.first == ir::kNoReg || !o.used) continue;  // never written: the buffer keeps its value
    if (o.builtin == ir::Builtin::kFragDepth) {
      io.frag_depth = o.first;
      continue;
    }
    int first_buffer = 0, n_buffers = 1;
    uint32_t per = o.type.is_array() ? o.type.element->slot_count() : o.type.slot_count();
    if (o.builtin == ir::Builtin::kFragColor) n_buffers = buffers;  // ES 1.00 broadcast
    else if (o.builtin == ir::Builtin::kFragData) n_buffers = int(o.type.array_size);
    else {
      first_buffer = std::max(0, o.location);
      n_buffers = o.type.is_array() ? int(o.type.array_size) : 1;
    }
    for (int bi = 0; bi < n_buffers && first_buffer + bi < buffers; ++bi) {
      uint32_t base = o.builtin == ir::Builtin::kFragColor ? 0 : uint32_t(bi) * per;
      OutputSlot slot{first_buffer + bi, {}, {}, std::min<uint32_t>(per, 4)};
      for (uint32_t k = 0; k < slot.count; ++k) {
        slot.reg[k] = o.first + base + k;
        slot.type[k] = o.type.slot_scalar(base + k);
      }
      io.outputs.push_back(slot);
    }
  }
}

/// Sizes the capture for `fb` and lists the captured registers with their value index in the
/// pixel record. False with the error in `result` for an input the shader does not read.
bool prepare_capture(const ir::Module& fs, const Framebuffer& fb, FragmentCapture* cap,
                     std::vector<std::pair<ir::Reg, uint32_t>>* captured, DrawResult* result) {
  cap->width = fb.width;
  cap->height = fb.height;
  cap->offsets.clear();
  uint32_t stride = 0;
  for (const std::string& name : cap->inputs) {
    const ir::InterfaceVar* found = nullptr;
    for (const ir::InterfaceVar& in : fs.inputs)
      if (in.name == name && in.first != ir::kNoReg && in.used) found = &in;
    if (!found) {
      result->ok = false;
      result->diagnostics.push_back(module_error(
          fs, "fragment input '" + name + "' is not read by the fragment shader, so it cannot be captured"));
      return false;
    }
    cap->offsets.push_back(stride);
    for (uint32_t k = 0; k < found->type.slot_count(); ++k) captured->push_back({found->first + k, stride + k});
    stride += found->type.slot_count();
  }
  cap->stride = stride;
  cap->values.assign(size_t(fb.width) * fb.height * stride, 0.0f);
  cap->covered.assign(size_t(fb.width) * fb.height, 0);
  return true;
}

void list_input_slots(FragmentInterface& io) {
  for (uint32_t v = 0; v < io.varyings.size(); ++v) io.inputs.push_back({io.varyings[v].reg, InputSlot::kVarying, v});
  if (io.frag_coord != ir::kNoReg) {
    io.inputs.push_back({io.frag_coord, InputSlot::kFragX});
    io.inputs.push_back({io.frag_coord + 1, InputSlot::kFragY});
    io.inputs.push_back({io.frag_coord + 2, InputSlot::kFragZ});
    io.inputs.push_back({io.frag_coord + 3, InputSlot::kFragW});
  }
  if (io.front_facing != ir::kNoReg) io.inputs.push_back({io.front_facing, InputSlot::kFrontFacing});
}

/// Whether a fully covered tile may be written whole (FragmentInterface::whole_tile_writes):
/// also needs every output buffer 16-byte aligned, for the streaming stores.
bool whole_tiles_writable(const FragmentInterface& io, const DrawCall& call, const RenderState& state,
                          const Framebuffer& fb) {
  bool float_outputs = true;
  for (const OutputSlot& o : io.outputs) {
    for (uint32_t k = 0; k < o.count; ++k) float_outputs = float_outputs && o.type[k] == ir::ScalarType::kFloat;
    float_outputs = float_outputs && (reinterpret_cast<uintptr_t>(fb.color[size_t(o.buffer)].data()) & 15) == 0;
  }
  return float_outputs && !state.depth_test && io.frag_depth == ir::kNoReg && !call.capture;
}

}  // namespace

bool resolve_fragment_interface(const ir::Module& fs, const VaryingLayout& layout, const DrawCall& call,
                                const RenderState& state, const Framebuffer& fb, FragmentInterface* out,
                                DrawResult* result) {
  FragmentInterface& io = *out;
  resolve_inputs(fs, layout, io);
  resolve_outputs(fs, int(fb.color.size()), io);
  std::vector<std::pair<ir::Reg, uint32_t>> captured;
  if (call.capture && !prepare_capture(fs, fb, call.capture, &captured, result)) return false;
  list_input_slots(io);
  // Where each captured register sits among the input slots.
  for (const auto& [reg, index] : captured)
    for (size_t k = 0; k < io.inputs.size(); ++k)
      if (io.inputs[k].reg == reg) io.captured.push_back({k, index});
  io.whole_tile_writes = whole_tiles_writable(io, call, state, fb);
  return true;
}

}  // namespace fragcheck::interp::pipeline
