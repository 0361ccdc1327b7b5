// reduce (reducer.h). Edits are numbered by a walk over the program (functions, then main,
// statements before their expressions, outer before inner): edit k is the k-th candidate on
// that walk, so applying one is the same walk that stops at k.
#include "fuzz_diff/reducer.h"

namespace fragcheck::fuzz_diff {

namespace {

Expr literal_of(Ty t) {
  switch (t) {
    case Ty::kInt: return Expr{Expr::Kind::kLiteral, t, "1", {}};
    case Ty::kBool: return Expr{Expr::Kind::kLiteral, t, "true", {}};
    case Ty::kFloat: return Expr{Expr::Kind::kLiteral, t, "0.500", {}};
    default: return Expr{Expr::Kind::kCall, t, ty_name(t), {Expr{Expr::Kind::kLiteral, Ty::kFloat, "0.500", {}}}};
  }
}

class Walk {
 public:
  explicit Walk(int target) : target_(target) {}
  int count() const { return n_; }
  bool applied() const { return applied_; }

  void program(ShaderProgram& p) {
    for (Function& f : p.functions) block(f.body, false);
    block(p.main_body, true);
  }

 private:
  bool take() { return !applied_ && n_++ == target_; }

  void block(std::vector<Stmt>& b, bool is_main) {
    for (size_t k = 0; k < b.size(); ++k) {
      // The colour write ending main stays: without it the output is undefined.
      const bool last_of_main = is_main && k + 1 == b.size();
      if (!last_of_main && take()) {
        b.erase(b.begin() + long(k));
        applied_ = true;
        return;
      }
      stmt(b[k]);
      if (applied_) return;
    }
  }

  void stmt(Stmt& s) {
    // An assignment's target stays an l-value: only its value (and sub-expressions) change.
    for (size_t k = s.kind == Stmt::Kind::kAssign ? 1 : 0; k < s.exprs.size(); ++k) {
      expr(s.exprs[k]);
      if (applied_) return;
    }
    block(s.body, false);
    if (applied_) return;
    block(s.else_body, false);
  }

  void expr(Expr& e) {
    if (e.kind != Expr::Kind::kLiteral && e.kind != Expr::Kind::kName && e.kind != Expr::Kind::kMember &&
        e.kind != Expr::Kind::kIndex) {
      if (take()) {
        e = literal_of(e.type);
        applied_ = true;
        return;
      }
      for (size_t k = 0; k < e.args.size(); ++k) {
        if (e.args[k].type != e.type) continue;
        if (take()) {
          Expr child = e.args[k];
          e = std::move(child);
          applied_ = true;
          return;
        }
      }
    }
    for (Expr& a : e.args) {
      expr(a);
      if (applied_) return;
    }
  }

  int target_, n_ = 0;
  bool applied_ = false;
};

int edit_count(ShaderProgram p) {
  Walk w(-1);
  w.program(p);
  return w.count();
}

}  // namespace

ShaderProgram reduce(ShaderProgram p, const std::function<bool(const ShaderProgram&)>& still_fails,
                     int max_attempts, ReduceStats* stats) {
  ReduceStats st;
  int k = 0;
  while (st.attempts < max_attempts && k < edit_count(p)) {
    ShaderProgram q = p;
    Walk w(k);
    w.program(q);
    if (!w.applied()) break;
    ++st.attempts;
    if (still_fails(q)) {
      p = std::move(q);
      ++st.kept;  // the same index now names the next candidate
    } else {
      ++k;
    }
  }
  if (stats) *stats = st;
  return p;
}

}  // namespace fragcheck::fuzz_diff
