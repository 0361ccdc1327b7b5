// The quad-batched interpreter: runs a stage over 64 lanes at a time. Every op runs across all
// lanes in a tight loop; only writes to variables and outputs, and discard, look at the
// execution mask; loops run while any lane is active (the SwiftShader model).
#pragma once

#include <cmath>
#include <cstdint>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "interp/compiled_stage.h"
#include "interp/policy.h"
#include "interp/renderer.h"
#include "interp/stage_kernel.h"
#include "texture/texture.h"
#include "texture/sample.h"

namespace fragcheck::interp {

/// A runtime error in user code (budget exceeded): reported with the shader's location.
struct RuntimeError : std::runtime_error {
  RuntimeError(const std::string& msg, ir::SourceLoc l) : std::runtime_error(msg), loc(l) {}
  ir::SourceLoc loc;
};

/// What one Check site (Module::checks) found: how many lanes held, and the first of them in
/// draw order (the smallest batch key, then lane).
struct CheckCount {
  uint64_t lanes = 0;
  uint64_t first_key = UINT64_MAX;
  int first_x = -1, first_y = -1;  // the pixel, or (vertex index, -1) in a vertex stage
};

/// What the pipeline sees of a stage's executor, whatever its word policy: the interface
/// registers in their binary32 layout, and the run. One virtual call per batch, not per op.
class StageExecutor {
 public:
  virtual ~StageExecutor() = default;

  /// Lanes of an interface register (a module input, output or uniform), 32 bits per lane.
  virtual uint32_t* reg(ir::Reg r) = 0;
  float* freg(ir::Reg r) { return reinterpret_cast<float*>(reg(r)); }

  /// Copy uniform values (one word per register) into the file, broadcast to all lanes.
  virtual void set_uniform_words(ir::Reg first, const std::vector<uint32_t>& words) = 0;
  /// The textures by unit and the API whose sampling rules apply (texture_sample.h TextureRules).
  void set_textures(const std::array<const texture::Texture*, texture::kMaxTextureUnits>* t, Api api) {
    textures_ = t;
    rules_ = api == Api::kGles2 ? texture::es2_rules() : api == Api::kGles3 ? texture::es3_rules() : texture::desktop_rules();
  }

  /// Runs the body through a compiled kernel instead of interpreting it (nullptr: interpret).
  /// The kernel must have been emitted for this executor's word policy.
  void set_kernel(StageKernelFn k) { kernel_ = k; }

  /// Zero the variables and run the stage for the lanes in `active`. Returns the lanes that
  /// were not discarded.
  virtual uint64_t run(uint64_t active) = 0;

  /// Whom the next runs' Check findings are about: the lanes in `real` (others are helper
  /// lanes, which never count), lane l being pixel (xs[l], ys[l]), or vertex xs[l] when ys is
  /// null. `key` orders batches in draw order for the first finding.
  void set_lane_context(uint64_t real, const int* xs, const int* ys, uint64_t key) {
    real_lanes_ = real;
    lane_x_ = xs;
    lane_y_ = ys;
    batch_key_ = key;
  }
  /// Marks map[y * width + x] for each pixel a Check finds (nullptr: no map).
  void set_finding_map(uint8_t* map, int width) {
    finding_map_ = map;
    map_width_ = width;
  }
  /// The findings of every run so far, by Module::checks index.
  const std::vector<CheckCount>& check_counts() const { return checks_; }

 protected:
  const std::array<const texture::Texture*, texture::kMaxTextureUnits>* textures_ = nullptr;
  texture::TextureRules rules_ = texture::es2_rules();
  StageKernelFn kernel_ = nullptr;
  std::vector<CheckCount> checks_;     // per Module::checks site
  uint64_t real_lanes_ = ~0ull, batch_key_ = 0;
  const int* lane_x_ = nullptr;
  const int* lane_y_ = nullptr;
  uint8_t* finding_map_ = nullptr;
  int map_width_ = 0;
};

/// The executor of a stage under a word policy (interp/policy.h), built for the stage's
/// module: Executor<Fp64Policy> for a module lowered at fp64 (Module::binary64).
std::unique_ptr<StageExecutor> make_executor(const CompiledStage& stage, const Budget& budget);

/// Per-thread state for one stage: the register file (reg x lane, SoA) and masks.
template <class Policy>
class Executor final : public StageExecutor {
 public:
  using Real = typename Policy::Real;
  using Word = typename Policy::Word;

