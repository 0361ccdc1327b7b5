// The Mesa oracle: OSMesa with llvmpipe or softpipe, one child process (fragcheck-mesa-worker)
// per render. Mesa picks its driver from GALLIUM_DRIVER once per process (MESA-NOTES C.2), and a
// crash or hang in Mesa must come back as a failed result rather than take the harness down.
// This side only spawns and talks to the worker; it does not link OSMesa.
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
  /// Wall-clock limit per render, process start to reaping; the worker is SIGKILLed after it.
  double timeout_seconds = 60;
  /// Empty: $FRAGCHECK_MESA_WORKER, else fragcheck-mesa-worker beside /proc/self/exe.
  std::string worker_path;
  /// Set in the worker's environment last, so they override everything above.
  std::vector<std::pair<std::string, std::string>> extra_env;
};

/// name() is "mesa-llvmpipe" or "mesa-softpipe", plus "-exact" when `exact`. render() is
/// thread-safe: each call has its own process and descriptors.
std::unique_ptr<GlRenderer> make_osmesa_renderer(const OsmesaOptions& options);

}  // namespace fragcheck::reference
