// ir/walk.h on a module built by hand in which every kind of statement sits in every child
// block of every other (then/else, body/continuing, each case, scope bodies), two levels deep.
// Every statement carries its pre-order position as its line, and every instruction its
// position among the instructions in `imm`, so a traversal that skips a kind, a child block or
// a case, or visits one twice or out of order, fails here.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "ir/builder.h"
#include "ir/print.h"
#include "ir/validate.h"
#include "ir/walk.h"

namespace fragcheck::ir {
namespace {

constexpr Precision kP = Precision::kHigh;

bool same(const Nesting& a, const Nesting& b) {
  return a.ifs == b.ifs && a.loops == b.loops && a.switches == b.switches && a.scopes == b.scopes &&
         a.loops_in_scope == b.loops_in_scope && a.switches_in_scope == b.switches_in_scope;
}

/// Builds the tree and records what a correct walk must see.
struct Tree {
  Module m;
  Builder b{m};
  Reg out = kNoReg, cond = kNoReg, sel = kNoReg;
  uint32_t next_line = 1;
  int32_t next_inst = 0;
  std::vector<uint32_t> post_order;        // statement lines, children before their statement
  std::map<uint32_t, Nesting> nesting_of;  // per statement line
  size_t blocks = 1;                       // the body

  explicit Tree(int depth) {
    m.stage = Stage::kFragment;
    out = b.new_variable("out", Type::scalar_of(ScalarType::kFloat), kP, RegClass::kOutput);
    cond = b.new_variable("c", Type::scalar_of(ScalarType::kBool), kP, RegClass::kUniform);
    sel = b.new_variable("s", Type::scalar_of(ScalarType::kInt), kP, RegClass::kUniform);
    fill(m.body, depth, Nesting{});
  }

  SourceLoc take_loc(const Nesting& n) {
    SourceLoc l;
    l.line = next_line++;
    nesting_of[l.line] = n;
    return l;
  }

  void inst(Block& into, const Nesting& n) {
    Inst i;
    i.op = Op::kMov;
    i.dst = out;
    i.src[0] = b.const_float(float(next_inst));
    i.imm = next_inst++;
    i.loc = take_loc(n);
    into.push_back(Stmt{i});
    post_order.push_back(i.loc.line);
  }

  void jump(Block& into, const Nesting& n) {
    JumpStmt j{JumpKind::kDiscard, take_loc(n)};
    into.push_back(Stmt{j});
    post_order.push_back(j.loc.line);
  }

  /// An instruction, then every kind of control statement (each holding the same again, one
  /// level less deep, in each of its blocks), then a jump and a last instruction.
  void fill(Block& into, int depth, const Nesting& n) {
    inst(into, n);
    if (depth > 0) {
      Nesting in = n;
      {
        IfStmt s;
        s.cond = cond;
        s.loc = take_loc(n);
        ++in.ifs;
        child(s.then_block, depth, in);
        child(s.else_block, depth, in);
        --in.ifs;
        close(into, std::move(s));
      }
      {
        LoopStmt s;
        s.loc = take_loc(n);
        ++in.loops, ++in.loops_in_scope;
        child(s.body, depth, in);
        child(s.continuing, depth, in);
        --in.loops, --in.loops_in_scope;
        close(into, std::move(s));
      }
      {
        SwitchStmt s;
        s.selector = sel;
        s.loc = take_loc(n);
        s.cases.resize(3);
        s.cases[0].values = {1};
        s.cases[1].values = {2, 3};
        s.cases[2].is_default = true;
        ++in.switches, ++in.switches_in_scope;
        for (SwitchCase& c : s.cases) child(c.body, depth, in);
        --in.switches, --in.switches_in_scope;
        close(into, std::move(s));
      }
      {
        ScopeStmt s;
        s.function = "f";
        s.loc = take_loc(n);
        Nesting scope = in;
        ++scope.scopes;
        scope.loops_in_scope = scope.switches_in_scope = 0;
        child(s.body, depth, scope);
        close(into, std::move(s));
      }
    }
    jump(into, n);
    inst(into, n);
  }

  void child(Block& into, int depth, const Nesting& n) {
    ++blocks;
    fill(into, depth - 1, n);
  }

