// The test-format list: each file goes to the first format that accepts it, a file no format
// takes is a failed case naming the known formats, and results come in the order of the files.
#include "conformance/formats.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fragcheck::conformance {
namespace {

namespace fs = std::filesystem;

std::string write(const std::string& name, const std::string& text) {
  fs::path p = fs::path(::testing::TempDir()) / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

TEST(TestFormats, EachKnowsItsFiles) {
  std::vector<std::unique_ptr<TestFormat>> formats = make_formats();
  ASSERT_EQ(formats.size(), 3u);
  EXPECT_EQ(formats[0]->name(), "deqp");
  EXPECT_EQ(formats[1]->name(), "piglit");
  EXPECT_EQ(formats[2]->name(), "texture");
  EXPECT_TRUE(formats[0]->accepts("a/b/c.test"));
  EXPECT_FALSE(formats[0]->accepts("c.shader_test"));
  EXPECT_TRUE(formats[1]->accepts("c.shader_test"));
  EXPECT_TRUE(formats[2]->accepts("x.json"));
  EXPECT_TRUE(formats[2]->has_details());
  EXPECT_FALSE(formats[0]->has_details());
}

TEST(TestFormats, AFileNoFormatTakesFailsNamingTheFormats) {
  std::vector<std::unique_ptr<TestFormat>> formats = make_formats();
  std::vector<CaseResult> r = run_test_files({"notes.txt"}, RunOptions{}, formats);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].outcome, Outcome::kFail);
  EXPECT_EQ(r[0].name, "notes.txt");
  for (const auto& f : formats) EXPECT_NE(r[0].reason.find(f->description()), std::string::npos) << r[0].reason;
}

TEST(TestFormats, ResultsComeInTheOrderOfTheFilesAndEveryFileIsReported) {
  const std::string piglit = write("order_first.shader_test",
                                   "[require]\nGLSL >= 1.10\n\n[fragment shader]\nvoid main() { gl_FragColor = "
                                   "vec4(0.0, 1.0, 0.0, 1.0); }\n\n[test]\ndraw rect -1 -1 2 2\n"
                                   "probe all rgba 0.0 1.0 0.0 1.0\n");
  const std::string deqp = write("order_second.test",
                                 "case ok\n  values { output float out0 = 1.0; }\n  both \"\"\n"
                                 "    precision mediump float;\n    ${DECLARATIONS}\n    void main() { out0 = 1.0; "
                                 "${OUTPUT} }\n  \"\"\nend\n");
  std::vector<std::unique_ptr<TestFormat>> formats = make_formats();
  std::vector<std::string> done;
  RunOptions o;
  o.file_done = [&](const std::string& f) { done.push_back(f); };
  std::vector<CaseResult> r = run_test_files({piglit, "missing.test", deqp}, o, formats);
  ASSERT_GE(r.size(), 3u);
  EXPECT_EQ(r.front().file, piglit);
  EXPECT_EQ(r.front().outcome, Outcome::kPass) << r.front().reason;
  EXPECT_EQ(r.back().file, deqp);
  EXPECT_EQ(r.back().outcome, Outcome::kPass) << r.back().reason;
  bool missing_failed = false;
  for (const CaseResult& c : r) missing_failed |= c.file == "missing.test" && c.outcome == Outcome::kFail;
  EXPECT_TRUE(missing_failed);
  EXPECT_EQ(done.size(), 3u);
}

TEST(TestFormats, ListTheCasesARunWouldReport) {
  const std::string deqp = write("list.test",
                                 "case a\n  values { output float out0 = 1.0; }\n  both \"\"\n"
                                 "    precision mediump float;\n    ${DECLARATIONS}\n    void main() { out0 = 1.0; "
                                 "${OUTPUT} }\n  \"\"\nend\n");
  std::vector<std::unique_ptr<TestFormat>> formats = make_formats();
  std::vector<std::string> names;
  std::string error;
  ASSERT_TRUE(format_for(deqp, formats)->list_cases(deqp, &names, &error)) << error;
  EXPECT_EQ(names, (std::vector<std::string>{"list.a_vertex", "list.a_fragment"}));
  std::vector<CaseResult> run = run_test_files({deqp}, RunOptions{}, formats);
  ASSERT_EQ(run.size(), names.size());
  for (size_t k = 0; k < run.size(); ++k) EXPECT_EQ(run[k].name, names[k]);

  names.clear();
  const std::string piglit = "/x/piglit/tests/spec/glsl-1.10/execution/a.shader_test";
  ASSERT_TRUE(format_for(piglit, formats)->list_cases(piglit, &names, &error));
  EXPECT_EQ(names, (std::vector<std::string>{"spec/glsl-1.10/execution/a.shader_test"}));

  names.clear();
  const std::string bad = write("list_bad.test", "case a\n  values {\n");
  EXPECT_FALSE(format_for(bad, formats)->list_cases(bad, &names, &error));
  EXPECT_NE(error.find("list_bad.test:"), std::string::npos) << error;
  EXPECT_EQ(format_for("x.txt", formats), nullptr);
}

}  // namespace
}  // namespace fragcheck::conformance

namespace fragcheck::conformance {
namespace {

// --precision reaches every format's evaluator: conformance/cases/precision squares 300 at
// mediump, right at fp32 and fp64 and infinite at fp16 and es-min (past binary16's 65504).
TEST(TestFormats, EveryFormatRunsAtTheChosenPrecision) {
  const std::string dir = std::string(FRAGCHECK_SOURCE_DIR) + "/conformance/cases/precision/";
  std::vector<std::unique_ptr<TestFormat>> formats = make_formats();
  for (ir::PrecisionPolicy p : {ir::PrecisionPolicy::kFp32, ir::PrecisionPolicy::kFp16, ir::PrecisionPolicy::kEsMin,
                                ir::PrecisionPolicy::kFp64}) {
    SCOPED_TRACE(ir::precision_policy_name(p));
    RunOptions o;
    o.precision = p;
    std::vector<CaseResult> r =
        run_test_files({dir + "mediump_range.test", dir + "mediump_square.shader_test"}, o, formats);
    ASSERT_EQ(r.size(), 3u);  // the dEQP case in both stages, the piglit file
    for (const CaseResult& c : r)
      EXPECT_EQ(c.outcome, p == ir::PrecisionPolicy::kFp32 || p == ir::PrecisionPolicy::kFp64 ? Outcome::kPass : Outcome::kFail)
          << c.name << ": " << c.reason;
  }
}

}  // namespace
}  // namespace fragcheck::conformance
