// `switch` in the positions the grammar allows (GLSL ES 3.00 §6.2), with selectors that differ
// between the lanes of a quad: no matching case without a default, empty cases, fall-through
// into and out of cases holding loops, break, continue, return and discard inside cases,
// switches in loops and loops in switches, uint selectors. Each shader runs on the interpreter
// and the cpp engine, and every pixel is held to the same code written as C++ (whose switch
// has GLSL's semantics for these forms), pixel by pixel.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>

#include <unistd.h>

#include "codegen/cpp_engine.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

using Colour = std::array<float, 4>;
/// The expected colour of pixel (x, y), or nullopt where the shader discards.
using Expected = std::function<std::optional<Colour>(int x, int y)>;

const codegen::CppKernelProvider& provider() {
  static const codegen::CppKernelProvider p(codegen::HostCompilerOptions{
      "", (std::filesystem::temp_directory_path() / ("fragcheck-codegen-test-" + std::to_string(getuid()))).string(), 120});
  return p;
}

constexpr int kWidth = 16, kHeight = 8;

void expect_switch(const std::string& body, const Expected& expected, const std::string& functions = "") {
  const std::string fs = "#version 300 es\nprecision highp float;\nprecision highp int;\nout vec4 o;\n" + functions +
                         "void main() {\n  int x = int(gl_FragCoord.x), y = int(gl_FragCoord.y);\n  o = vec4(0.0);\n" +
                         body + "\n}\n";
  for (bool cpp : {false, true}) {
    SCOPED_TRACE(cpp ? "cpp engine" : "interpreter");
    testing::DrawSpec spec;
    spec.width = kWidth;
    spec.height = kHeight;
    spec.clear = {-1, -1, -1, -1};
    if (cpp) spec.state.kernels = &provider();
    testing::RenderOutput out = testing::render(fs, spec, testing::kPassthroughVS300);
    ASSERT_TRUE(out.ok) << out.log;
    int wrong = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Colour got = testing::pixel(out, x, y);
        const Colour want = expected(x, y).value_or(Colour{-1, -1, -1, -1});
        for (int c = 0; c < 4; ++c)
          if (std::fabs(got[size_t(c)] - want[size_t(c)]) > 1e-6f && wrong++ < 6)
            ADD_FAILURE() << "pixel (" << x << ", " << y << ") channel " << c << ": got " << got[size_t(c)]
                          << ", expected " << want[size_t(c)];
      }
    EXPECT_EQ(wrong, 0);
  }
}

TEST(SwitchStatements, NoMatchingCaseAndNoDefaultGoesOnAfterTheSwitch) {
  expect_switch(R"(
  o = vec4(0.1);
  switch (x % 4) {
    case 5: o.x = 1.0; break;
    case 1: o.y = 0.5;
  }
  o.w = 1.0;)",
                [](int x, int) -> std::optional<Colour> {
                  Colour o{0.1f, 0.1f, 0.1f, 0.1f};
                  switch (x % 4) {
                    case 5: o[0] = 1.0f; break;
                    case 1: o[1] = 0.5f;
                  }
                  o[3] = 1.0f;
                  return o;
                });
}

TEST(SwitchStatements, ADiscardInACaseNotTakenDiscardsNothing) {
  // The issue's example: the selector matches no case, a discard sits in one.
  expect_switch(R"(
  o = vec4(0.0, 0.0, 1.0, 1.0);
  switch (x % 3) {
    case 7: discard;
    case 1: o.x = 0.25; break;
  }
  o.y = 1.0;)",
                [](int x, int) -> std::optional<Colour> {
                  Colour o{0, 0, 1, 1};
                  if (x % 3 == 1) o[0] = 0.25f;
                  o[1] = 1.0f;
                  return o;
                });
}

TEST(SwitchStatements, ADiscardInATakenCaseDiscardsOnlyItsLanes) {
  expect_switch(R"(
  switch (x % 5) {
    case 2: discard;
    default: o.x = 0.3;
  }
  o.w = 1.0;)",
                [](int x, int) -> std::optional<Colour> {
                  if (x % 5 == 2) return std::nullopt;
                  return Colour{0.3f, 0, 0, 1};
                });
}

