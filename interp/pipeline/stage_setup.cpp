// Binding a stage's executor to a draw and reporting what the stage throws (stage_setup.h).
#include "interp/pipeline/stage_setup.h"

#include <algorithm>
#include <utility>

namespace fragcheck::interp::pipeline {

void bind_stage(StageExecutor& ex, const ir::Module& m, const DrawCall& call, const RenderState& state,
                StageKernelFn kernel) {
  ex.set_kernel(kernel);
  if (const UniformStore* store = call.uniforms) {
    for (const ir::InterfaceVar& u : m.uniforms) {
      const std::vector<uint32_t>* v = store->values(u.name);
      if (v && u.first != ir::kNoReg) ex.set_uniform_words(u.first, *v);
    }
  }
  ex.set_textures(&call.textures, state.api);
}

Diagnostic runtime_diagnostic(const ir::Module& m, const RuntimeError& e) {
  Diagnostic d;
  d.file = m.files.empty() ? "" : m.files[std::min<size_t>(e.loc.file, m.files.size() - 1)];
  d.line = int(e.loc.line);
  d.column = int(e.loc.column);
  d.message = e.what();
  return d;
}

Diagnostic module_error(const ir::Module& m, std::string message) {
  return Diagnostic{Severity::kError, m.files.empty() ? "" : m.files[0], 0, 0, std::move(message)};
}

}  // namespace fragcheck::interp::pipeline
