#include "interp/program.h"

#include <algorithm>

#include "interp/compiled_stage.h"

namespace fragcheck::interp {

Program::Program(ir::Module vertex, ir::Module fragment)
    : vertex_(std::move(vertex)), fragment_(std::move(fragment)) {
  cvertex_ = std::make_unique<CompiledStage>(compile_stage(vertex_));
  cfragment_ = std::make_unique<CompiledStage>(compile_stage(fragment_));
  for (const ir::Module* m : {&vertex_, &fragment_})
    for (const ir::InterfaceVar& u : m->uniforms) {
      auto it = std::find_if(uniforms_.begin(), uniforms_.end(),
                             [&](const ProgramUniform& p) { return p.name == u.name; });
      if (it == uniforms_.end()) {
        uniforms_.push_back(ProgramUniform{u.name, u.type, u.used});
      } else {
        it->used = it->used || u.used;
      }
    }
  for (const ir::InterfaceVar& o : fragment_.outputs) {
    if (o.builtin == ir::Builtin::kFragData)
      draw_buffers_ = std::max(draw_buffers_, int(o.type.is_array() ? o.type.array_size : 1));
    if (o.builtin == ir::Builtin::kNone) {
      int loc = std::max(0, o.location);
      draw_buffers_ = std::max(draw_buffers_, loc + int(o.type.is_array() ? o.type.array_size : 1));
    }
  }
}

Program::~Program() = default;
// The compiled stages point at their modules, which move with the Program: re-point them
// (a defaulted move left them at the moved-from object's modules).
Program::Program(Program&& o) noexcept
    : vertex_(std::move(o.vertex_)),
      fragment_(std::move(o.fragment_)),
      cvertex_(std::move(o.cvertex_)),
      cfragment_(std::move(o.cfragment_)),
      uniforms_(std::move(o.uniforms_)),
      draw_buffers_(o.draw_buffers_) {
  repoint_compiled_stages();
}

Program& Program::operator=(Program&& o) noexcept {
  vertex_ = std::move(o.vertex_);
  fragment_ = std::move(o.fragment_);
  cvertex_ = std::move(o.cvertex_);
  cfragment_ = std::move(o.cfragment_);
  uniforms_ = std::move(o.uniforms_);
  draw_buffers_ = o.draw_buffers_;
  repoint_compiled_stages();
  return *this;
}

void Program::repoint_compiled_stages() {
  if (cvertex_) cvertex_->module = &vertex_;
  if (cfragment_) cfragment_->module = &fragment_;
}

const ProgramUniform* Program::find_uniform(const std::string& name) const {
  for (const auto& u : uniforms_)
    if (u.name == name) return &u;
  return nullptr;
}

}  // namespace fragcheck::interp
