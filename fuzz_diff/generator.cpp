// generate_shader (generator.h). Each expression is built with a bound on its magnitude; an
// operation whose bound would pass kClampAt is wrapped in clamp(), so no value can overflow
// and every built-in stays in its domain by construction, not by luck.
#include "fuzz_diff/generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

namespace fragcheck::fuzz_diff {

namespace {

constexpr double kClampAt = 64.0;

struct Var {
  std::string name;
  Ty type = Ty::kFloat;
  double mag = 1;  // |value| <= mag, componentwise
  bool writable = true;
  int array = 0;        // > 0: an array of that many elements of `type`
  bool structure = false;  // struct S { float f; vec3 v; }
  int loop_trip = 0;    // a loop index: in [0, loop_trip)
};

struct E {
  Expr e;
  double mag = 1;
};

Expr lit(Ty t, const std::string& text) { return Expr{Expr::Kind::kLiteral, t, text, {}}; }
Expr name(Ty t, const std::string& n) { return Expr{Expr::Kind::kName, t, n, {}}; }
Expr call(Ty t, const std::string& f, std::vector<Expr> args) { return Expr{Expr::Kind::kCall, t, f, std::move(args)}; }
Expr bin(Ty t, const std::string& op, Expr a, Expr b) {
  return Expr{Expr::Kind::kBinary, t, op, {std::move(a), std::move(b)}};
}
Expr un(Ty t, const std::string& op, Expr a) { return Expr{Expr::Kind::kUnary, t, op, {std::move(a)}}; }

std::string float_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}
Expr flit(double v) { return lit(Ty::kFloat, float_text(v)); }

class Generator {
 public:
  Generator(uint64_t seed, const GeneratorOptions& o) : rng_(seed), o_(o) { p_.version = o.version; }

  ShaderProgram run() {
    make_uniforms();
    for (int f = 0; f < o_.functions && chance(0.7); ++f) make_function(f);
    scopes_.assign(1, globals());
    budget_ = o_.max_statements;
    in_main_ = true;
    p_.main_body = block(0);
    // The colour: three float expressions over what main computed, squashed into [0, 1]
    // linearly (no fract: a small difference stays small).
    std::vector<Expr> colour;
    for (int k = 0; k < 3; ++k) {
      E v = expr(Ty::kFloat, 2);
      const double scale = 0.5 / std::max(1.0, v.mag);
      colour.push_back(call(Ty::kFloat, "clamp",
                            {bin(Ty::kFloat, "+", bin(Ty::kFloat, "*", v.e, flit(scale)), flit(0.5)), flit(0.0), flit(1.0)}));
    }
    colour.push_back(flit(1.0));
    Stmt out;
    out.kind = Stmt::Kind::kAssign;
    out.exprs = {name(Ty::kVec4, p_.version == 300 ? "fc_color" : "gl_FragColor"), call(Ty::kVec4, "vec4", colour)};
    p_.main_body.push_back(std::move(out));
    return std::move(p_);
  }

 private:
  // ---- randomness
  int pick(int n) { return int(std::uniform_int_distribution<int>(0, n - 1)(rng_)); }
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  Ty any_numeric() {
    static const Ty kTypes[] = {Ty::kFloat, Ty::kFloat, Ty::kVec2, Ty::kVec3, Ty::kVec4, Ty::kInt};
    return kTypes[pick(6)];
  }
  bool es3() const { return p_.version == 300; }
  std::string fresh(const char* prefix) { return prefix + std::to_string(counter_++); }

  // ---- scopes
  std::vector<Var> globals() {
    std::vector<Var> g;
    g.push_back({"v_texcoord", Ty::kVec2, 1.0, false});
    for (const Uniform& u : p_.uniforms) {
      double m = 0;
      for (double v : u.values) m = std::max(m, std::fabs(v));
      g.push_back({u.name, u.type, std::max(m, 1.0), false});
    }
    return g;
  }
  std::vector<const Var*> visible(const std::function<bool(const Var&)>& ok) const {
    std::vector<const Var*> out;
    for (const auto& s : scopes_)
      for (const Var& v : s)
        if (ok(v)) out.push_back(&v);
    return out;
  }

  void make_uniforms() {
    const int n = 2 + pick(4);
    for (int k = 0; k < n; ++k) {
      Uniform u;
      u.type = k == 0 ? Ty::kFloat : chance(0.2) ? Ty::kInt : vec_of(1 + pick(4));
      u.name = "u" + std::to_string(k);
      for (int c = 0; c < ty_components(u.type); ++c)
        u.values.push_back(u.type == Ty::kInt ? double(pick(9) - 4) : std::round(uniform(-2, 2) * 1000) / 1000);
      p_.uniforms.push_back(u);
    }
  }

