// A stage prepared for execution, once per program and shared read-only by all threads: the
// entry point with registers renumbered into a compact slot file (temporaries whose lifetimes
// do not overlap share a slot, so the per-thread file stays in L1/L2), the constants to load,
// and which slots the execution mask guards.
#pragma once

#include <cstdint>
#include <vector>

#include "ir/module.h"

namespace fragcheck::interp {

constexpr int kLanes = 64;  // an 8x8 tile = 16 quads; lane 4q+i = quad q, i = x + 2y

struct CompiledStage {
  const ir::Module* module = nullptr;
  ir::Block body;                   // module->body with registers replaced by slots
  std::vector<ir::TexOp> tex_ops;   // likewise
  std::vector<uint32_t> slot_of;    // module register -> slot
  uint32_t slot_count = 0;
  struct Constant {
    uint32_t slot, bits;
    ir::ScalarType type;  // an fp64 executor widens float constants
  };
  std::vector<Constant> constants;
  std::vector<uint32_t> zeroed;     // variable and output slots, zeroed per batch
  std::vector<uint8_t> masked;      // per slot: writes look at the execution mask
};

/// Prepares `m`, which must pass ir::validate() (checked: an internal error otherwise).
CompiledStage compile_stage(const ir::Module& m);

}  // namespace fragcheck::interp
