// The Mesa oracle: OSMesa with llvmpipe or softpipe in a child process (fragcheck-mesa-worker)
// that each renderer keeps between renders. Mesa picks its driver from GALLIUM_DRIVER once per
// process (MESA-NOTES C.2), and a crash or hang in Mesa must come back as a failed result
// rather than take the harness down. A worker that crashed, hung, exited or spoke garbage is
// gone, and the next render starts a new one. This side only spawns and talks to the worker;
// it does not link OSMesa.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "reference/gl_renderer.h"

namespace fragcheck::reference {

struct OsmesaOptions {
  enum class Driver { kLlvmpipe, kSoftpipe } driver = Driver::kLlvmpipe;
  /// LP_NUM_THREADS (llvmpipe rasterizer threads; 0 = rasterize in the calling thread).
  /// -1 = Mesa's default, the CPU count: an inherited LP_NUM_THREADS is removed.
  int llvmpipe_threads = -1;
  /// llvmpipe only: GALLIVM_PERF=no_aos_sampling and GALLIUM_OVERRIDE_CPU_CAPS=sse4.1
  /// (MESA-NOTES C.6, C.8), which give fp32 mediump arithmetic (mediump ints still wrap at 16
  /// bits) and float texture filtering. softpipe already behaves so and gets neither variable.
  /// When false, both variables are removed from the inherited environment, so a stray shell
  /// setting cannot change what the oracle computes.
  bool exact = false;
  /// Wall-clock limit per render, from the moment the render has the worker (calls on one
  /// renderer take turns) to its result, starting a worker included when one is needed; the
  /// worker is SIGKILLed after it and replaced at the next render.
  double timeout_seconds = 60;
  /// Empty: $FRAGCHECK_MESA_WORKER, else fragcheck-mesa-worker beside /proc/self/exe, else
  /// ../libexec/fragcheck/fragcheck-mesa-worker from there (the installed layout).
  std::string worker_path;
  /// Set in the worker's environment last, so they override everything above.
  std::vector<std::pair<std::string, std::string>> extra_env;
};

/// name() is "mesa-llvmpipe" or "mesa-softpipe", plus "-exact" when `exact`. render() is
/// thread-safe: calls on one renderer take turns on its worker; renderers of their own render
/// in parallel. A result's setup_ms includes the worker's start (process, libraries, context)
/// only in the render that started it.
std::unique_ptr<GlRenderer> make_osmesa_renderer(const OsmesaOptions& options);

/// The Mesa a worker loads, as `fragcheck-mesa-worker --version` reports it under `options`'
/// driver and environment: GL_VERSION ("4.5 (Compatibility Profile) Mesa 22.3.6"), GL_RENDERER
/// ("llvmpipe (LLVM 15.0.6, 256 bits)") and the worker's path.
struct MesaIdentity {
  std::string gl_version, gl_renderer, worker;
};
/// False with `error` when the worker is missing, fails or times out.
bool identify_mesa(const OsmesaOptions& options, MesaIdentity* out, std::string* error);

}  // namespace fragcheck::reference