  Executor(const CompiledStage& stage, const Budget& budget);

  uint32_t* reg(ir::Reg r) override {
    if constexpr (Policy::kWide) return &io_[size_t(stage_.slot_of[r]) * kLanes];
    else return slot(stage_.slot_of[r]);
  }
  void set_uniform_words(ir::Reg first, const std::vector<uint32_t>& words) override;
  uint64_t run(uint64_t active) override;

 private:
  struct Breakable {
    uint64_t break_mask = 0, continue_mask = 0;
    bool is_loop = false;
  };
  void block(const ir::Block& b);
  void stmt(const ir::Stmt& s);
  void if_stmt(const ir::IfStmt& f);
  void loop_stmt(const ir::LoopStmt& l);
  void switch_stmt(const ir::SwitchStmt& sw);
  void scope_stmt(const ir::ScopeStmt& sc);
  void jump(const ir::JumpStmt& j);
  void inst(const ir::Inst& i);
  void sample(const ir::Inst& i);
  void sample_binary32(const ir::Inst& i, const ir::TexOp& t);
  /// Lane l's λ' for a lookup: the explicit lod, or λ_base from the gradients (given, or the
  /// quad's fine differences; 0 in a vertex shader) plus the clamped bias.
  float lane_lod(const ir::TexOp& t, const texture::SamplePlan& plan, int l);
  /// lane_lod for all lanes of a 2D lookup (the fast path), with the same results.
  void lods_2d(const ir::TexOp& t, const texture::SamplePlan& plan, float* lod);
  uint64_t mask_of(ir::Reg cond) const;
  Word* slot(uint32_t s) { return &file_[size_t(s) * kLanes]; }
  Real* rslot(uint32_t s) { return reinterpret_cast<Real*>(slot(s)); }
  /// A texture lookup's operands and results in binary32 words: the file itself, or under
  /// fp64 the io_ copy that sample() narrows them into (texture units take binary32).
  uint32_t* tslot(uint32_t s) {
    if constexpr (Policy::kWide) return &io_[size_t(s) * kLanes];
    else return slot(s);
  }
  float* tfslot(uint32_t s) { return reinterpret_cast<float*>(tslot(s)); }
  /// fp64: slot s's lanes between the file and io_, by the type the slot holds.
  void widen(uint32_t s, ir::ScalarType t);
  void narrow(uint32_t s, ir::ScalarType t);
  void count(const ir::SourceLoc& loc, uint64_t n);
  uint64_t run_kernel(uint64_t active);
  static int32_t kernel_sample(KernelContext* ctx, int32_t tex_op, uint32_t dst);
  static int32_t kernel_check(KernelContext* ctx, int32_t site, uint64_t lanes);
  /// Counts the lanes of `hit` (helper lanes dropped) for check site `site`.
  void record_check(int32_t site, uint64_t hit);

  const CompiledStage& stage_;
  Budget budget_;
  std::vector<Word> file_;
  std::vector<Word> scratch_;
  // fp64 only: the interface in binary32 (slot-indexed like the file), and the slots the
  // run widens from it on entry and narrows into it on exit.
  std::vector<uint32_t> io_;
  std::vector<std::pair<uint32_t, ir::ScalarType>> io_in_, io_out_;
  bool vertex_stage_ = false;
  float last_rho_ = 0, last_log2_rho_ = -INFINITY;  // lane_lod's log2 cache (log2 0 = -inf)
  uint64_t exec_ = 0, batch_ = 0, killed_ = 0;
  std::vector<Breakable> breakables_;
  std::vector<uint64_t> returns_;
  uint64_t executed_ = 0;
  std::exception_ptr kernel_failure_;  // what a kernel callback threw
};

}  // namespace fragcheck::interp
