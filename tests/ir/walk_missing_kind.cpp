// Must NOT compile: each FRAGCHECK_WALK_CASE leaves one statement kind without a handler, which
// ir/walk.h turns into a compile error (tests/CMakeLists.txt runs the compiler on it and
// expects walk.h's static_assert message). A build of the project never compiles this file.
#include "ir/walk.h"

namespace fragcheck::ir {

void missing_kind(Block& b) {
#if FRAGCHECK_WALK_CASE == 1  // visit() without JumpStmt
  visit(b.front(), Overloaded{[](Inst&) {}, Ignore<IfStmt, LoopStmt, SwitchStmt, ScopeStmt>{}});
#elif FRAGCHECK_WALK_CASE == 2  // walk() without ScopeStmt
  walk(b, Overloaded{[](const Inst&) {}, [](const IfStmt&, const Nesting&) {},
                     Ignore<LoopStmt, SwitchStmt, JumpStmt>{}});
#elif FRAGCHECK_WALK_CASE == 3  // a walk's leave handlers without LoopStmt
  walk(b, Ignore<Inst, IfStmt, LoopStmt, SwitchStmt, ScopeStmt, JumpStmt>{},
       Ignore<Inst, IfStmt, SwitchStmt, ScopeStmt, JumpStmt>{});
#else  // the control: every kind handled, so this compiles
  visit(b.front(), Overloaded{[](Inst&) {}, Ignore<IfStmt, LoopStmt, SwitchStmt, ScopeStmt, JumpStmt>{}});
  walk(b, Overloaded{[](const Inst&) {}, Ignore<IfStmt, LoopStmt, SwitchStmt, ScopeStmt, JumpStmt>{}});
#endif
}

}  // namespace fragcheck::ir
