// Executor: structured control flow over execution masks, and the op kernels.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>

#include "interp/executor.h"
#include "interp/kernel_clones.h"
#include "interp/policy.h"
#include "texture/sample.h"
#include "base/check.h"
#include "ir/semantics.h"
#include "ir/walk.h"

namespace fragcheck::interp {

using ir::Op;
using ir::Reg;
namespace sem = ir::sem;

namespace {

/// A 32-bit register value as policy P's word: under fp64 a float becomes its binary64 value
/// (exactly), any other type sits in the low half.
template <class P>
typename P::Word widen_word(uint32_t bits, ir::ScalarType t) {
  if constexpr (P::kWide)
    if (t == ir::ScalarType::kFloat) return sem::to_word(double(std::bit_cast<float>(bits)));
  return typename P::Word(bits);
}

/// The inverse, rounding a binary64 value to the nearest binary32.
template <class P>
uint32_t narrow_word(typename P::Word w, ir::ScalarType t) {
  if constexpr (P::kWide)
    if (t == ir::ScalarType::kFloat) return std::bit_cast<uint32_t>(float(std::bit_cast<double>(w)));
  return uint32_t(w);
}

}  // namespace

template <class P>
Executor<P>::Executor(const CompiledStage& stage, const Budget& budget)
    : stage_(stage), budget_(budget) {
  file_.assign(size_t(stage.slot_count) * kLanes, Word(0));
  scratch_.assign(kLanes * 4, Word(0));
  if constexpr (P::kWide) {
    io_.assign(size_t(stage.slot_count) * kLanes, 0u);
    if (const ir::Module* m = stage.module) {
      auto interface = [&](const std::vector<ir::InterfaceVar>& vars, auto& out) {
        for (const ir::InterfaceVar& v : vars)
          for (uint32_t k = 0; v.first != ir::kNoReg && k < v.type.slot_count(); ++k)
            out.push_back({stage.slot_of[v.first + k], m->regs[v.first + k].type});
      };
      interface(m->inputs, io_in_);
      interface(m->outputs, io_out_);
    }
  }
  for (const CompiledStage::Constant& c : stage.constants) std::fill_n(slot(c.slot), kLanes, widen_word<P>(c.bits, c.type));
  vertex_stage_ = stage.module && stage.module->stage == ir::Stage::kVertex;
  if (stage.module) checks_.resize(stage.module->checks.size());
}

template <class P>
void Executor<P>::widen(uint32_t s, ir::ScalarType t) {
  const uint32_t* from = &io_[size_t(s) * kLanes];
  Word* to = slot(s);
  for (int l = 0; l < kLanes; ++l) to[l] = widen_word<P>(from[l], t);
}

template <class P>
void Executor<P>::narrow(uint32_t s, ir::ScalarType t) {
  const Word* from = slot(s);
  uint32_t* to = &io_[size_t(s) * kLanes];
  for (int l = 0; l < kLanes; ++l) to[l] = narrow_word<P>(from[l], t);
}


template <class P>
void Executor<P>::record_check(int32_t site, uint64_t hit) {
  hit &= real_lanes_;
  if (!hit || site < 0 || size_t(site) >= checks_.size()) return;
  CheckCount& c = checks_[size_t(site)];
  c.lanes += uint64_t(std::popcount(hit));
  if (finding_map_ && lane_x_ && lane_y_)
    for (uint64_t h = hit; h; h &= h - 1) {
      int l = std::countr_zero(h);
      finding_map_[size_t(lane_y_[l]) * size_t(map_width_) + size_t(lane_x_[l])] = 1;
    }
  int lane = std::countr_zero(hit);
  if (batch_key_ < c.first_key) {
    c.first_key = batch_key_;
    c.first_x = lane_x_ ? lane_x_[lane] : lane;
    c.first_y = lane_y_ ? lane_y_[lane] : -1;
  }
}

template <class P>
int32_t Executor<P>::kernel_check(KernelContext* ctx, int32_t site, uint64_t lanes) {
  static_cast<Executor<P>*>(ctx->executor)->record_check(site, lanes);
  return 0;
}

template <class P>
void Executor<P>::set_uniform_words(Reg first, const std::vector<uint32_t>& words) {
  for (size_t k = 0; k < words.size(); ++k) {
    const Reg r = first + Reg(k);
    const ir::ScalarType t = stage_.module ? stage_.module->regs[r].type : ir::ScalarType::kUint;
    std::fill_n(slot(stage_.slot_of[r]), kLanes, widen_word<P>(words[k], t));
  }
}

template <class P>
uint64_t Executor<P>::run(uint64_t active) {
  for (uint32_t s : stage_.zeroed) std::memset(slot(s), 0, kLanes * sizeof(Word));
  if constexpr (P::kWide)
    for (const auto& [s, t] : io_in_) widen(s, t);
  exec_ = batch_ = active;
  killed_ = 0;
  executed_ = 0;
  breakables_.clear();
  returns_.clear();
  uint64_t live;
  if (kernel_) {
    live = run_kernel(active);
  } else {
    block(stage_.body);
    live = active & ~killed_;
  }
  if constexpr (P::kWide)
    for (const auto& [s, t] : io_out_) narrow(s, t);
  return live;
}

template <class P>
int32_t Executor<P>::kernel_sample(KernelContext* ctx, int32_t tex_op, uint32_t dst) {
  auto* self = static_cast<Executor<P>*>(ctx->executor);
  try {
    ir::Inst i;
    i.op = Op::kSample;
    i.dst = dst;
    i.imm = tex_op;
    FC_CHECK(tex_op >= 0 && size_t(tex_op) < self->stage_.tex_ops.size() && dst + 4 <= self->stage_.slot_count);
    self->sample(i);
    return 0;
  } catch (...) {
    // Exceptions do not cross the kernel's frames: the kernel returns and run_kernel rethrows.
    self->kernel_failure_ = std::current_exception();
    return 1;
  }
}

// A compiled kernel runs the same body with the same masks and budgets; its budget errors
// become the interpreter's RuntimeErrors, message and location alike.
template <class P>
uint64_t Executor<P>::run_kernel(uint64_t active) {
  KernelContext ctx{};
  // The kernel was emitted for this word width (Module::binary64): 64-bit words under fp64.
  ctx.file = reinterpret_cast<uint32_t*>(file_.data());
  ctx.active = active;
  ctx.max_loop_iterations = budget_.max_loop_iterations;
  ctx.max_instructions = budget_.max_instructions;
  ctx.executor = this;
  ctx.sample = &Executor<P>::kernel_sample;
  ctx.check = &Executor<P>::kernel_check;
  kernel_failure_ = nullptr;
  int32_t status = kernel_(&ctx);
  ir::SourceLoc loc;
  loc.file = uint16_t(ctx.error_file);
  loc.line = ctx.error_line;
  loc.column = ctx.error_column;
  switch (status) {
    case kKernelOk: return active & ~ctx.killed;
    case kKernelLoopBudget:
      throw RuntimeError("loop ran more than " + std::to_string(budget_.max_loop_iterations) +
                             " iterations (endless loop?)",
                         loc);
    case kKernelInstructionBudget:
      throw RuntimeError("instruction budget of " + std::to_string(budget_.max_instructions) +
                             " exceeded (endless loop?)",
                         loc);
    case kKernelCallbackFailed:
      if (kernel_failure_) std::rethrow_exception(kernel_failure_);
      break;
  }
  throw std::runtime_error("compiled kernel returned status " + std::to_string(status));
}

template <class P>
uint64_t Executor<P>::mask_of(Reg cond) const {
  const Word* c = &file_[size_t(cond) * kLanes];
  uint64_t m = 0;
  for (int l = 0; l < kLanes; ++l) m |= uint64_t(c[l] != 0) << l;
  return m;
}

template <class P>
void Executor<P>::count(const ir::SourceLoc& loc, uint64_t n) {
  executed_ += n;
  if (executed_ > budget_.max_instructions)
    throw RuntimeError("instruction budget of " + std::to_string(budget_.max_instructions) +
                           " exceeded (endless loop?)",
                       loc);
}

template <class P>
void Executor<P>::block(const ir::Block& b) {
  // The instruction budget is charged per block entered, not per instruction.
  if (!b.empty()) count(ir::loc_of(b.front()), b.size());
  for (const ir::Stmt& s : b) {
    if (exec_ == 0) return;
    stmt(s);
  }
}

template <class P>
void Executor<P>::stmt(const ir::Stmt& s) {
  ir::visit(s, ir::Overloaded{[&](const ir::Inst& i) { inst(i); },
                              [&](const ir::IfStmt& f) { if_stmt(f); },
                              [&](const ir::LoopStmt& l) { loop_stmt(l); },
                              [&](const ir::SwitchStmt& sw) { switch_stmt(sw); },
                              [&](const ir::ScopeStmt& sc) { scope_stmt(sc); },
                              [&](const ir::JumpStmt& j) { jump(j); }});
}

template <class P>
void Executor<P>::if_stmt(const ir::IfStmt& f) {
  uint64_t saved = exec_, c = mask_of(f.cond);
  exec_ = saved & c;
  if (exec_) block(f.then_block);
  uint64_t then_exit = exec_;
  exec_ = saved & ~c;
  if (exec_) block(f.else_block);
  exec_ |= then_exit;
}

template <class P>
void Executor<P>::loop_stmt(const ir::LoopStmt& l) {
  breakables_.push_back(Breakable{0, 0, true});
  size_t me = breakables_.size() - 1;
  uint64_t iterations = 0;
  while (exec_) {
    if (++iterations > budget_.max_loop_iterations)
      throw RuntimeError("loop ran more than " + std::to_string(budget_.max_loop_iterations) +
                             " iterations (endless loop?)",
                         l.loc);
    count(l.loc, 1);
    block(l.body);
    exec_ |= breakables_[me].continue_mask;
    breakables_[me].continue_mask = 0;
    block(l.continuing);
    exec_ |= breakables_[me].continue_mask;
    breakables_[me].continue_mask = 0;
  }
  exec_ = breakables_[me].break_mask;
  breakables_.pop_back();
}

template <class P>
void Executor<P>::switch_stmt(const ir::SwitchStmt& sw) {
  uint64_t saved = exec_;
  const Word* sel = slot(sw.selector);
  uint64_t any_label = 0;
  std::vector<uint64_t> matches(sw.cases.size(), 0);
  for (size_t c = 0; c < sw.cases.size(); ++c) {
    for (int32_t v : sw.cases[c].values)
      for (int l = 0; l < kLanes; ++l) matches[c] |= uint64_t(uint32_t(sel[l]) == uint32_t(v)) << l;
    any_label |= matches[c];
  }
  breakables_.push_back(Breakable{0, 0, false});
  size_t me = breakables_.size() - 1;
  uint64_t active = 0;
  for (size_t c = 0; c < sw.cases.size(); ++c) {
    uint64_t m = matches[c] | (sw.cases[c].is_default ? ~any_label : 0);
    active |= saved & m;
    exec_ = active;
    if (exec_) block(sw.cases[c].body);
    active = exec_;
  }
  // Lanes no label matches skip a switch without a default (GLSL ES 3.00 §6.2): they go on
  // after it, with the lanes that broke out and those that fell off the last case.
  bool has_default = false;
  for (const ir::SwitchCase& c : sw.cases) has_default = has_default || c.is_default;
  exec_ = active | breakables_[me].break_mask | (has_default ? 0 : saved & ~any_label);
  // continue inside a switch belongs to the enclosing loop: forward it
  uint64_t cont = breakables_[me].continue_mask;
  breakables_.pop_back();
  if (cont) {
    for (auto it = breakables_.rbegin(); it != breakables_.rend(); ++it)
      if (it->is_loop) {
        it->continue_mask |= cont;
        break;
      }
  }
}

template <class P>
void Executor<P>::scope_stmt(const ir::ScopeStmt& sc) {
  returns_.push_back(0);
  std::vector<Breakable> saved;
  saved.swap(breakables_);  // break/continue never cross a function boundary
  block(sc.body);
  saved.swap(breakables_);
  exec_ |= returns_.back();
  returns_.pop_back();
}

template <class P>
void Executor<P>::jump(const ir::JumpStmt& j) {
  switch (j.kind) {
    case ir::JumpKind::kBreak:
      FC_CHECK(!breakables_.empty());
      breakables_.back().break_mask |= exec_;
      break;
    case ir::JumpKind::kContinue:
      FC_CHECK(!breakables_.empty());
      breakables_.back().continue_mask |= exec_;  // a switch forwards it to its loop
      break;
    case ir::JumpKind::kReturn:
      FC_CHECK(!returns_.empty());
      returns_.back() |= exec_;
      break;
    case ir::JumpKind::kDiscard: killed_ |= exec_; break;
  }
  exec_ = 0;
}

namespace {

// Destinations never alias sources: slot allocation gives a result a slot no live operand
// holds, and masked writes go through scratch. __restrict lets the loops vectorize; the word
// conversions of sem::Words are bit casts, free in the vector loop.
template <auto F, class Word>
[[gnu::always_inline]] inline void lanes(Word* __restrict d, const Word* __restrict a, const Word* __restrict b,
                                         const Word* __restrict c) {
  using W = sem::Words<F, Word>;
  if constexpr (W::kArity == 1) {
    for (int l = 0; l < kLanes; ++l) d[l] = W::call(a[l]);
  } else if constexpr (W::kArity == 2) {
    for (int l = 0; l < kLanes; ++l) d[l] = W::call(a[l], b[l]);
  } else {
    for (int l = 0; l < kLanes; ++l) d[l] = W::call(a[l], b[l], c[l]);
  }
}

}  // namespace

// The op kernels (interp/kernel_clones.h).
template <class P>
FRAGCHECK_KERNEL_CLONES void Executor<P>::inst(const ir::Inst& i) {
  if (i.op == Op::kStoreIdx) {
    const Word* v = slot(i.src[0]);
    const Word* idx = slot(i.src[1]);
    const Word* valid = i.src[2] != ir::kNoReg ? slot(i.src[2]) : nullptr;
    uint32_t len = uint32_t(i.imm2);
    for (int l = 0; l < kLanes; ++l) {
      const uint32_t k = uint32_t(idx[l]);
      if (!((exec_ >> l) & 1) || k >= len || (valid && !valid[l])) continue;
      file_[size_t(uint32_t(i.imm) + k) * kLanes + l] = v[l];
    }
    return;
  }
  if (i.op == Op::kSample) {
    sample(i);
    return;
  }
  if (i.op == Op::kCheck) {
    if (uint64_t hit = exec_ & mask_of(i.src[0])) record_check(i.imm, hit);
    return;
  }
  if (i.op == Op::kCheckNewInf) {
    const Real* r = rslot(i.src[0]);
    const Real* a = rslot(i.src[1]);
    const Real* b = rslot(i.src[2]);
    uint32_t any = 0;
    for (int l = 0; l < kLanes; ++l) any |= uint32_t(sem::FNewInf(r[l], a[l], b[l]));
    if (!any) return;  // the common case: one vectorized pass and nothing found
    uint64_t hit = 0;
    for (int l = 0; l < kLanes; ++l) hit |= uint64_t(sem::FNewInf(r[l], a[l], b[l])) << l;
    if (hit &= exec_) record_check(i.imm, hit);
    return;
  }
  bool masked = stage_.masked[i.dst] && (exec_ | ~batch_) != ~0ull;
  Word* du = masked ? scratch_.data() : slot(i.dst);
  Real* df = reinterpret_cast<Real*>(du);
  const Word* au = i.src[0] != ir::kNoReg ? slot(i.src[0]) : nullptr;
  const Word* bu = i.src[1] != ir::kNoReg ? slot(i.src[1]) : nullptr;
  const Word* cu = i.src[2] != ir::kNoReg ? slot(i.src[2]) : nullptr;
  const Real* af = reinterpret_cast<const Real*>(au);

  switch (i.op) {
    // Every scalar op: its ir/semantics.h function on each lane.
#define OP(name, mnemonic, nsrc, sig) \
  case Op::k##name: lanes<&sem::name<Real>>(du, au, bu, cu); break;
#define OP_NONSCALAR(name, mnemonic, nsrc, sig)
#include "ir/ops.def"
#undef OP_NONSCALAR
#undef OP
    case Op::kDFdx:
      for (int q = 0; q < kLanes; q += 4) {
        Real top = sem::FSub(af[q + 1], af[q]), bottom = sem::FSub(af[q + 3], af[q + 2]);
        df[q] = df[q + 1] = top;
        df[q + 2] = df[q + 3] = bottom;
      }
      break;
    case Op::kDFdy:
      for (int q = 0; q < kLanes; q += 4) {
        Real left = sem::FSub(af[q + 2], af[q]), right = sem::FSub(af[q + 3], af[q + 1]);
        df[q] = df[q + 2] = left;
        df[q + 1] = df[q + 3] = right;
      }
      break;
    case Op::kLoadIdx: {
      uint32_t len = uint32_t(i.imm2);
      for (int l = 0; l < kLanes; ++l) {
        const uint32_t k = uint32_t(au[l]);
        du[l] = k < len ? file_[size_t(uint32_t(i.imm) + k) * kLanes + l] : Word(0);
      }
      break;
    }
    case Op::kStoreIdx:
    case Op::kSample:
    case Op::kCheck:
    case Op::kCheckNewInf: break;  // handled above
  }
  if (masked) {
    Word* d = slot(i.dst);
    for (int l = 0; l < kLanes; ++l)
      if ((exec_ >> l) & 1) d[l] = du[l];
  }
}

namespace {

texture::TextureTarget target_of(ir::SamplerDim d) {
  switch (d) {
    case ir::SamplerDim::k2D: return texture::TextureTarget::k2D;
    case ir::SamplerDim::k3D: return texture::TextureTarget::k3D;
    case ir::SamplerDim::kCube: return texture::TextureTarget::kCube;
    case ir::SamplerDim::k2DArray: return texture::TextureTarget::k2DArray;
  }
  return texture::TextureTarget::k2D;
}

texture::TexelKind kind_of(ir::ScalarType t) {
  return t == ir::ScalarType::kInt ? texture::TexelKind::kInt : t == ir::ScalarType::kUint ? texture::TexelKind::kUint : texture::TexelKind::kFloat;
}

/// Whether a lookup of this sampler type reads `tex` at all. GL binds a texture per target on
/// each unit, so a samplerCube on a unit holding only a 2D texture reads the unit's (empty,
/// incomplete) cube binding: (0, 0, 0, 1). A sampler of the wrong kind (isampler on a float
/// texture, a shadow sampler on a colour texture) is undefined in GLSL ES 3.00 §8.8; it gets
/// the same value.
bool reads(const texture::Texture& tex, const ir::TexOp& t) {
  if (tex.target != target_of(t.dim) || tex.kind() != kind_of(t.result)) return false;
  return !t.shadow || texture::format_info(tex.format).depth;
}

}  // namespace

template <class P>
void Executor<P>::sample(const ir::Inst& i) {
  const ir::TexOp& t = stage_.tex_ops[i.imm];
  if constexpr (P::kWide) {
    // The texture unit takes binary32 operands: narrow them into io_, sample there, and widen
    // the four results back into the file.
    // The module's tex op names the same operands in the same order, with their registers'
    // types (at most 12: sampler, 4 coordinates, lod or bias, 3 + 3 gradients).
    std::array<ir::Reg, 12> regs{};
    size_t n = 0;
    ir::for_each_tex_operand(stage_.module->tex_ops[size_t(i.imm)], [&](ir::Reg r) { regs[n++] = r; });
    size_t k = 0;
    ir::for_each_tex_operand(t, [&](ir::Reg s) { narrow(s, stage_.module->regs[regs[k++]].type); });
    sample_binary32(i, t);
    const ir::ScalarType result = t.kind == ir::TexKind::kSize ? ir::ScalarType::kInt : t.result;
    for (uint32_t r = 0; r < 4; ++r) widen(i.dst + r, result);
  } else {
    sample_binary32(i, t);
  }
}

template <class P>
void Executor<P>::sample_binary32(const ir::Inst& i, const ir::TexOp& t) {
  const uint32_t* unit = tslot(t.sampler);
  float* out[4];
  for (int k = 0; k < 4; ++k) out[k] = tfslot(i.dst + Reg(k));
  auto texture_of = [&](int l) -> const texture::Texture* {
    return unit[l] < texture::kMaxTextureUnits && textures_ ? (*textures_)[unit[l]] : nullptr;
  };
  if (t.kind == ir::TexKind::kSize) {
    const int32_t* lod = reinterpret_cast<const int32_t*>(tslot(t.lod_or_bias));
    for (int l = 0; l < kLanes; ++l) {
      const texture::Texture* tex = texture_of(l);
      int size[3] = {0, 0, 0};
      // ES 3.0 §3.8.12 textureSize: the size of level_base + lod, from level_base's size
      if (tex && tex->target == target_of(t.dim)) texture::texture_size(*tex, lod[l], size);
      for (int k = 0; k < 3; ++k) reinterpret_cast<int32_t*>(out[k])[l] = size[k];
      reinterpret_cast<int32_t*>(out[3])[l] = 0;
    }
    return;
  }
  // Fast path: a 2D float lookup where every lane reads one texture, so its completeness,
  // filters and levels are resolved once for the batch.
  if (t.kind != ir::TexKind::kFetch && textures_ && t.dim == ir::SamplerDim::k2D && !t.shadow &&
      t.result == ir::ScalarType::kFloat) {
    bool uniform_unit = true;
    for (int l = 1; l < kLanes; ++l) uniform_unit = uniform_unit && unit[l] == unit[0];
    const texture::Texture* tex = uniform_unit ? texture_of(0) : nullptr;
    if (tex && reads(*tex, t)) {
      const float* s = tfslot(t.coord[0]);
      const float* tc = tfslot(t.coord[1]);
      texture::SamplePlan p = texture::plan_sampling(*tex, rules_);
      if (p.incomplete) {
        for (int l = 0; l < kLanes; ++l) out[0][l] = out[1][l] = out[2][l] = 0, out[3][l] = 1;
      } else if (!p.needs_lod) {
        texture::sample_2d_lanes(*tex, s, tc, t.offset[0], t.offset[1], out);
      } else {
        alignas(64) float lod[kLanes];
        lods_2d(t, p, lod);
        texture::sample_2d_lod_lanes(p, s, tc, lod, t.offset[0], t.offset[1], out);
      }
      return;
    }
  }
  // The general path, lane by lane: any target, shadow and integer lookups, texelFetch, and
  // lanes reading different units (planned again only when the texture changes).
  const int dims = t.dim == ir::SamplerDim::k2D ? 2 : 3;
  const uint32_t* c[3] = {nullptr, nullptr, nullptr};
  for (int k = 0; k < dims && k < t.coord_count; ++k) c[k] = tslot(t.coord[k]);
  const float* dref = t.shadow && t.coord_count > dims ? tfslot(t.coord[dims]) : nullptr;
  const int32_t* fetch_lod =
      t.kind == ir::TexKind::kFetch && t.lod_or_bias != ir::kNoReg ? reinterpret_cast<const int32_t*>(tslot(t.lod_or_bias)) : nullptr;
  const texture::TexelKind result_kind = kind_of(t.result);
  const texture::Texture* planned = nullptr;
  texture::SamplePlan plan;
  bool usable = false;
  texture::SampleRequest req;
  req.offset_x = t.offset[0];
  req.offset_y = t.offset[1];
  req.offset_z = t.offset[2];
  for (int l = 0; l < kLanes; ++l) {
    const texture::Texture* tex = texture_of(l);
    if (tex && tex != planned) {
      plan = texture::plan_sampling(*tex, rules_);
      plan.compare = plan.compare && t.shadow;  // a non-shadow sampler reads D itself
      usable = reads(*tex, t);
      planned = tex;
    }
    float rgba[4];
    if (!tex || !usable || plan.incomplete) {
      texture::incomplete_value(result_kind, rgba);  // an unbound unit samples like an incomplete texture
    } else if (t.kind == ir::TexKind::kFetch) {
      auto coord = [&](int k) { return c[k] ? int32_t(c[k][l]) + t.offset[k] : 0; };
      texture::fetch_texel(plan, coord(0), coord(1), coord(2), fetch_lod ? fetch_lod[l] : 0, rgba);
    } else {
      req.s = c[0] ? std::bit_cast<float>(c[0][l]) : 0.0f;
      req.t = c[1] ? std::bit_cast<float>(c[1][l]) : 0.0f;
      req.r = c[2] ? std::bit_cast<float>(c[2][l]) : 0.0f;
      req.dref = dref ? dref[l] : 0.0f;
      req.lod = plan.needs_lod ? lane_lod(t, plan, l) : 0.0f;  // else the LOD cannot change the result
      texture::sample(plan, req, rgba);
    }
    for (int k = 0; k < 4; ++k) out[k][l] = rgba[k];
  }
}

template <class P>
void Executor<P>::lods_2d(const ir::TexOp& t, const texture::SamplePlan& plan, float* lod) {
  if (t.kind == ir::TexKind::kLod) {
    std::memcpy(lod, tfslot(t.lod_or_bias), kLanes * sizeof(float));
    return;
  }
  if (t.kind != ir::TexKind::kGrad && vertex_stage_) {
    for (int l = 0; l < kLanes; ++l) lod[l] = lane_lod(t, plan, l);
    return;
  }
  // lane_lod's arithmetic, a phase at a time over all lanes so that the loops vectorize.
  alignas(64) float dudx[kLanes], dvdx[kLanes], dudy[kLanes], dvdy[kLanes], rho[kLanes];
  if (t.kind == ir::TexKind::kGrad) {
    auto grad = [&](ir::Reg r, float* d) {
      if (r == ir::kNoReg) std::fill_n(d, kLanes, 0.0f);
      else std::memcpy(d, tfslot(r), kLanes * sizeof(float));
    };
    grad(t.ddx[0], dudx);
    grad(t.ddx[1], dvdx);
    grad(t.ddy[0], dudy);
    grad(t.ddy[1], dvdy);
  } else {
    // fine differences within the quad (lane 4q + x + 2y): dx per row, dy per column
    const float* s = tfslot(t.coord[0]);
    const float* c = tfslot(t.coord[1]);
    for (int q = 0; q < kLanes; q += 4) {
      float sx0 = s[q + 1] - s[q], sx1 = s[q + 3] - s[q + 2], sy0 = s[q + 2] - s[q], sy1 = s[q + 3] - s[q + 1];
      float tx0 = c[q + 1] - c[q], tx1 = c[q + 3] - c[q + 2], ty0 = c[q + 2] - c[q], ty1 = c[q + 3] - c[q + 1];
      dudx[q] = dudx[q + 1] = sx0, dudx[q + 2] = dudx[q + 3] = sx1;
      dvdx[q] = dvdx[q + 1] = tx0, dvdx[q + 2] = dvdx[q + 3] = tx1;
      dudy[q] = dudy[q + 2] = sy0, dudy[q + 1] = dudy[q + 3] = sy1;
      dvdy[q] = dvdy[q + 2] = ty0, dvdy[q + 1] = dvdy[q + 3] = ty1;
    }
  }
  const float w = plan.base_w, h = plan.base_h;
  for (int l = 0; l < kLanes; ++l)
    rho[l] = texture::rho_from_texel_gradients(dudx[l] * w, dvdx[l] * h, dudy[l] * w, dvdy[l] * h);
  for (int l = 0; l < kLanes; ++l) {
    if (!(rho[l] == last_rho_)) {
      last_rho_ = rho[l];
      last_log2_rho_ = std::log2(rho[l]);
    }
    lod[l] = last_log2_rho_;
  }
  if (t.kind == ir::TexKind::kBias) {
    const float* bias = tfslot(t.lod_or_bias);
    for (int l = 0; l < kLanes; ++l) lod[l] = texture::biased_lod(plan, lod[l], bias[l]);
  }
}

template <class P>
float Executor<P>::lane_lod(const ir::TexOp& t, const texture::SamplePlan& plan, int l) {
  if (t.kind == ir::TexKind::kLod) return tfslot(t.lod_or_bias)[l];
  const int dims = t.dim == ir::SamplerDim::k2D ? 2 : 3;
  float dx[3] = {0, 0, 0}, dy[3] = {0, 0, 0};
  if (t.kind == ir::TexKind::kGrad) {
    for (int k = 0; k < dims; ++k) {
      if (t.ddx[k] != ir::kNoReg) dx[k] = tfslot(t.ddx[k])[l];
      if (t.ddy[k] != ir::kNoReg) dy[k] = tfslot(t.ddy[k])[l];
    }
  } else if (vertex_stage_) {
    // GLSL ES 3.00 §8.8 / ES 1.00 §8.7: without derivatives a vertex shader's implicit lookup
    // uses the base level: λ_base = 0 (any bias still adds).
    return t.kind == ir::TexKind::kBias ? texture::biased_lod(plan, 0.0f, tfslot(t.lod_or_bias)[l]) : 0.0f;
  } else {
    // fine differences within the quad (lane 4q + x + 2y)
    int q = l & ~3, row = (l - q) >> 1, col = (l - q) & 1;
    for (int k = 0; k < dims; ++k) {
      const float* c = tfslot(t.coord[k]);
      dx[k] = c[q + 2 * row + 1] - c[q + 2 * row];
      dy[k] = c[q + 2 + col] - c[q + col];
    }
  }
  float lod;
  switch (t.dim) {
    case ir::SamplerDim::k3D: lod = texture::lod_from_gradients_3d(plan, dx, dy); break;
    case ir::SamplerDim::kCube: {
      float dir[3] = {tfslot(t.coord[0])[l], tfslot(t.coord[1])[l], tfslot(t.coord[2])[l]};
      lod = texture::lod_from_gradients_cube(plan, dir, dx, dy);
      break;
    }
    default: {  // 2D, 2D array: s, t
      // Neighbouring lanes mostly share ρ: log2 (a libm call) runs once per distinct value.
      float rho = texture::rho_from_texel_gradients(dx[0] * plan.base_w, dx[1] * plan.base_h, dy[0] * plan.base_w,
                                           dy[1] * plan.base_h);
      if (!(rho == last_rho_)) {
        last_rho_ = rho;
        last_log2_rho_ = std::log2(rho);
      }
      lod = last_log2_rho_;
      break;
    }
  }
  if (t.kind == ir::TexKind::kBias) lod = texture::biased_lod(plan, lod, tfslot(t.lod_or_bias)[l]);
  return lod;
}

template class Executor<Fp32Policy>;
template class Executor<Fp64Policy>;

// After every definition: a use of Executor<P> ahead of inst()'s definition instantiates the
// class early, and GCC then drops inst()'s target_clones (kernel_clones.h), costing the fp32
// path its AVX2 loops (measured: 7-10% on the Phong benchmarks).
std::unique_ptr<StageExecutor> make_executor(const CompiledStage& stage, const Budget& budget) {
  if (stage.module && stage.module->binary64) return std::make_unique<Executor<Fp64Policy>>(stage, budget);
  return std::make_unique<Executor<Fp32Policy>>(stage, budget);
}

}  // namespace fragcheck::interp