  // ---- expressions
  E clamp_to(E v, double bound) {
    if (v.mag <= bound) return v;
    if (v.e.type == Ty::kInt) {
      const std::string b = std::to_string(int(bound));
      if (es3()) return {call(Ty::kInt, "clamp", {v.e, lit(Ty::kInt, "-" + b), lit(Ty::kInt, b)}), bound};
      return {call(Ty::kInt, "int",
                   {call(Ty::kFloat, "clamp", {call(Ty::kFloat, "float", {v.e}), flit(-bound), flit(bound)})}),
              bound};
    }
    return {call(v.e.type, "clamp", {v.e, flit(-bound), flit(bound)}), bound};
  }

  E literal(Ty t) {
    switch (t) {
      case Ty::kInt: {
        const int v = pick(11) - 5;
        return {lit(t, std::to_string(v)), double(std::abs(v))};
      }
      case Ty::kBool: return {lit(t, chance(0.5) ? "true" : "false"), 1};
      case Ty::kFloat: {
        const double v = std::round(uniform(-2, 2) * 1000) / 1000;
        return {flit(v), std::max(std::fabs(v), 0.001)};
      }
      default: {
        std::vector<Expr> parts;
        double m = 0;
        for (int c = 0; c < ty_components(t); ++c) {
          const double v = std::round(uniform(-2, 2) * 1000) / 1000;
          parts.push_back(flit(v));
          m = std::max(m, std::fabs(v));
        }
        return {call(t, ty_name(t), parts), m};
      }
    }
  }

  std::string swizzle(int from, int to) {
    static const char kLetters[] = "xyzw";
    std::string s;
    for (int k = 0; k < to; ++k) s += kLetters[pick(from)];
    return s;
  }

  /// A variable (or part of one) of type t, if any is visible.
  bool variable(Ty t, E* out) {
    std::vector<E> options;
    for (const auto& scope : scopes_)
      for (const Var& v : scope) {
        if (v.structure) {
          Expr base = name(Ty::kFloat, v.name);
          if (t == Ty::kFloat) options.push_back({Expr{Expr::Kind::kMember, t, "f", {base}}, v.mag});
          if (t == Ty::kVec3) options.push_back({Expr{Expr::Kind::kMember, t, "v", {base}}, v.mag});
          continue;
        }
        if (v.array > 0) {
          if (v.type != t) continue;
          options.push_back({Expr{Expr::Kind::kIndex, t, "", {name(t, v.name), index_into(v.array)}}, v.mag});
          continue;
        }
        if (v.type == t) options.push_back({name(t, v.name), v.mag});
        // A swizzle of a vector gives a float or a smaller (or repeated) vector.
        const int vc = ty_components(v.type), tc = ty_components(t);
        if (v.type != Ty::kInt && v.type != Ty::kBool && vc > 1 && t != Ty::kInt && t != Ty::kBool && tc <= 4)
          options.push_back({Expr{Expr::Kind::kMember, t, swizzle(vc, tc), {name(v.type, v.name)}}, v.mag});
      }
    if (options.empty()) return false;
    *out = options[size_t(pick(int(options.size())))];
    return true;
  }

  /// An index certainly inside [0, size): a constant, a loop index whose trip fits, or (ES 3.00,
  /// which allows any integer index) a clamped expression.
  Expr index_into(int size) {
    std::vector<const Var*> loops = visible([&](const Var& v) { return v.loop_trip > 0 && v.loop_trip <= size; });
    if (!loops.empty() && chance(0.5)) return name(Ty::kInt, loops[size_t(pick(int(loops.size())))]->name);
    if (es3() && depth_left_ > 0 && chance(0.3)) {
      E i = expr(Ty::kInt, 1);
      return call(Ty::kInt, "clamp", {i.e, lit(Ty::kInt, "0"), lit(Ty::kInt, std::to_string(size - 1))});
    }
    return lit(Ty::kInt, std::to_string(pick(size)));
  }

  E leaf(Ty t) {
    E v;
    if (chance(0.75) && variable(t, &v)) return v;
    return literal(t);
  }