TEST(SwitchStatements, FallThroughIntoAndOutOfACaseHoldingALoop) {
  expect_switch(R"(
  switch (x % 4) {
    case 0: o.x += 0.1;
    case 1:
      for (int i = 0; i < y; ++i) {
        o.y += 0.05;
        if (i == 2) break;  // the loop's, not the switch's
      }
    case 2: o.z = 0.5; break;
    default: o.w = 0.25;
  })",
                [](int x, int y) -> std::optional<Colour> {
                  Colour o{0, 0, 0, 0};
                  switch (x % 4) {
                    case 0: o[0] += 0.1f; [[fallthrough]];
                    case 1:
                      for (int i = 0; i < y; ++i) {
                        o[1] += 0.05f;
                        if (i == 2) break;
                      }
                      [[fallthrough]];
                    case 2: o[2] = 0.5f; break;
                    default: o[3] = 0.25f;
                  }
                  return o;
                });
}

TEST(SwitchStatements, ContinueInsideASwitchContinuesTheLoop) {
  expect_switch(R"(
  for (int i = 0; i < 6; ++i) {
    switch ((x + i) % 3) {
      case 0: continue;
      case 1: o.x += 0.1; break;
      default: o.y += 0.1;
    }
    o.z += 0.05;
  })",
                [](int x, int) -> std::optional<Colour> {
                  Colour o{0, 0, 0, 0};
                  for (int i = 0; i < 6; ++i) {
                    switch ((x + i) % 3) {
                      case 0: continue;
                      case 1: o[0] += 0.1f; break;
                      default: o[1] += 0.1f;
                    }
                    o[2] += 0.05f;
                  }
                  return o;
                });
}

TEST(SwitchStatements, ReturnInsideACaseLeavesTheFunction) {
  expect_switch(R"(
  o.x = pick(x % 4);
  o.y = pick(y % 4) + 1.0;)",
                [](int x, int y) -> std::optional<Colour> {
                  auto pick = [](int k) {
                    switch (k) {
                      case 0: return 0.25f;
                      case 1: break;
                      case 2: return 0.75f;
                    }
                    return 0.5f;
                  };
                  return Colour{pick(x % 4), pick(y % 4) + 1.0f, 0, 0};
                },
                R"(float pick(int k) {
  switch (k) {
    case 0: return 0.25;
    case 1: break;
    case 2: return 0.75;
  }
  return 0.5;
}
)");
}

TEST(SwitchStatements, SwitchesInLoopsInSwitches) {
  expect_switch(R"(
  switch (y % 2) {
    case 0:
      for (int i = 0; i < 3; ++i) {
        switch (i + x % 2) {
          case 1: o.x += 0.1; break;
          case 3: o.y += 0.2;
        }
      }
      break;
    case 1: o.z = 0.6;
  })",
                [](int x, int y) -> std::optional<Colour> {
                  Colour o{0, 0, 0, 0};
                  switch (y % 2) {
                    case 0:
                      for (int i = 0; i < 3; ++i) {
                        switch (i + x % 2) {
                          case 1: o[0] += 0.1f; break;
                          case 3: o[1] += 0.2f;
                        }
                      }
                      break;
                    case 1: o[2] = 0.6f;
                  }
                  return o;
                });
}

TEST(SwitchStatements, EmptyCasesAndADefaultInTheMiddle) {
  expect_switch(R"(
  switch (x % 7) {
    case 0:
    case 1: o.x = 0.2; break;
    default: o.y = 0.4;
    case 4: o.z = 0.6; break;
    case 5: break;
  })",
                [](int x, int) -> std::optional<Colour> {
                  Colour o{0, 0, 0, 0};
                  switch (x % 7) {
                    case 0:
                    case 1: o[0] = 0.2f; break;
                    default: o[1] = 0.4f; [[fallthrough]];
                    case 4: o[2] = 0.6f; break;
                    case 5: break;
                  }
                  return o;
                });
}

TEST(SwitchStatements, UintSelectorsAndABreakOutOfALoopInACase) {
  expect_switch(R"(
  switch (uint(x) % 3u) {
    case 0u:
      for (;;) {
        o.x += 0.1;
        if (o.x > 0.25) break;
      }
      o.y = 0.5;
      break;
    case 2u: o.z = 0.5;
  })",
                [](int x, int) -> std::optional<Colour> {
                  Colour o{0, 0, 0, 0};
                  switch (unsigned(x) % 3u) {
                    case 0u:
                      for (;;) {
                        o[0] += 0.1f;
                        if (o[0] > 0.25f) break;
                      }
                      o[1] = 0.5f;
                      break;
                    case 2u: o[2] = 0.5f;
                  }
                  return o;
                });
}

}  // namespace
}  // namespace fragcheck
