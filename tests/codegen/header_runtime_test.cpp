// runtime/glsl_scalar.h, the runtime of emitted headers: the ops the emitter writes as C++
// operators against their ir/semantics.h functions, the table the header carries, budgets.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "codegen/header/runtime/glsl_scalar.h"
#include "ir/semantics.h"

namespace fragcheck {
namespace {

namespace rt = fragcheck_glsl;
namespace sem = ir::sem;

std::vector<float> float_samples() {
  std::vector<float> v = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 1e-45f, -1e-45f, 3.4e38f, -3.4e38f,
                          std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN()};
  std::mt19937 rng(7);
  for (int k = 0; k < 20000; ++k) v.push_back(std::bit_cast<float>(uint32_t(rng())));
  return v;
}

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

// The emitter writes these ops as C++'s operators (function_emitter.cpp operator_expression),
// not as calls of their semantics.h functions: that is only right while each function is the
// operator, which this holds it to.
TEST(HeaderRuntime, OpsEmittedAsOperatorsAreTheirSemanticsFunctions) {
  std::vector<float> xs = float_samples();
  for (size_t k = 0; k < xs.size(); ++k) {
    float x = xs[k], y = xs[(k * 7 + 3) % xs.size()];
    ASSERT_EQ(bits(x + y), bits(sem::FAdd(x, y)));
    ASSERT_EQ(bits(x - y), bits(sem::FSub(x, y)));
    ASSERT_EQ(bits(x * y), bits(sem::FMul(x, y)));
    ASSERT_EQ(bits(x / y), bits(sem::FDiv(x, y)));
    ASSERT_EQ(bits(-x), bits(sem::FNeg(x)));
    ASSERT_EQ(x < y, sem::FLt(x, y));
    ASSERT_EQ(x <= y, sem::FLe(x, y));
    ASSERT_EQ(x > y, sem::FGt(x, y));
    ASSERT_EQ(x >= y, sem::FGe(x, y));
    ASSERT_EQ(x == y, sem::FEq(x, y));
    ASSERT_EQ(x != y, sem::FNe(x, y));
    int32_t i = int32_t(bits(x)), j = int32_t(bits(y));
    ASSERT_EQ(i < j, sem::SLt(i, j));
    ASSERT_EQ(i <= j, sem::SLe(i, j));
    ASSERT_EQ(i > j, sem::SGt(i, j));
    ASSERT_EQ(i >= j, sem::SGe(i, j));
    ASSERT_EQ(bits(x) < bits(y), sem::ULt(bits(x), bits(y)));
    ASSERT_EQ(bits(x) >= bits(y), sem::UGe(bits(x), bits(y)));
  }
  for (bool p : {false, true})
    for (bool q : {false, true}) {
      EXPECT_EQ(p && q, sem::BAnd(p, q));
      EXPECT_EQ(p || q, sem::BOr(p, q));
      EXPECT_EQ(!p, sem::BNot(p));
      EXPECT_EQ(p ? 1u : 2u, sem::Select(p, 1u, 2u));
    }
}

TEST(HeaderRuntime, CarriesTheSemanticsTable) {
  // The header's sem:: is ir/semantics.h itself (pasted in by embed_runtime.cmake).
  EXPECT_EQ(bits(rt::sem::FQuantHalf(0.1f)), bits(sem::FQuantHalf(0.1f)));
  EXPECT_EQ(rt::sem::SDiv(5, 0), -1);
  EXPECT_EQ(rt::bitcast<float>(0x3f800000u), 1.0f);
  std::array<int32_t, 4> a = {1, 2, 3, 4};
  EXPECT_EQ(rt::load_index(a, 1, 2, 1), 3);
  EXPECT_EQ(rt::load_index(a, 1, 2, 2), 0) << "out of the range: 0, as LoadIdx";
}

TEST(HeaderRuntime, BudgetsThrowWithThePlace) {
  uint64_t it = rt::kMaxLoopIterations - 1;
  EXPECT_NO_THROW(rt::count_iteration(it, "f.frag:3", 3));
  try {
    rt::count_iteration(it, "f.frag:3", 3);
    ADD_FAILURE() << "no throw";
  } catch (const rt::BudgetExceeded& e) {
    EXPECT_EQ(e.line, 3);
    EXPECT_NE(std::string(e.what()).find("f.frag:3: loop ran more than 1048576 iterations"), std::string::npos);
  }
  uint64_t executed = rt::kMaxInstructions;
  EXPECT_THROW(rt::charge(executed, 1, "f.frag:4", 4), rt::BudgetExceeded);
}

}  // namespace
}  // namespace fragcheck
