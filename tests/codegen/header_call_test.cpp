// Calling emitted functions as a developer would: glm values in, glm values out, out/inout
// parameters as references, structs and arrays as C++ types, uniforms as a struct, and a
// budget exception from an endless loop.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <type_traits>

#include "codegen_generated/control.hpp"
#include "codegen_generated/data.hpp"
#include "codegen_generated/float_ops.hpp"
#include "codegen_generated/int_ops.hpp"

namespace fragcheck {
namespace {

TEST(HeaderCall, SignaturesUseGlmAndStdTypes) {
  static_assert(std::is_same_v<decltype(gen_float_ops::geometry(glm::vec3(), glm::vec3())), glm::vec3>);
  static_assert(std::is_same_v<decltype(gen_float_ops::classify(glm::vec4(), glm::vec4())), glm::bvec4>);
  static_assert(std::is_same_v<decltype(gen_int_ops::uarith(glm::uvec3(), glm::uvec3())), glm::uvec3>);
  static_assert(std::is_same_v<decltype(gen_data::outer(glm::vec3(), glm::vec2())), glm::mat2x3>);
  static_assert(std::is_same_v<decltype(gen_data::make_light(glm::vec3(), 0.0f)), gen_data::Light>);
  static_assert(std::is_same_v<decltype(gen_data::Scene::lights), std::array<gen_data::Light, 2>>);
  SUCCEED();
}

TEST(HeaderCall, ScalarsAndIntegerEdgeCases) {
  EXPECT_EQ(gen_int_ops::sdiv(7, 2), 3);
  EXPECT_EQ(gen_int_ops::sdiv(7, 0), -1);  // docs/semantics.md: x / 0 = -1 for x >= 0
  EXPECT_EQ(gen_int_ops::sdiv(INT32_MIN, -1), INT32_MIN);
  EXPECT_EQ(gen_int_ops::smod(-7, 0), 0);
  EXPECT_EQ(gen_int_ops::udiv(9u, 0u), 0xffffffffu);
  EXPECT_EQ(gen_int_ops::umod(9u, 0u), 9u);
  // (a << n) ^ (a >> n) ^ (a << (n & 31)) ^ (a >> 33): the first and third cancel, a >> 33 = a >> 1
  EXPECT_EQ(gen_int_ops::shifts(16, 36), (16 >> 4) ^ (16 >> 1));
  EXPECT_EQ(gen_int_ops::conversions(glm::vec2(-3.7f, 1e10f)), glm::ivec2(-3 + 0, 2147483647 + int32_t(0xffffffffu)));
  EXPECT_FLOAT_EQ(gen_control::branchy(3.0f), 6.0f);
  EXPECT_FLOAT_EQ(gen_control::branchy(0.0f), 43.0f);
}

TEST(HeaderCall, ControlFlow) {
  // i in [0, 5) without i % 3 == 1: 0 + 4 + 9 = 13 (i = 0, 2, 3)
  EXPECT_EQ(gen_control::loop_sum(4), 0 + 4 + 9);
  EXPECT_EQ(gen_control::while_loop(6), 8);  // 6 3 10 5 16 8 4 2 1
  EXPECT_EQ(gen_control::switcher(0), 11);   // falls through into case 1
  EXPECT_EQ(gen_control::switcher(3), 30);
  EXPECT_EQ(gen_control::switcher(9), 4);    // default, then falls into case 5
  EXPECT_EQ(gen_control::switcher(5), 5);
}

TEST(HeaderCall, OutAndInoutParameters) {
  float s = -1, d = -1;
  gen_control::split(glm::vec2(3, 1), s, d);
  EXPECT_EQ(s, 4.0f);
  EXPECT_EQ(d, 2.0f);
  float total = 1.0f;
  EXPECT_EQ(gen_control::accumulate(total, 2.0f), 1.5f);
  EXPECT_EQ(total, 3.0f);
  glm::vec2 r(9);
  int32_t counter = 5;
  gen_control::only_out(2.0f, r, counter);
  EXPECT_EQ(r, glm::vec2(2, -2));
  EXPECT_EQ(counter, 11);
  std::array<float, 4> a{};
  gen_data::write_array(2, 9.0f, a);
  EXPECT_EQ(a, (std::array<float, 4>{0, 1, 9, 3}));
  gen_data::write_array(7, 9.0f, a);  // out of range: the write is dropped (docs/semantics.md)
  EXPECT_EQ(a, (std::array<float, 4>{0, 1, 2, 3}));
}

TEST(HeaderCall, StructsArraysMatricesAndUniforms) {
  gen_data::Light l{glm::vec3(1, 2, 3), 2.0f, 3};
  EXPECT_EQ(gen_data::shade(l, glm::vec3(1, 1, 1)), glm::vec3(0, 6, 12));
  gen_data::Light made = gen_data::make_light(glm::vec3(1, 2, 3), 2.0f);
  EXPECT_EQ(made.position, glm::vec3(2, 4, 6));
  EXPECT_EQ(made.kind, 2);
  gen_data::Scene scene{{l, made}, true};
  EXPECT_EQ(gen_data::scene_sum(scene, 0), 2.0f + 4.0f);
  EXPECT_EQ(gen_data::pick({1, 2, 3, 4}, 3), 4.0f + 1.0f);
  EXPECT_EQ(gen_data::pick({1, 2, 3, 4}, 9), 0.0f + 3.0f);  // out-of-range reads give 0
  gen_data::Uniforms u;
  u.u_weights = {1, 2, 3, 4};
  u.u_light.intensity = 0.5f;
  EXPECT_EQ(gen_data::weights(2, u), 6.5f);
  glm::mat2x3 o = gen_data::outer(glm::vec3(1, 2, 3), glm::vec2(4, 5));
  EXPECT_EQ(o, glm::outerProduct(glm::vec3(1, 2, 3), glm::vec2(4, 5)));
  EXPECT_EQ(gen_data::const_table(4), 5.5f);
  EXPECT_EQ(gen_data::scaled(2.0f), 2.0f * 3.0f + 1.0f);
  EXPECT_EQ(gen_data::scaled(2.0f), 2.0f * 3.0f + 1.0f) << "globals restart from their initializers";
}

TEST(HeaderCall, DerivativesAreZero) {
  EXPECT_EQ(gen_float_ops::derivative(3.0f), 3.0f);
}

TEST(HeaderCall, EndlessLoopThrowsTheBudgetError) {
  EXPECT_EQ(gen_control::endless(-1), 0);
  try {
    gen_control::endless(0);
    ADD_FAILURE() << "no throw";
  } catch (const fragcheck_glsl::BudgetExceeded& e) {
    EXPECT_NE(std::string(e.what()).find("control.frag:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("iterations (endless loop?)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fragcheck
