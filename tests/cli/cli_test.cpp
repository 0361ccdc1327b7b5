// The `fragcheck` command line, run as a child process: failures exit non-zero and print
// file:line:col diagnostics on stderr. The binary is $FRAGCHECK_BIN when set, else the one
// in this test binary's build tree (<build>/fragcheck beside <build>/tests/), else
// ${FRAGCHECK_SOURCE_DIR}/build/fragcheck; the tests skip when there is none (the test target
// does not depend on the CLI target, so build both).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fragcheck {
namespace {

namespace fs = std::filesystem;

std::string fragcheck_binary() {
  if (const char* env = std::getenv("FRAGCHECK_BIN"); env && *env) return env;
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path sibling = self.parent_path().parent_path() / "fragcheck";
    if (fs::exists(sibling, ec)) return sibling.string();
  }
  return std::string(FRAGCHECK_SOURCE_DIR) + "/build/fragcheck";
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    bin_ = fragcheck_binary();
    if (!fs::exists(bin_)) GTEST_SKIP() << "no fragcheck binary at " << bin_ << " (set FRAGCHECK_BIN)";
    dir_ = fs::path(::testing::TempDir()) /
           ("fragcheck_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }

  /// Runs fragcheck with `args` in the temp directory; fills out/err, returns the exit code.
  int run(const std::string& args) {
    std::string cmd = "cd " + quote(dir_.string()) + " && " + quote(bin_) + " " + args + " > stdout.txt 2> stderr.txt";
    int status = std::system(cmd.c_str());
    out_ = read_text(dir_ / "stdout.txt");
    err_ = read_text(dir_ / "stderr.txt");
    if (status == -1 || !WIFEXITED(status)) return -1;  // killed by a signal: a crash
    return WEXITSTATUS(status);
  }

  std::string bin_;
  fs::path dir_;
  std::string out_, err_;
};

TEST_F(Cli, IrOfABrokenShaderFailsWithFileLineColumn) {
  write("broken.frag", "precision mediump float;\nvoid main() {\n  gl_FragColor = vec4(colour);\n}\n");
  int rc = run("ir broken.frag");
  EXPECT_GT(rc, 0) << err_;
  EXPECT_TRUE(std::regex_search(err_, std::regex(R"(broken\.frag:3:23: error: 'colour' : undeclared identifier)")))
      << err_;
  EXPECT_EQ(out_, "");  // no dump for a failed compile
}

TEST_F(Cli, IrOfASyntaxErrorFails) {
  write("syntax.frag", "precision mediump float;\nvoid main() {\n  gl_FragColor = vec4(1.0) +;\n}\n");
  int rc = run("ir syntax.frag");
  EXPECT_GT(rc, 0) << err_;
  EXPECT_TRUE(std::regex_search(err_, std::regex(R"(syntax\.frag:3: error: syntax error)"))) << err_;
}

TEST_F(Cli, IrOfAVertexShaderPicksTheStageByExtension) {
  write("bad.vert", "attribute vec4 position;\nvoid main() {\n  gl_Position = position; discard;\n}\n");
  int rc = run("ir bad.vert");
  EXPECT_GT(rc, 0) << err_;
  EXPECT_TRUE(std::regex_search(err_, std::regex(R"(bad\.vert:3:\d+: error: 'discard' : not supported in this stage)"))) << err_;
}

TEST_F(Cli, IrOfAGoodShaderPrintsTheDump) {
  write("good.frag", "precision mediump float;\nuniform vec4 tint;\nvoid main() { gl_FragColor = tint; }\n");
  int rc = run("ir good.frag");
  EXPECT_EQ(rc, 0) << err_;
  EXPECT_NE(out_.find("fragment shader, GLSL ES 100"), std::string::npos) << out_;
  EXPECT_NE(out_.find("body {"), std::string::npos) << out_;
}

TEST_F(Cli, IrOfAMissingFileFails) {
  int rc = run("ir nowhere.frag");
  EXPECT_GT(rc, 0);
  EXPECT_NE(err_.find("nowhere.frag: error: cannot read file"), std::string::npos) << err_;
}

TEST_F(Cli, IrOfAnExponentialShaderIsTooLargeNotACrash) {
  std::string s = "precision highp float;\nvoid f0() { }\n";
  for (int i = 1; i <= 30; ++i)
    s += "void f" + std::to_string(i) + "() { f" + std::to_string(i - 1) + "(); f" + std::to_string(i - 1) + "(); }\n";
  s += "void main() { f30(); gl_FragColor = vec4(1.0); }\n";
  write("expo.frag", s);
  int rc = run("ir expo.frag");
  EXPECT_GT(rc, 0) << err_;
  EXPECT_TRUE(std::regex_search(err_, std::regex(R"(expo\.frag:\d+:\d+: error: shader is too large)"))) << err_;
}

TEST_F(Cli, RenderOfABrokenSceneFailsWithItsLine) {
  write("scene.json", "{\n  \"width\": 8,\n  \"height\": \"tall\"\n}\n");
  int rc = run("render scene.json -o out.png");
  EXPECT_GT(rc, 0) << err_;
  EXPECT_TRUE(std::regex_search(err_, std::regex(R"(scene\.json:3: error: 'height' must be an integer)"))) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
}

TEST_F(Cli, RenderOfASceneWithABrokenShaderNamesTheShader) {
  write("a.vert", "attribute vec4 position;\nvoid main() { gl_Position = position; }\n");
  write("a.frag", "precision mediump float;\nvoid main() {\n  gl_FragColor = vec3(1.0);\n}\n");
  write("scene.json", "{ \"width\": 8, \"height\": 8, \"vertex_shader\": \"a.vert\", \"fragment_shader\": \"a.frag\",\n"
                      "  \"geometry\": { \"type\": \"fullscreen_quad\" } }\n");
  int rc = run("render scene.json");
  EXPECT_GT(rc, 0) << err_;
  // 'assign' is glslang's name for '=': the column is the '=''s
  EXPECT_TRUE(std::regex_search(err_, std::regex(R"(a\.frag:3:16: error: 'assign' : cannot convert)"))) << err_;
}


std::string example(const std::string& name) { return std::string(FRAGCHECK_SOURCE_DIR) + "/examples/" + name + "/scene.json"; }

TEST_F(Cli, CompareWritesTheTableReportPlotAndImages) {
  int rc = run("compare " + quote(example("phong")) + " --engines interp,phong,phong-raycast --out out --threads 1");
  ASSERT_EQ(rc, 0) << out_ << err_;
  for (const char* row : {"interp ", "phong ", "phong-raycast ", "errors against phong", "interp against each engine"})
    EXPECT_NE(out_.find(row), std::string::npos) << row << "\n" << out_;
  std::string report = read_text(dir_ / "out" / "report.json");
  EXPECT_NE(report.find("\"against\": \"phong\""), std::string::npos) << report.substr(0, 400);
  EXPECT_NE(report.find("\"mpixels_per_s\""), std::string::npos);
  EXPECT_NE(report.find("\"against_reference\""), std::string::npos);
  EXPECT_EQ(read_text(dir_ / "out" / "error_vs_time.svg").rfind("<svg", 0), 0u);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "interp_diff.png"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "phong-raycast_side_by_side.png"));
}