  E expr(Ty t, int depth) {
    const int saved = depth_left_;
    depth_left_ = depth;
    E r = depth <= 0 || chance(0.25) ? leaf(t) : t == Ty::kInt ? int_expr(depth) : t == Ty::kBool ? bool_expr(depth)
                                                                                               : float_expr(t, depth);
    depth_left_ = saved;
    return r;
  }

  E float_expr(Ty t, int d) {
    const int n = ty_components(t);
    auto sub = [&](Ty ty) { return expr(ty, d - 1); };
    switch (pick(22)) {
      case 0: case 1: {
        E a = sub(t), b = sub(t);
        return clamp_to({bin(t, "+", a.e, b.e), a.mag + b.mag}, kClampAt);
      }
      case 2: {
        E a = sub(t), b = sub(t);
        return clamp_to({bin(t, "-", a.e, b.e), a.mag + b.mag}, kClampAt);
      }
      case 3: case 4: {
        E a = sub(t), b = chance(0.3) && n > 1 ? sub(Ty::kFloat) : sub(t);
        return clamp_to({bin(t, "*", a.e, b.e), a.mag * b.mag}, kClampAt);
      }
      case 5: {
        E a = sub(t), b = sub(t);
        return {bin(t, "/", a.e, bin(t, "+", call(t, "abs", {b.e}), flit(0.5))), a.mag * 2};
      }
      case 6: {
        E a = sub(t);
        return {un(t, "-", a.e), a.mag};
      }
      case 7: return {call(t, chance(0.5) ? "sin" : "cos", {sub(t).e}), 1};
      case 8: {
        E a = sub(t);
        return {call(t, "sqrt", {call(t, "abs", {a.e})}), std::sqrt(a.mag)};
      }
      case 9: return {call(t, "exp", {call(t, "clamp", {sub(t).e, flit(-3), flit(3)})}), 20.1};
      case 10: {
        E a = sub(t);
        return {call(t, "log", {bin(t, "+", call(t, "abs", {a.e}), flit(0.5))}), std::max(0.7, std::log(a.mag + 0.5))};
      }
      case 11: {
        E a = sub(t);
        return clamp_to({call(t, "pow", {bin(t, "+", call(t, "abs", {a.e}), flit(0.25)),
                                         call(t, "clamp", {sub(t).e, flit(-2), flit(2)})}),
                         std::max(16.0, (a.mag + 0.25) * (a.mag + 0.25))},
                        kClampAt);
      }
      case 12: {
        E a = sub(t), b = sub(t);
        return {call(t, chance(0.5) ? "min" : "max", {a.e, b.e}), std::max(a.mag, b.mag)};
      }
      case 13: {
        E a = sub(t), b = sub(t);
        return {call(t, "mix", {a.e, b.e, call(Ty::kFloat, "clamp", {sub(Ty::kFloat).e, flit(0), flit(1)})}),
                std::max(a.mag, b.mag)};
      }
      case 14: {
        E a = sub(t);
        if (chance(0.5)) return {call(t, "fract", {a.e}), 1};
        return {call(t, "floor", {a.e}), a.mag + 1};
      }
      case 15: {
        E c = expr(Ty::kBool, d - 1), a = sub(t), b = sub(t);
        return {Expr{Expr::Kind::kTernary, t, "", {c.e, a.e, b.e}}, std::max(a.mag, b.mag)};
      }
      case 16: {
        if (t != Ty::kFloat) break;
        const Ty v = vec_of(2 + pick(3));
        E a = sub(v);
        if (chance(0.5)) return {call(t, "length", {a.e}), 2 * a.mag};
        E b = sub(v);
        return clamp_to({call(t, "dot", {a.e, b.e}), 4 * a.mag * b.mag}, kClampAt);
      }
      case 17: {
        if (t != Ty::kFloat) break;
        E i = expr(Ty::kInt, d - 1);
        return {call(t, "float", {i.e}), i.mag};
      }
      case 18: return {call(t, "smoothstep", {flit(-1), flit(1), sub(t).e}), 1};
      case 19: {
        E b = sub(t);
        return {call(t, "atan", {sub(t).e, bin(t, "+", call(t, "abs", {b.e}), flit(0.5))}), 1.6};
      }
      case 20: {
        if (n == 1) break;
        // normalize of a vector bounded away from zero; or a constructor from floats.
        if (chance(0.5)) return {call(t, "normalize", {bin(t, "+", call(t, "abs", {sub(t).e}), flit(0.5))}), 1};
        std::vector<Expr> parts;
        double m = 0;
        for (int k = 0; k < n; ++k) {
          E c = sub(Ty::kFloat);
          m = std::max(m, c.mag);
          parts.push_back(c.e);
        }
        return {call(t, ty_name(t), parts), m};
      }
      case 21: {
        E b = sub(t);
        return {call(t, "mod", {sub(t).e, bin(t, "+", call(t, "abs", {b.e}), flit(0.5))}), b.mag + 0.5};
      }
    }
    return leaf(t);
  }

