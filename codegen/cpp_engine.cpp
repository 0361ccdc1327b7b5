// CppKernelProvider: emit, build (or find in the cache), look up the two entry points.
#include "codegen/cpp_engine.h"

#include "base/stopwatch.h"
#include "codegen/emit_batch.h"
#include "interp/compiled_stage.h"

namespace fragcheck::codegen {

bool CppKernelProvider::kernels_for(const interp::Program& program, interp::StageKernels* out,
                                    std::string* error) const {
  const ir::Module& fs = program.fragment();
  const std::string name = fs.files.empty() ? "<shader>" : fs.files[0];
  std::string why;
  for (const ir::Module* m : {&program.vertex(), &program.fragment()})
    if (!can_generate(*m, &why)) {
      *error = "internal error: cannot emit C++ for '" + name + "': " + why;
      return false;
    }
  Stopwatch t0;
  std::string source;
  try {
    source = emit_program_source(program.compiled_vertex(), program.compiled_fragment());
  } catch (const std::exception& e) {  // an emitter check: reported as this draw's error
    *error = "internal error: cannot emit C++ for '" + name + "': " + e.what();
    return false;
  }
  double emit_ms = t0.ms();
  LoadedObject obj = compile_and_load(source, name, opts_);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.programs++;
    stats_.emit_ms += emit_ms;
    if (obj.ok) (obj.cached ? stats_.cached : stats_.cold)++;
    stats_.compile_ms += obj.compile_ms;
    stats_.load_ms += obj.load_ms;
    stats_.total_ms += t0.ms();
  }
  if (!obj.ok) {
    *error = obj.error;
    return false;
  }
  out->vertex = reinterpret_cast<interp::StageKernelFn>(obj.symbol("fragcheck_vertex_kernel"));
  out->fragment = reinterpret_cast<interp::StageKernelFn>(obj.symbol("fragcheck_fragment_kernel"));
  if (!out->vertex || !out->fragment) {
    *error = "internal error: the C++ object for '" + name + "' lacks its kernels";
    return false;
  }
  return true;
}

CppEngineStats CppKernelProvider::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

const CppKernelProvider& cpp_engine() {
  static const CppKernelProvider provider;
  return provider;
}

}  // namespace fragcheck::codegen