TEST_F(Cli, CompareSweepsTheTessellationAgainstTheRayCastSurface) {
  int rc = run("compare " + quote(example("phong")) + " --engines interp --against phong-raycast --sweep tessellation=8,32");
  ASSERT_EQ(rc, 0) << out_ << err_;
  EXPECT_NE(out_.find("tessellation sweep against phong-raycast"), std::string::npos) << out_;
  // The coarse sphere is further from the true one than the fine sphere.
  std::smatch m8, m32;
  ASSERT_TRUE(std::regex_search(out_, m8, std::regex(R"(\n8\s+interp\s+(\d+)\s+\S+\s+(\S+)\s+(\S+))"))) << out_;
  ASSERT_TRUE(std::regex_search(out_, m32, std::regex(R"(\n32\s+interp\s+(\d+)\s+\S+\s+(\S+)\s+(\S+))"))) << out_;
  EXPECT_LT(std::stoul(m8[1]), std::stoul(m32[1]));      // triangles
  EXPECT_GT(std::stod(m8[3]), std::stod(m32[3]));        // RMSE
}

TEST_F(Cli, CompareReportsTheEnginesThatWorkedWhenMesaFails) {
  // A worker that does not exist, and one that crashes: the interpreter's row is still there.
  setenv("FRAGCHECK_MESA_WORKER", "/nonexistent/worker", 1);
  int rc = run("compare " + quote(example("phong")) + " --engines interp,mesa-softpipe,phong");
  unsetenv("FRAGCHECK_MESA_WORKER");
  EXPECT_EQ(rc, 1) << out_ << err_;
  EXPECT_NE(out_.find("mesa-softpipe        FAILED"), std::string::npos) << out_;
  EXPECT_NE(err_.find("/nonexistent/worker"), std::string::npos) << err_;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out_, m, std::regex(R"(\ninterp\s+[\d.]+\s+[\d.]+\s+[\d.]+\s+[\d.]+\s+[\d.]+\s+(\S+))")))
      << out_;
  EXPECT_LT(std::stod(m[1]), 1e-5);  // interp against phong, still reported

  setenv("FRAGCHECK_MESA_WORKER_FAULT", "crash", 1);
  rc = run("compare " + quote(example("phong")) + " --engines interp,mesa-llvmpipe --against interp");
  unsetenv("FRAGCHECK_MESA_WORKER_FAULT");
  EXPECT_EQ(rc, 1) << out_ << err_;
  EXPECT_NE(err_.find("SIGSEGV"), std::string::npos) << err_;
  EXPECT_NE(out_.find("interp "), std::string::npos) << out_;
}

TEST_F(Cli, CompareRejectsBadArguments) {
  EXPECT_EQ(run("compare " + quote(example("phong")) + " --engines interp,warp-drive"), 1);
  EXPECT_NE(err_.find("unknown engine 'warp-drive'"), std::string::npos) << err_;
  EXPECT_EQ(run("compare missing.json"), 1);
  EXPECT_NE(err_.find("missing.json: error: cannot read scene file"), std::string::npos) << err_;
  EXPECT_EQ(run("compare " + quote(example("phong")) + " --engines interp --sweep tessellation=8,x"), 1);
  EXPECT_NE(err_.find("'x' is not a tessellation"), std::string::npos) << err_;
  // Gouraud shading has no position/normal inputs: the mode-a oracle says so and the rest runs.
  EXPECT_EQ(run("compare " + quote(example("gouraud")) + " --engines interp,phong,phong-raycast --against phong-raycast"), 1);
  EXPECT_NE(err_.find("does not read 'v_worldpos'"), std::string::npos) << err_;
  EXPECT_NE(out_.find("interp "), std::string::npos) << out_;
}

}  // namespace
}  // namespace fragcheck