  E int_expr(int d) {
    auto sub = [&] { return expr(Ty::kInt, d - 1); };
    switch (pick(es3() ? 8 : 5)) {
      case 0: {
        E a = sub(), b = sub();
        return clamp_to({bin(Ty::kInt, "+", a.e, b.e), a.mag + b.mag}, 64);
      }
      case 1: {
        E a = sub(), b = sub();
        return clamp_to({bin(Ty::kInt, "-", a.e, b.e), a.mag + b.mag}, 64);
      }
      case 2: {
        E a = clamp_to(sub(), 16), b = clamp_to(sub(), 16);
        return clamp_to({bin(Ty::kInt, "*", a.e, b.e), a.mag * b.mag}, 64);
      }
      case 3: {
        E f = clamp_to(expr(Ty::kFloat, d - 1), 50);
        return {call(Ty::kInt, "int", {f.e}), f.mag};
      }
      case 4: {
        E c = expr(Ty::kBool, d - 1), a = sub(), b = sub();
        return {Expr{Expr::Kind::kTernary, Ty::kInt, "", {c.e, a.e, b.e}}, std::max(a.mag, b.mag)};
      }
      // ES 3.00 only: defined integer division (of any signs, truncating), remainder and bit
      // operations on non-negative operands, abs/min/max of ints.
      case 5: {
        E a = sub(), b = sub();
        return {bin(Ty::kInt, "/", a.e, bin(Ty::kInt, "+", call(Ty::kInt, "abs", {b.e}), lit(Ty::kInt, "1"))), a.mag};
      }
      case 6: {
        E a = sub(), b = sub();
        static const char* kOps[] = {"%", "&", "|", "^"};
        const std::string op = kOps[pick(4)];
        Expr rhs = op == "%" ? bin(Ty::kInt, "+", call(Ty::kInt, "abs", {b.e}), lit(Ty::kInt, "1")) : call(Ty::kInt, "abs", {b.e});
        return {bin(Ty::kInt, op, call(Ty::kInt, "abs", {a.e}), rhs), std::max(a.mag, b.mag) * 2 + 1};
      }
      case 7: {
        E a = sub(), b = sub();
        return {call(Ty::kInt, chance(0.5) ? "min" : "max", {a.e, b.e}), std::max(a.mag, b.mag)};
      }
    }
    return leaf(Ty::kInt);
  }

  E bool_expr(int d) {
    switch (pick(4)) {
      case 0: case 1: {
        const Ty t = chance(0.7) ? Ty::kFloat : Ty::kInt;
        static const char* kOps[] = {"<", ">", "<=", ">=", "==", "!="};
        return {bin(Ty::kBool, kOps[pick(6)], expr(t, d - 1).e, expr(t, d - 1).e), 1};
      }
      case 2: {
        static const char* kOps[] = {"&&", "||", "^^", "=="};
        return {bin(Ty::kBool, kOps[pick(4)], expr(Ty::kBool, d - 1).e, expr(Ty::kBool, d - 1).e), 1};
      }
      case 3: return {un(Ty::kBool, "!", expr(Ty::kBool, d - 1).e), 1};
    }
    return leaf(Ty::kBool);
  }

  // ---- statements
  std::vector<Stmt> block(int nesting) {
    std::vector<Stmt> out;
    scopes_.emplace_back();
    const int n = 1 + pick(nesting == 0 ? 8 : 4);
    for (int k = 0; k < n && budget_ > 0; ++k) {
      --budget_;
      statement(nesting, &out);
    }
    scopes_.pop_back();
    return out;
  }

  void declare(Var v) { scopes_.back().push_back(std::move(v)); }

