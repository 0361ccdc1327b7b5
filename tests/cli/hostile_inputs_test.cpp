// The hostile inputs of issue 15, through the real commands: `fragcheck ir FILE` and
// `fragcheck test FILE.shader_test` each end with a diagnostic naming the file and exit status
// 1, within seconds and under 1 GiB of resident memory (measured by wait4's rusage of the child
// process). The inputs are generated here: a 3 MB line does not belong in the repository.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

extern char** environ;

namespace fragcheck {
namespace {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // no memory ceiling (frontend.h), and ASan's own overhead
#else
constexpr bool kSanitized = false;
#endif

struct Ran {
  int status = -1;  // exit status, or -1 for a signal
  double seconds = 0;
  long max_rss_kb = 0;
  std::string err;  // stdout and stderr
};

Ran run_fragcheck(const std::vector<std::string>& args) {
  const fs::path err_path = fs::path(::testing::TempDir()) / "fragcheck_hostile_stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // Both streams into one file: `test` reports on stdout, the others on stderr.
  posix_spawn_file_actions_addopen(&actions, 1, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> all = {FRAGCHECK_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  Ran r;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, FRAGCHECK_EXE, &actions, nullptr, argv.data(), environ) != 0) return r;
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.max_rss_kb = usage.ru_maxrss;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// A piglit test (desktop GLSL 1.10, which has no precision statement) that draws `fragment`
/// over the window and probes it.
fs::path as_shader_test(const std::string& name, std::string fragment) {
  const std::string precision = "precision mediump float;\n";
  if (fragment.compare(0, precision.size(), precision) == 0) fragment.erase(0, precision.size());
  return write(name + ".shader_test",
               "[require]\nGLSL >= 1.10\n\n[vertex shader passthrough]\n\n[fragment shader]\n" + fragment +
                   "\n[test]\ndraw rect -1 -1 2 2\nprobe all rgba 0.0 1.0 0.0 1.0\n");
}

struct Hostile {
  std::string name;
  std::string source;
  bool compiles = false;  // valid GLSL that only running can reject (`fragcheck ir` succeeds)
  bool needs_ceiling = false;  // caught by the memory ceiling alone (absent under sanitizers)
};

std::vector<Hostile> hostile_inputs() {
  std::vector<Hostile> h;
  const std::string head = "precision mediump float;\n";
  {
    std::string s = head + "#define A0 (1.0+1.0)\n";
    for (int i = 1; i < 10; ++i) {
      s += "#define A" + std::to_string(i) + " A" + std::to_string(i - 1);
      for (int k = 1; k < 10; ++k) s += "+A" + std::to_string(i - 1);
      s += "\n";
    }
    h.push_back({"macro_bomb", s + "void main() { gl_FragColor = vec4(A9); }\n"});
  }
  {
    std::string s = head + "#define P0(a) a a a a a a a a\n";
    for (int i = 1; i < 10; ++i)
      s += "#define P" + std::to_string(i) + "(a) P" + std::to_string(i - 1) + "(P" + std::to_string(i - 1) + "(a))\n";
    h.push_back({"paste_bomb", s + "void main() { float y = P9(1.0 +) 1.0; gl_FragColor = vec4(y); }\n"});
  }
  {
    // Macro names made by pasting, which the expansion bound does not follow.
    std::string s = head + "#define CAT(a, b) a##b\n#define P0(a) a a a a a a a a\n";
    for (int i = 1; i < 10; ++i)
      s += "#define P" + std::to_string(i) + "(a) CAT(P, " + std::to_string(i - 1) + ")(CAT(P, " +
           std::to_string(i - 1) + ")(a))\n";
    h.push_back({"pasted_names_bomb", s + "void main() { float y = P9(1.0 +) 1.0; gl_FragColor = vec4(y); }\n", false,
                 true});
  }
  h.push_back({"nested_parentheses",
               head + "void main() { float y = " + std::string(20000, '(') + "1.0" + std::string(20000, ')') +
                   "; gl_FragColor = vec4(y); }\n"});
  h.push_back({"nested_blocks", head + "void main() { " + std::string(20000, '{') + "gl_FragColor = vec4(1.0);" +
                                    std::string(20000, '}') + " }\n"});
  h.push_back({"huge_array", head + "uniform int i;\nvoid main() { float a[200000000]; a[i] = 1.0; gl_FragColor = vec4(a[i]); }\n"});
  {
    std::mt19937 rng(15);
    std::string g(4096, '\0');
    for (char& c : g) c = char(rng());
    h.push_back({"binary_garbage", g});
  }
  {
    std::string line = head + "void main() { float y = 0.0;";
    while (line.size() < (3u << 20)) line += " y += 1.0;";
    h.push_back({"three_megabyte_line", line + " gl_FragColor = vec4(y); }\n"});
  }
  h.push_back({"recursion", head + "float f(float x) { return f(x - 1.0); }\nvoid main() { gl_FragColor = vec4(f(1.0)); }\n"});
  h.push_back({"endless_loop",
               head + "uniform float u;\nvoid main() { float y = 0.0; while (u >= 0.0) { y += 1.0; }\n"
                      "  gl_FragColor = vec4(y); }\n",
               true});
  return h;
}

void expect_bounded(const Ran& r, const std::string& file, const std::string& what) {
  EXPECT_EQ(r.status, 1) << what << "\n" << r.err.substr(0, 2000);
  EXPECT_NE(r.err.find(file), std::string::npos) << what << ": the diagnostic names the file\n" << r.err.substr(0, 2000);
  EXPECT_LT(r.seconds, 30.0) << what;
  if (!kSanitized) {
    EXPECT_LT(r.max_rss_kb, 1024 * 1024) << what << ": peak resident memory (KB)";
  }
}

TEST(HostileInputs, IrAndTestEndEachWithADiagnosticInBoundedTimeAndMemory) {
  for (const Hostile& h : hostile_inputs()) {
    if (h.needs_ceiling && kSanitized) continue;
    SCOPED_TRACE(h.name);
    const fs::path frag = write(h.name + ".frag", h.source);
    if (!h.compiles) expect_bounded(run_fragcheck({"ir", frag.string()}), frag.filename().string(), "fragcheck ir");
    const fs::path test = as_shader_test(h.name, h.source);
    expect_bounded(run_fragcheck({"test", test.string()}), test.filename().string(), "fragcheck test");
  }
}

TEST(HostileInputs, TheMacroBoundNamesTheMacroAndTheLimit) {
  const Hostile h = hostile_inputs()[0];
  const fs::path frag = write("macro_bomb_named.frag", h.source);
  const Ran r = run_fragcheck({"ir", frag.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("macro_bomb_named.frag:12:35: error: macro 'A9' expands to up to"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("past the limit of 2097152 tokens"), std::string::npos) << r.err;
}

TEST(HostileInputs, FilesThatNeverEndOrAreNoFilesAreRefused) {
  // Whole-file reads stop at 64 MiB (base/text_file.h): /dev/zero would otherwise never end.
  Ran r = run_fragcheck({"ir", "/dev/zero"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("/dev/zero: error: cannot read file: is larger than 64 MiB"), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, 30.0);
  if (!kSanitized) {
    EXPECT_LT(r.max_rss_kb, 1024 * 1024);
  }
  r = run_fragcheck({"ir", ::testing::TempDir()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("cannot read file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fragcheck
