// reference/ must include nothing of fragcheck's own but reference/ itself (DESIGN.md: an
// oracle that shares code with what it checks checks nothing). The build already gives it no
// other include path; this also catches a relative include that would get around that.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace fragcheck {
namespace {

TEST(ReferenceIndependence, IncludesNothingOfTheCheckedCode) {
  namespace fs = std::filesystem;
  // A quoted include of anything but reference/ (a project folder, or "../" around the layering).
  const std::regex include(R"re(#\s*include\s*"(?!reference/)[^"]*/)re");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(FRAGCHECK_SOURCE_DIR) + "/reference")) {
    std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    ++files;
    std::ifstream in(e.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      EXPECT_FALSE(std::regex_search(line, include)) << e.path().string() << ":" << n << ": " << line;
  }
  EXPECT_GT(files, 5);
}

}  // namespace
}  // namespace fragcheck
