// The build gives each library only the include paths of what it links
// (cmake/fragcheck_layers.cmake), but a quoted include is also searched next to the including
// file, so "../frontend/frontend.h" would get around it. No source file may include with "..".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace fragcheck {
namespace {

TEST(Layering, NoIncludeClimbsOutOfItsFolder) {
  namespace fs = std::filesystem;
  const std::regex climbing(R"re(#\s*include\s*"[^"]*\.\./)re");
  int files = 0;
  for (const char* folder : {"base", "ir", "texture", "frontend", "interp", "codegen", "reference", "mesh", "scene",
                             "compare", "engines", "conformance", "cli", "bench", "tests", "examples"}) {
    fs::path root = fs::path(FRAGCHECK_SOURCE_DIR) / folder;
    ASSERT_TRUE(fs::is_directory(root)) << root;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".h" && ext != ".cpp" && ext != ".hpp") continue;
      ++files;
      std::ifstream in(e.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
        EXPECT_FALSE(std::regex_search(line, climbing)) << e.path().string() << ":" << n << ": " << line;
    }
  }
  EXPECT_GT(files, 100);
}

}  // namespace
}  // namespace fragcheck
