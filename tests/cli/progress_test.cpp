// The progress line: redrawn in place on a terminal and erased at the end; plain lines, rate
// limited, elsewhere; nothing for short runs.
#include "cli/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <algorithm>
#include <string>

namespace fragcheck::cli {
namespace {

std::string read_all(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += char(c);
  return s;
}

TEST(Progress, RedrawsOneTerminalLineAndErasesItWhenDone) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("files", 3, 2, f, true);
    p.step("a.test");
    EXPECT_EQ(read_all(f), "\r[1/3]  33%  a.test\x1b[K");
    std::fseek(f, 0, SEEK_END);
    p.step("b.test");  // drawn only when 100 ms have passed since the last redraw
    p.step("c.test");  // the last one: the line is erased
  }
  const std::string out = read_all(f);
  EXPECT_EQ(out.rfind("\r[1/3]  33%  a.test\x1b[K", 0), 0u) << out;
  EXPECT_TRUE(out.ends_with("\r\x1b[K")) << out;
  EXPECT_EQ(out.find('\n'), std::string::npos);
  std::fclose(f);
}

TEST(Progress, PrintsPlainLinesWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("files", 4, 2, f, false, 0);  // every step past the interval
    p.step("a");
    p.step("b");
  }
  const std::string out = read_all(f);
  EXPECT_EQ(out.rfind("progress: 1/4 files (25%), ", 0), 0u) << out;
  EXPECT_NE(out.find("progress: 2/4 files (50%), "), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2);
  std::fclose(f);
}

TEST(Progress, PrintsNothingElsewhereForARunShorterThanTenSeconds) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("files", 4, 2, f, false);
    p.step("a");
    p.step("b");
  }
  EXPECT_EQ(read_all(f), "");
  std::fclose(f);
}

TEST(Progress, StaysSilentForShortRuns) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("files", 3, 10, f, true);
    p.step("a");
    p.step("b");
  }
  EXPECT_EQ(read_all(f), "");
  std::fclose(f);
}

TEST(Progress, ShortensLongNamesToTheirTail) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Progress p("files", 2, 2, f, true);
  p.step(std::string(80, 'x') + "/end.test");
  const std::string out = read_all(f);
  EXPECT_NE(out.find("..." + std::string(38, 'x') + "/end.test"), std::string::npos) << out;
  p.clear();
  std::fclose(f);
}

}  // namespace
}  // namespace fragcheck::cli