  void statement(int nesting, std::vector<Stmt>* out) {
    const int r = pick(100);
    Stmt s;
    if (r < 30) {  // a new local
      const Ty t = any_numeric();
      E init = clamp_to(expr(t, o_.max_depth), kClampAt);
      s.kind = Stmt::Kind::kDecl;
      s.type = t;
      s.name = fresh("l");
      s.exprs = {init.e};
      out->push_back(s);
      declare({s.name, t, init.mag});
      return;
    }
    if (r < 55) {  // an assignment, maybe compound, maybe to a swizzle or an element
      std::vector<const Var*> targets = visible([](const Var& v) { return v.writable; });
      if (targets.empty()) return statement(nesting, out);
      Var* v = const_cast<Var*>(targets[size_t(pick(int(targets.size())))]);
      Expr target;
      Ty t = v->type;
      if (v->structure) {
        const bool f = chance(0.5);
        t = f ? Ty::kFloat : Ty::kVec3;
        target = Expr{Expr::Kind::kMember, t, f ? "f" : "v", {name(Ty::kFloat, v->name)}};
      } else if (v->array > 0) {
        target = Expr{Expr::Kind::kIndex, t, "", {name(t, v->name), index_into(v->array)}};
      } else if (ty_components(t) > 1 && chance(0.3)) {
        // A write mask: distinct components.
        const int vc = ty_components(t), n = 1 + pick(vc);
        std::string letters = std::string("xyzw").substr(0, size_t(vc));
        std::shuffle(letters.begin(), letters.end(), rng_);
        t = vec_of(n);
        target = Expr{Expr::Kind::kMember, t, letters.substr(0, size_t(n)), {name(v->type, v->name)}};
      } else {
        target = name(t, v->name);
      }
      E value = expr(t, o_.max_depth);
      s.kind = Stmt::Kind::kAssign;
      if (t != Ty::kBool && chance(0.3)) {
        s.op = chance(0.5) ? "+=" : "-=";
        value.mag += v->mag;
      }
      // The variable's bound must hold after any number of such assignments (in a loop).
      value = clamp_to(value, std::max(v->mag, 1.0));
      if (s.op != "=") {
        // x += e can exceed x's bound; keep the plain form with a clamp around the sum.
        s.op = "=";
        value = clamp_to({bin(t, "+", target, value.e), v->mag + value.mag}, std::max(v->mag, 1.0));
      }
      s.exprs = {target, value.e};
      out->push_back(s);
      return;
    }
    if (r < 67 && nesting < 3) {  // if / else
      s.kind = Stmt::Kind::kIf;
      s.exprs = {expr(Ty::kBool, 3).e};
      s.body = block(nesting + 1);
      if (chance(0.5)) s.else_body = block(nesting + 1);
      out->push_back(s);
      return;
    }
    if (r < 75 && nesting < 3 && loops_ < 2) {  // a loop with a constant trip count
      s.kind = Stmt::Kind::kFor;
      s.name = fresh("i");
      s.trip = 1 + pick(4);
      scopes_.emplace_back();
      declare({s.name, Ty::kInt, double(s.trip), false, 0, false, s.trip});
      ++loops_;
      s.body = block(nesting + 1);
      --loops_;
      scopes_.pop_back();
      out->push_back(s);
      return;
    }
    if (r < 80 && loops_ > 0) {  // break or continue, under a condition
      Stmt j;
      j.kind = chance(0.5) ? Stmt::Kind::kBreak : Stmt::Kind::kContinue;
      s.kind = Stmt::Kind::kIf;
      s.exprs = {expr(Ty::kBool, 2).e};
      s.body = {j};
      out->push_back(s);
      return;
    }
    if (r < 82 && in_main_ && !discarded_) {  // discard, under a condition
      discarded_ = true;
      Stmt j;
      j.kind = Stmt::Kind::kDiscard;
      s.kind = Stmt::Kind::kIf;
      s.exprs = {expr(Ty::kBool, 2).e};
      s.body = {j};
      out->push_back(s);
      return;
    }
    if (r < 85 && !in_main_) {  // an early return
      Stmt j;
      j.kind = Stmt::Kind::kReturn;
      j.exprs = {clamp_to(expr(fn_result_, 2), kClampAt).e};
      s.kind = Stmt::Kind::kIf;
      s.exprs = {expr(Ty::kBool, 2).e};
      s.body = {j};
      out->push_back(s);
      return;
    }
    if (r < 90 && in_main_ && !p_.functions.empty()) {  // a call with out and inout arguments
      const Function& f = p_.functions[size_t(pick(int(p_.functions.size())))];
      std::vector<Expr> args;
      std::vector<std::string> used;
      bool ok = true;
      for (const Param& prm : f.params) {
        if (prm.qualifier == "in") {
          args.push_back(clamp_to(expr(prm.type, 2), kClampAt).e);
          continue;
        }
        std::vector<const Var*> c = visible([&](const Var& v) {
          return v.writable && !v.structure && v.array == 0 && v.type == prm.type &&
                 std::find(used.begin(), used.end(), v.name) == used.end();
        });
        if (c.empty()) {
          ok = false;
          break;
        }
        const Var* v = c[size_t(pick(int(c.size())))];
        used.push_back(v->name);
        args.push_back(name(v->type, v->name));
      }
      if (ok) {
        // out/inout arguments get values within kClampAt (the function clamps what it writes).
        for (const std::string& u : used)
          for (auto& scope : scopes_)
            for (Var& v : scope)
              if (v.name == u) v.mag = std::max(v.mag, kClampAt);
        s.kind = Stmt::Kind::kDecl;
        s.type = f.result;
        s.name = fresh("r");
        s.exprs = {call(f.result, f.name, args)};
        out->push_back(s);
        declare({s.name, f.result, kClampAt});
        return;
      }
      return statement(nesting, out);
    }
    if (r < 95) {  // an array, filled element by element
      s.kind = Stmt::Kind::kDecl;
      s.type = chance(0.7) ? Ty::kFloat : vec_of(2 + pick(3));
      s.name = fresh("a");
      s.array_size = 2 + pick(3);
      double m = 0;
      for (int k = 0; k < s.array_size; ++k) {
        E e = clamp_to(expr(s.type, 2), kClampAt);
        m = std::max(m, e.mag);
        s.exprs.push_back(e.e);
      }
      out->push_back(s);
      declare({s.name, s.type, m, true, s.array_size});
      return;
    }
    // A struct value.
    p_.has_struct = true;
    E f = clamp_to(expr(Ty::kFloat, 2), kClampAt), v = clamp_to(expr(Ty::kVec3, 2), kClampAt);
    s.kind = Stmt::Kind::kDecl;
    s.struct_value = true;
    s.name = fresh("s");
    s.exprs = {call(Ty::kFloat, "S", {f.e, v.e})};
    out->push_back(s);
    declare({s.name, Ty::kFloat, std::max(f.mag, v.mag), true, 0, true});
  }

