// Walking the statement tree (module.h), written once: an exhaustive dispatch on a statement's
// kind, and the traversals that the passes, the validator, the slot allocator, the executor and
// both emitters share, in the manner of Halide's IRVisitor/IRMutator and Tint's Switch. The
// recursion into then/else, body/continuing, every case and scope bodies lives here, so each
// walker states only what it does per node. Every dispatch must take every kind of statement
// at compile time: a kind added to Stmt fails to compile here and in every walker that
// dispatches, until each says what the kind means to it, instead of being skipped silently.
// Nothing allocates; the traversals recurse over the blocks in place.
//
// std::get_if stays the way to ask whether one statement is one particular kind ("is it an
// instruction?", "is the last one a return?"); whatever acts per kind or descends goes
// through visit() or one of the traversals.
#pragma once

#include <type_traits>
#include <utility>
#include <variant>

#include "ir/module.h"

namespace fragcheck::ir {

/// An overload set of lambdas: visit(s, Overloaded{[](const Inst&) {...}, ...}).
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

/// Where a statement sits: what encloses it, as walk() counts on the way down.
struct Nesting {
  int ifs = 0, loops = 0, switches = 0, scopes = 0;  // enclosing statements of each kind
  // Enclosing loops and switches inside the innermost function scope: the targets break and
  // continue may reach, since a scope hides enclosing ones from the jumps inside it.
  int loops_in_scope = 0, switches_in_scope = 0;

