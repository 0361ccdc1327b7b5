// The C ABI between the interpreter and a compiled stage kernel (codegen/, `--engine cpp`).
// A kernel runs a stage's body over the Executor's own slot file with the Executor's mask
// model; the Executor keeps setup (uniforms, inputs, constants, zeroing) and lends its texture
// sampling through a callback, so sampling, LOD and coordinate derivatives are the
// interpreter's. Plain C types only: the kernel is built by the host compiler into a shared
// object that links against nothing of fragcheck's.
#pragma once

#include <cstdint>

namespace fragcheck::interp {

/// Why a kernel stopped early (its return value); 0 = ran to the end.
enum KernelStatus : int32_t {
  kKernelOk = 0,
  kKernelLoopBudget = 1,         // a loop ran more than max_loop_iterations times
  kKernelInstructionBudget = 2,  // more than max_instructions charged in the batch
  kKernelCallbackFailed = 3,     // a callback failed; the Executor holds its exception
};

struct KernelContext {
  uint32_t* file;                // slot s, lane l at file[s * 64 + l]
  uint64_t active;               // in: the batch's lanes
  uint64_t killed;               // out: lanes that discarded
  uint64_t max_loop_iterations;  // Budget of the draw
  uint64_t max_instructions;
  // out, on a budget error: where (ir::SourceLoc's fields)
  uint32_t error_file, error_line, error_column;
  void* executor;                // opaque, for the callbacks
  /// Runs the interpreter's lookup of Module::tex_ops[tex_op] writing slots dst..dst+3 for
  /// all 64 lanes (sampling does not look at the mask). Returns 0, or non-zero on failure.
  int32_t (*sample)(KernelContext* ctx, int32_t tex_op, uint32_t dst);
  /// Reports that Module::checks[site] held on `lanes` (active lanes where the checked
  /// condition is true; the Executor drops helper lanes). Returns 0.
  int32_t (*check)(KernelContext* ctx, int32_t site, uint64_t lanes);
};

/// A compiled stage: returns a KernelStatus.
using StageKernelFn = int32_t (*)(KernelContext* ctx);

/// The ABI version the emitted code is written against; a kernel exports it as
/// `fragcheck_kernel_abi` so a stale cached object is never called.
constexpr int32_t kStageKernelAbi = 2;

}  // namespace fragcheck::interp
