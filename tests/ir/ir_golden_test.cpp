// IR dump goldens: every tests/ir/goldens/NAME.frag (or .vert) compiles with the default
// options (constant folding and DCE on; a `// ir-precision: P` or `// ir-ub: U` line sets the
// policy) and its `ir::print_module` dump must equal NAME.ir
// beside it, byte for byte.
//
// After an intended change to lowering, passes or the dump format, regenerate the goldens and
// review the diff:
//
//   FRAGCHECK_UPDATE_GOLDENS=1 build/tests/fragcheck_tests --gtest_filter='IrGolden*'
//   git diff tests/ir/goldens
//
// A golden must keep showing what it is there for, whatever the update wrote: the shader's
// `// ir-must-contain: TEXT` and `// ir-must-not-contain: TEXT` lines are checked against the
// dump in both modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "frontend/frontend.h"
#include "ir/print.h"

namespace fragcheck {
namespace {

namespace fs = std::filesystem;

fs::path golden_dir() { return fs::path(FRAGCHECK_SOURCE_DIR) / "tests" / "ir" / "goldens"; }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool updating() {
  const char* v = std::getenv("FRAGCHECK_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

std::vector<std::string> golden_shaders() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(golden_dir())) {
    std::string ext = e.path().extension().string();
    if (ext == ".frag" || ext == ".vert") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The values of `// <key>: value` lines.
std::vector<std::string> directives(const std::string& text, const std::string& key) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line, prefix = "// " + key + ": ";
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) out.push_back(line.substr(prefix.size()));
  return out;
}

/// First differing line of two dumps, for a readable failure.
std::string first_difference(const std::string& want, const std::string& got) {
  std::istringstream a(want), b(got);
  std::string la, lb;
  for (int n = 1;; ++n) {
    bool ha = bool(std::getline(a, la)), hb = bool(std::getline(b, lb));
    if (!ha && !hb) return "(identical)";
    if (!ha || !hb || la != lb)
      return "line " + std::to_string(n) + ":\n  golden: " + (ha ? la : "<end>") + "\n  actual: " + (hb ? lb : "<end>");
  }
}

class IrGoldenDump : public ::testing::TestWithParam<std::string> {};

TEST_P(IrGoldenDump, Matches) {
  fs::path shader = golden_dir() / GetParam();
  fs::path golden = fs::path(shader).replace_extension(".ir");
  std::string text = read_text(shader);
  ir::Stage stage = shader.extension() == ".vert" ? ir::Stage::kVertex : ir::Stage::kFragment;
  // `// ir-precision: fp16` and `// ir-ub: warn` lower a policy into the dump.
  frontend::CompileOptions options;
  for (const std::string& p : directives(text, "ir-precision")) options.precision = *ir::parse_precision_policy(p);
  for (const std::string& u : directives(text, "ir-ub")) options.ub = *ir::parse_ub_policy(u);
  frontend::StageResult r = frontend::compile_stage({text, GetParam()}, stage, options);
  ASSERT_TRUE(r.ok) << format_diagnostics(r.diagnostics);
  std::string dump = ir::print_module(r.module);

  for (const std::string& s : directives(text, "ir-must-contain"))
    EXPECT_NE(dump.find(s), std::string::npos) << GetParam() << ": dump lacks \"" << s << "\"\n" << dump;
  for (const std::string& s : directives(text, "ir-must-not-contain"))
    EXPECT_EQ(dump.find(s), std::string::npos) << GetParam() << ": dump has \"" << s << "\"\n" << dump;

  if (updating()) {
    std::ofstream out(golden, std::ios::binary);
    out << dump;
    ASSERT_TRUE(out.good()) << "cannot write " << golden;
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; run with FRAGCHECK_UPDATE_GOLDENS=1 to create it";
  std::string want = read_text(golden);
  EXPECT_EQ(want, dump) << GetParam() << " differs from " << golden.filename() << " at "
                        << first_difference(want, dump)
                        << "\n(FRAGCHECK_UPDATE_GOLDENS=1 rewrites the goldens after an intended change)";
}

INSTANTIATE_TEST_SUITE_P(IrGolden, IrGoldenDump, ::testing::ValuesIn(golden_shaders()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(IrGoldenFiles, EveryGoldenHasAShader) {
  size_t shaders = 0;
  for (const auto& e : fs::directory_iterator(golden_dir())) {
    if (e.path().extension() != ".ir") {
      ++shaders;
      continue;
    }
    fs::path base = e.path();
    bool has = fs::exists(fs::path(base).replace_extension(".frag")) || fs::exists(fs::path(base).replace_extension(".vert"));
    EXPECT_TRUE(has) << e.path().filename() << " has no shader beside it";
  }
  EXPECT_GE(shaders, 8u);
}

}  // namespace
}  // namespace fragcheck