  template <class T>
  void close(Block& into, T s) {
    post_order.push_back(s.loc.line);
    into.push_back(Stmt{std::move(s)});
  }
};

std::vector<int32_t> inst_order(const Block& b) {
  std::vector<int32_t> seen;
  for_each_inst(b, [&](const Inst& i) { seen.push_back(i.imm); });
  return seen;
}

std::vector<int32_t> iota(int32_t n) {
  std::vector<int32_t> v;
  for (int32_t k = 0; k < n; ++k) v.push_back(k);
  return v;
}

TEST(Walk, TheTreeHoldsEveryKindInEveryBlockAndIsValid) {
  Tree t(2);
  EXPECT_TRUE(validate(t.m).empty()) << print_module(t.m);
  // Each block at depth > 0 holds one control statement of each kind: 8 child blocks between
  // them (2 + 2 + 3 cases + 1), so 1 + 8 + 64 blocks, each with two instructions.
  EXPECT_EQ(t.blocks, 1u + 8u + 64u);
  EXPECT_EQ(t.next_inst, 2 * (1 + 8 + 64));
}

TEST(Walk, ForEachInstVisitsEveryInstructionOnceInProgramOrder) {
  Tree t(2);
  EXPECT_EQ(inst_order(t.m.body), iota(t.next_inst));
}

TEST(Walk, ForEachInstMutationSticks) {
  Tree t(2);
  for_each_inst(t.m.body, [](Inst& i) { i.imm = 2 * i.imm + 1; });
  std::vector<int32_t> want;
  for (int32_t k : iota(t.next_inst)) want.push_back(2 * k + 1);
  EXPECT_EQ(inst_order(t.m.body), want);
}

TEST(Walk, WalkEntersEveryStatementPreOrderAndLeavesItAfterItsChildren) {
  Tree t(2);
  std::vector<uint32_t> entered, left;
  std::map<std::string, int> kinds;
  walk(
      static_cast<const Block&>(t.m.body),
      Overloaded{
          [&](const Inst& i) { entered.push_back(i.loc.line), ++kinds["inst"]; },
          [&](const IfStmt& s) { entered.push_back(s.loc.line), ++kinds["if"]; },
          [&](const LoopStmt& s) { entered.push_back(s.loc.line), ++kinds["loop"]; },
          [&](const SwitchStmt& s) { entered.push_back(s.loc.line), ++kinds["switch"]; },
          [&](const ScopeStmt& s) { entered.push_back(s.loc.line), ++kinds["scope"]; },
          [&](const JumpStmt& s) { entered.push_back(s.loc.line), ++kinds["jump"]; },
      },
      [&](const auto& node) { left.push_back(node.loc.line); });
  std::vector<uint32_t> pre;
  for (uint32_t l = 1; l < t.next_line; ++l) pre.push_back(l);
  EXPECT_EQ(entered, pre);
  EXPECT_EQ(left, t.post_order);
  // 1 + 8 blocks hold control statements, one of each kind; every block one jump.
  EXPECT_EQ(kinds["if"], 9);
  EXPECT_EQ(kinds["loop"], 9);
  EXPECT_EQ(kinds["switch"], 9);
  EXPECT_EQ(kinds["scope"], 9);
  EXPECT_EQ(kinds["jump"], 73);
  EXPECT_EQ(kinds["inst"], t.next_inst);
}

TEST(Walk, WalkPassesEachStatementItsNesting) {
  Tree t(2);
  int checked = 0;
  walk(t.m.body, [&](const auto& node, const Nesting& n) {
    ++checked;
    EXPECT_TRUE(same(n, t.nesting_of.at(node.loc.line))) << "statement at line " << node.loc.line;
  });
  EXPECT_EQ(checked, int(t.next_line - 1));
}

TEST(Walk, MutableWalkReachesEveryNodeKind) {
  Tree t(2);
  Reg other_cond = t.b.new_reg(ScalarType::kBool, kP, RegClass::kUniform);
  Reg other_sel = t.b.new_reg(ScalarType::kInt, kP, RegClass::kUniform);
  walk(t.m.body, Overloaded{
                     [](Inst& i) { i.imm2 = 7; },
                     [&](IfStmt& s) { s.cond = other_cond; },
                     [](LoopStmt& s) { s.loc.column = 1; },
                     [&](SwitchStmt& s) { s.selector = other_sel; },
                     [](ScopeStmt& s) { s.function = "g"; },
                     [](JumpStmt& s) { s.kind = JumpKind::kReturn; },
                 });
  int insts = 0, ifs = 0, loops = 0, switches = 0, scopes = 0, jumps = 0;
  walk(static_cast<const Block&>(t.m.body),
       Overloaded{
           [&](const Inst& i) { insts += i.imm2 == 7; },
           [&](const IfStmt& s) { ifs += s.cond == other_cond; },
           [&](const LoopStmt& s) { loops += s.loc.column == 1; },
           [&](const SwitchStmt& s) { switches += s.selector == other_sel; },
           [&](const ScopeStmt& s) { scopes += s.function == "g"; },
           [&](const JumpStmt& s) { jumps += s.kind == JumpKind::kReturn; },
       });
  EXPECT_EQ(insts, t.next_inst);
  EXPECT_EQ(ifs, 9);
  EXPECT_EQ(loops, 9);
  EXPECT_EQ(switches, 9);
  EXPECT_EQ(scopes, 9);
  EXPECT_EQ(jumps, 73);
}

TEST(Walk, ChildBlocksAreThenElseBodyContinuingEachCaseAndTheScopeBody) {
  Tree t(1);
  std::map<std::string, std::vector<const Block*>> got, want;
  for (const Stmt& s : t.m.body) {
    std::string kind = visit(s, Overloaded{
                                    [](const Inst&) { return "inst"; },
                                    [](const IfStmt&) { return "if"; },
                                    [](const LoopStmt&) { return "loop"; },
                                    [](const SwitchStmt&) { return "switch"; },
                                    [](const ScopeStmt&) { return "scope"; },
                                    [](const JumpStmt&) { return "jump"; },
                                });
    for_each_child_block(s, [&](const Block& c) { got[kind].push_back(&c); });
    visit(s, Overloaded{
                 [&](const IfStmt& x) { want["if"] = {&x.then_block, &x.else_block}; },
                 [&](const LoopStmt& x) { want["loop"] = {&x.body, &x.continuing}; },
                 [&](const SwitchStmt& x) {
                   for (const SwitchCase& c : x.cases) want["switch"].push_back(&c.body);
                 },
                 [&](const ScopeStmt& x) { want["scope"] = {&x.body}; },
                 Ignore<Inst, JumpStmt>{},
             });
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(want["switch"].size(), 3u);
  EXPECT_EQ(got.count("inst") + got.count("jump"), 0u);
}

TEST(Walk, ForEachBlockVisitsEveryBlockOnceInnermostFirst) {
  Tree t(2);
  std::vector<const Block*> order;
  for_each_block(static_cast<const Block&>(t.m.body), [&](const Block& b) { order.push_back(&b); });
  EXPECT_EQ(order.size(), t.blocks);
  std::map<const Block*, size_t> at;
  for (size_t k = 0; k < order.size(); ++k) EXPECT_TRUE(at.emplace(order[k], k).second) << "a block twice";
  EXPECT_EQ(order.back(), &t.m.body);
  for (const Block* b : order)
    for (const Stmt& s : *b)
      for_each_child_block(s, [&](const Block& c) { EXPECT_LT(at.at(&c), at.at(b)); });
}

TEST(Walk, ForEachBlockMayDropStatementsOfEveryBlock) {
  Tree t(2);
  for_each_block(t.m.body, [](Block& b) {
    std::erase_if(b, [](const Stmt& s) { return std::holds_alternative<Inst>(s.node); });
  });
  EXPECT_TRUE(inst_order(t.m.body).empty()) << print_module(t.m);
  int jumps = 0;
  walk(static_cast<const Block&>(t.m.body),
       Overloaded{[&](const JumpStmt&) { ++jumps; }, Ignore<Inst, IfStmt, LoopStmt, SwitchStmt, ScopeStmt>{}});
  EXPECT_EQ(jumps, 73);
}

TEST(Walk, LocOfGivesEachKindsLocation) {
  Tree t(1);
  uint32_t line = 0;
  for (const Stmt& s : t.m.body) {
    EXPECT_GT(loc_of(s).line, line);
    line = loc_of(s).line;
  }
  EXPECT_EQ(t.m.body.size(), 7u);  // inst, if, loop, switch, scope, jump, inst
}

}  // namespace
}  // namespace fragcheck::ir