  /// Inside an if, a loop or a switch: some lanes that reach the enclosing block may skip it.
  bool in_control_flow() const { return ifs + loops + switches > 0; }
};

namespace detail {

template <class K>
struct IgnoreOne {
  template <class... Context>
  void operator()(const K&, const Context&...) const {}
};

/// K with the constness of S (Stmt or const Stmt).
template <class S, class K>
using Like = std::conditional_t<std::is_const_v<S>, const K, K>;

/// Whether h takes node N (and, for walks, N with its Nesting).
template <class H, class N, bool kWalk>
constexpr bool kTakes = std::is_invocable_v<H&, N&> || (kWalk && std::is_invocable_v<H&, N&, const Nesting&>);

template <class S, class H, bool kWalk, class... K>
constexpr bool takes_all(std::variant<K...>*) {
  return (kTakes<H, Like<S, K>, kWalk> && ...);
}

template <class S, class H, bool kWalk = false>
constexpr bool kTakesEveryKind = takes_all<S, H, kWalk>(static_cast<decltype(Stmt::node)*>(nullptr));

}  // namespace detail

/// A handler that does nothing for each listed kind. Naming the kinds a walk leaves alone,
/// rather than a catch-all `[](const auto&) {}`, keeps a kind added later a compile error.
template <class... Kinds>
struct Ignore : detail::IgnoreOne<Kinds>... {
  using detail::IgnoreOne<Kinds>::operator()...;
};

/// Calls `h` with the statement's node (Inst, IfStmt, LoopStmt, SwitchStmt, ScopeStmt or
/// JumpStmt; const when `s` is) and returns what it returns. `h` must take every kind.
template <class S, class H>
  requires std::is_same_v<std::remove_const_t<S>, Stmt>
decltype(auto) visit(S& s, H&& h) {
  static_assert(detail::kTakesEveryKind<S, H>,
                "ir::visit needs a handler for every statement kind; name those left alone in ir::Ignore<...>");
  return std::visit(std::forward<H>(h), s.node);
}

/// Where a statement comes from.
inline SourceLoc loc_of(const Stmt& s) {
  return visit(s, [](const auto& n) { return n.loc; });
}

namespace detail {

/// f(child, nesting inside s) for each child block of s, in execution order.
template <class S, class F>
void children(S& s, const Nesting& n, F&& f) {
  visit(s, Overloaded{
               [&](Like<S, IfStmt>& x) {
                 Nesting in = n;
                 ++in.ifs;
                 f(x.then_block, in);
                 f(x.else_block, in);
               },
               [&](Like<S, LoopStmt>& x) {
                 Nesting in = n;
                 ++in.loops;
                 ++in.loops_in_scope;
                 f(x.body, in);
                 f(x.continuing, in);
               },
               [&](Like<S, SwitchStmt>& x) {
                 Nesting in = n;
                 ++in.switches;
                 ++in.switches_in_scope;
                 for (auto& c : x.cases) f(c.body, in);
               },
               [&](Like<S, ScopeStmt>& x) {
                 Nesting in = n;
                 ++in.scopes;
                 in.loops_in_scope = in.switches_in_scope = 0;
                 f(x.body, in);
               },
               Ignore<Inst, JumpStmt>{},  // no blocks inside
           });
}

/// h(node, n) when h takes the nesting, else h(node).
template <class H, class N>
void call(H& h, N& node, const Nesting& n) {
  if constexpr (std::is_invocable_v<H&, N&, const Nesting&>)
    h(node, n);
  else
    h(node);
}

template <class B, class H, class L>
void walk(B& b, H& enter, L& leave, const Nesting& n) {
  for (auto& s : b) {
    visit(s, [&](auto& node) { call(enter, node, n); });
    children(s, n, [&](auto& child, const Nesting& in) { walk(child, enter, leave, in); });
    visit(s, [&](auto& node) { call(leave, node, n); });
  }
}

}  // namespace detail

/// Calls f(block) for each child block of `s` in execution order: then and else; body and
/// continuing; each case body; a scope's body. None for instructions and jumps.
template <class S, class F>
  requires std::is_same_v<std::remove_const_t<S>, Stmt>
void for_each_child_block(S& s, F&& f) {
  detail::children(s, Nesting{}, [&](auto& child, const Nesting&) { f(child); });
}

/// Every statement of `b` and of the blocks nested in it, once each, in program order: a
/// statement, then its child blocks in execution order. `enter` gets each node before its
/// children and `leave` after them, as visit() would pass it, with the statement's Nesting
/// as a second argument when the handler takes one. `b` is const or not, and so are the nodes.
template <class B, class H, class L = Ignore<Inst, IfStmt, LoopStmt, SwitchStmt, ScopeStmt, JumpStmt>>
  requires std::is_same_v<std::remove_const_t<B>, Block>
void walk(B& b, H&& enter, L&& leave = {}) {
  using S = std::conditional_t<std::is_const_v<B>, const Stmt, Stmt>;
  static_assert(detail::kTakesEveryKind<S, H, true> && detail::kTakesEveryKind<S, L, true>,
                "ir::walk needs a handler for every statement kind; name those left alone in ir::Ignore<...>");
  detail::walk(b, enter, leave, Nesting{});
}

/// f(inst) for every instruction of `b` and its nested blocks, once each, in program order
/// (the order the interpreter meets them in straight-line code).
template <class B, class F>
  requires std::is_same_v<std::remove_const_t<B>, Block>
void for_each_inst(B& b, F&& f) {
  using S = std::conditional_t<std::is_const_v<B>, const Stmt, Stmt>;
  walk(b, Overloaded{[&](detail::Like<S, Inst>& i) { f(i); },
                     Ignore<IfStmt, LoopStmt, SwitchStmt, ScopeStmt, JumpStmt>{}});
}

/// f(block) for `b` and every block nested in it, once each, innermost first: the blocks
/// inside a block's statements are done before the block itself, so `f` may drop or replace
/// the block's statements, deciding on children it has already rewritten.
template <class B, class F>
  requires std::is_same_v<std::remove_const_t<B>, Block>
void for_each_block(B& b, F&& f) {
  for (auto& s : b) for_each_child_block(s, [&](B& child) { for_each_block(child, f); });
  f(b);
}

/// Rebuilds `b` statement by statement for a lowering pass that inserts code: inst(i, out)
/// appends what replaces instruction i (usually i itself among new instructions), and
/// read(r, loc, out) is called for the register an if or a switch tests, before the
/// statement is kept, so a pass can check or replace it. Other statements are kept as they are
/// (their blocks are for_each_block's to visit).
template <class I, class R>
void rewrite_statements(Block& b, I&& inst, R&& read) {
  Block out;
  out.reserve(b.size());
  for (Stmt& s : b) {
    visit(s, Overloaded{[&](Inst& i) { inst(i, out); },
                        [&](IfStmt& f) {
                          read(f.cond, f.loc, out);
                          out.push_back(std::move(s));
                        },
                        [&](SwitchStmt& sw) {
                          read(sw.selector, sw.loc, out);
                          out.push_back(std::move(s));
                        },
                        [&](LoopStmt&) { out.push_back(std::move(s)); },
                        [&](ScopeStmt&) { out.push_back(std::move(s)); },
                        [&](JumpStmt&) { out.push_back(std::move(s)); }});
  }
  b = std::move(out);
}

}  // namespace fragcheck::ir