  void make_function(int index) {
    Function f;
    f.name = "f" + std::to_string(index);
    f.result = chance(0.6) ? Ty::kFloat : vec_of(2 + pick(3));
    f.params = {{"in", Ty::kFloat, "p0"}, {"inout", vec_of(2 + pick(3)), "p1"}, {"out", Ty::kFloat, "p2"}};
    scopes_.assign(1, globals());
    scopes_.emplace_back();
    declare({"p0", Ty::kFloat, kClampAt, true});
    declare({"p1", f.params[1].type, kClampAt, true});
    // The out parameter is written first, so it is defined on every path out.
    Stmt first;
    first.kind = Stmt::Kind::kAssign;
    first.exprs = {name(Ty::kFloat, "p2"), clamp_to(expr(Ty::kFloat, 2), kClampAt).e};
    f.body.push_back(first);
    declare({"p2", Ty::kFloat, kClampAt, true});
    in_main_ = false;
    fn_result_ = f.result;
    budget_ = 6;
    std::vector<Stmt> body = block(1);
    f.body.insert(f.body.end(), body.begin(), body.end());
    // Whatever the body did to them, out and inout values leave within kClampAt.
    for (const char* p : {"p1", "p2"}) {
      const Ty t = std::string(p) == "p1" ? f.params[1].type : Ty::kFloat;
      Stmt c;
      c.kind = Stmt::Kind::kAssign;
      c.exprs = {name(t, p), call(t, "clamp", {name(t, p), flit(-kClampAt), flit(kClampAt)})};
      f.body.push_back(c);
    }
    Stmt ret;
    ret.kind = Stmt::Kind::kReturn;
    ret.exprs = {clamp_to(expr(f.result, 2), kClampAt).e};
    f.body.push_back(ret);
    p_.functions.push_back(std::move(f));
  }

  std::mt19937_64 rng_;
  GeneratorOptions o_;
  ShaderProgram p_;
  std::vector<std::vector<Var>> scopes_;
  int budget_ = 0, counter_ = 0, loops_ = 0, depth_left_ = 0;
  bool in_main_ = true, discarded_ = false;
  Ty fn_result_ = Ty::kFloat;
};

}  // namespace

ShaderProgram generate_shader(uint64_t seed, const GeneratorOptions& opts) { return Generator(seed, opts).run(); }

}  // namespace fragcheck::fuzz_diff
