// The `--engine cpp` kernel provider: emits a program's two stages as C++ (emit_batch.h),
// builds them with the host compiler (host_compiler.h, cached) and hands the renderer their
// entry points. Thread-safe; counts cold compiles, cache hits and compile time.
#pragma once

#include <atomic>
#include <mutex>
#include <string>

#include "codegen/host_compiler.h"
#include "interp/renderer.h"

namespace fragcheck::codegen {

struct CppEngineStats {
  uint64_t programs = 0, cold = 0, cached = 0;
  double compile_ms = 0;  // host compiler wall time, cold builds
  double emit_ms = 0;     // IR -> C++ source
  double load_ms = 0;     // dlopen of objects found on disk or just built
  double total_ms = 0;    // everything kernels_for did: emit, hash, compile or find, load, dlsym
};

class CppKernelProvider : public interp::KernelProvider {
 public:
  explicit CppKernelProvider(HostCompilerOptions opts = {}) : opts_(std::move(opts)) {}
  bool kernels_for(const interp::Program& program, interp::StageKernels* out, std::string* error) const override;
  CppEngineStats stats() const;

 private:
  HostCompilerOptions opts_;
  mutable std::mutex mutex_;
  mutable CppEngineStats stats_;
};

/// The process's provider with default options, for `--engine cpp`.
const CppKernelProvider& cpp_engine();

}  // namespace fragcheck::codegen
