// A stage prepared for execution: the IR module plus what the executor needs per run,
// computed once and shared read-only by all threads (register classes, the registers each
// batch must initialize).
#pragma once

#include <cstdint>
#include <vector>

#include "ir/module.h"

namespace fragcheck::interp {

constexpr int kLanes = 64;  // an 8x8 tile = 16 quads; lane 4q+i = quad q, i = x + 2y

struct CompiledStage {
  const ir::Module* module = nullptr;
  uint32_t reg_count = 0;
  std::vector<uint32_t> constant_regs;  // registers to fill from RegInfo::const_bits
  std::vector<uint32_t> variable_regs;  // registers zeroed at the start of each batch
  std::vector<bool> masked;             // per register: writes look at the execution mask
};

CompiledStage compile_stage(const ir::Module& m);

}  // namespace fragcheck::interp
