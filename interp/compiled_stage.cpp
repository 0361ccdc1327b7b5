#include "interp/compiled_stage.h"

namespace fragcheck::interp {

CompiledStage compile_stage(const ir::Module& m) {
  CompiledStage c;
  c.module = &m;
  c.reg_count = uint32_t(m.regs.size());
  c.masked.resize(m.regs.size());
  for (uint32_t r = 0; r < m.regs.size(); ++r) {
    ir::RegClass cls = m.regs[r].cls;
    if (cls == ir::RegClass::kConstant) c.constant_regs.push_back(r);
    if (cls == ir::RegClass::kVariable || cls == ir::RegClass::kOutput) c.variable_regs.push_back(r);
    c.masked[r] = cls == ir::RegClass::kVariable || cls == ir::RegClass::kOutput;
  }
  return c;
}

}  // namespace fragcheck::interp
