// Failure cases: every *.frag / *.vert in this folder is a shader the frontend must reject,
// with the first error it reports written in the file itself:
//
//   // expect: <file>:<line>[:<col>]: error: <substring of the message>
//
// on the first line, or on the second when the first is a #version directive (GLSL ES 3.00
// allows nothing before `#version 300 es`, not even a comment). The column is left out where
// neither glslang nor fragcheck can tell it (syntax errors on punctuation), the line only for
// errors that have no place (a missing main).
//
// A file compiles on its own through frontend::compile_stage, and also as half of a program
// (build_program, with a trivial partner shader of the same language version), since scenes
// and graders see the program path. NAME.vert and NAME.frag side by side are one program
// (link errors): one of the two holds the expectation, the other starts with `// pair:`.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "frontend/frontend.h"

namespace fragcheck {
namespace {

namespace fs = std::filesystem;

std::string error_dir() { return std::string(FRAGCHECK_SOURCE_DIR) + "/tests/error"; }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Expectation {
  std::string file;
  int line = 0;
  int column = 0;  // 0 = not checked
  std::string substring;
};

/// The `// expect:` line among the first two, parsed; nullopt when there is none.
std::optional<Expectation> parse_expectation(const std::string& text, std::string* problem) {
  std::istringstream in(text);
  std::string line;
  static const std::regex re(R"(^//\s*expect:\s*([^:\s]+)(?::(\d+)(?::(\d+))?)?: error: (.+?)\s*$)");
  for (int k = 0; k < 2 && std::getline(in, line); ++k) {
    if (line.find("expect:") == std::string::npos) continue;
    std::smatch m;
    if (!std::regex_match(line, m, re)) {
      *problem = "malformed expectation: " + line;
      return std::nullopt;
    }
    Expectation e;
    e.file = m[1];
    e.line = m[2].matched ? std::stoi(m[2]) : 0;
    e.column = m[3].matched ? std::stoi(m[3]) : 0;
    e.substring = m[4];
    return e;
  }
  *problem = "no `// expect:` line in the first two lines";
  return std::nullopt;
}

bool has_pair_marker(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  for (int k = 0; k < 2 && std::getline(in, line); ++k)
    if (line.rfind("// pair:", 0) == 0) return true;
  return false;
}

/// One case: a single shader, or a vertex+fragment pair.
struct Case {
  std::string name;        // test name
  fs::path vert, frag;     // empty when absent
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> collect_cases() {
  std::map<std::string, Case> by_stem;
  for (const auto& entry : fs::directory_iterator(error_dir())) {
    const fs::path& p = entry.path();
    std::string ext = p.extension().string();
    if (ext != ".vert" && ext != ".frag") continue;
    Case& c = by_stem[p.stem().string()];
    c.name = p.stem().string();
    (ext == ".vert" ? c.vert : c.frag) = p;
  }
  std::vector<Case> out;
  for (auto& [stem, c] : by_stem) {
    std::replace_if(c.name.begin(), c.name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
    out.push_back(c);
  }
  return out;
}

/// A partner that compiles and links with any shader of the same language: writes and reads
/// nothing the other stage could depend on.
std::string partner(const std::string& text, bool need_vertex) {
  bool es3 = text.find("#version 300 es") != std::string::npos;
  if (need_vertex)
    return es3 ? "#version 300 es\nin vec4 position;\nvoid main() { gl_Position = position; }\n"
               : "attribute vec4 position;\nvoid main() { gl_Position = position; }\n";
  return es3 ? "#version 300 es\nprecision mediump float;\nout vec4 color;\nvoid main() { color = vec4(1.0); }\n"
             : "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n";
}

/// Checks the first error of `diags` against `e`; returns "" on a match.
std::string check(const Expectation& e, const Diagnostics& diags) {
  const Diagnostic* first = nullptr;
  for (const Diagnostic& d : diags)
    if (d.severity == Severity::kError) {
      first = &d;
      break;
    }
  std::string all = diags.empty() ? "(no diagnostics)\n" : format_diagnostics(diags);
  if (!first) return "no error was reported; diagnostics:\n" + all;
  bool ok = first->file == e.file && first->line == e.line && (e.column == 0 || first->column == e.column) &&
            first->message.find(e.substring) != std::string::npos;
  if (ok) return "";
  std::string want = e.file + (e.line ? ":" + std::to_string(e.line) : "") + (e.column ? ":" + std::to_string(e.column) : "") +
                     ": error: ..." + e.substring + "...";
  return "first error does not match\n  expected: " + want + "\n  got:      " + first->str() + "\nall diagnostics:\n" + all;
}

class ErrorFile : public ::testing::TestWithParam<Case> {};

TEST_P(ErrorFile, FirstErrorMatches) {
  const Case& c = GetParam();
  frontend::CompileOptions opts;
  if (!c.vert.empty() && !c.frag.empty()) {
    std::string vtext = read_text(c.vert), ftext = read_text(c.frag);
    std::string why_v, why_f;
    auto ev = parse_expectation(vtext, &why_v);
    auto ef = parse_expectation(ftext, &why_f);
    ASSERT_NE(ev.has_value(), ef.has_value()) << "exactly one file of the pair " << c.name
                                              << " must hold the expectation";
    const fs::path& other = ev ? c.frag : c.vert;
    ASSERT_TRUE(has_pair_marker(read_text(other))) << other << " must start with `// pair:`";
    frontend::BuildResult r = frontend::build_program({vtext, c.vert.filename().string()},
                                                      {ftext, c.frag.filename().string()}, opts);
    EXPECT_FALSE(r.ok());
    std::string problem = check(ev ? *ev : *ef, r.diagnostics);
    EXPECT_TRUE(problem.empty()) << c.name << " (program): " << problem;
    return;
  }
  const fs::path& path = c.vert.empty() ? c.frag : c.vert;
  bool vertex = !c.vert.empty();
  std::string text = read_text(path);
  std::string why;
  auto e = parse_expectation(text, &why);
  ASSERT_TRUE(e.has_value()) << path << ": " << why;
  frontend::ShaderSource src{text, path.filename().string()};

  frontend::StageResult stage = frontend::compile_stage(src, vertex ? ir::Stage::kVertex : ir::Stage::kFragment, opts);
  EXPECT_FALSE(stage.ok);
  std::string problem = check(*e, stage.diagnostics);
  EXPECT_TRUE(problem.empty()) << path.filename() << " (compile_stage): " << problem;

  frontend::ShaderSource other{partner(text, !vertex), vertex ? "partner.frag" : "partner.vert"};
  frontend::BuildResult prog = vertex ? frontend::build_program(src, other, opts) : frontend::build_program(other, src, opts);
  EXPECT_FALSE(prog.ok());
  problem = check(*e, prog.diagnostics);
  EXPECT_TRUE(problem.empty()) << path.filename() << " (build_program): " << problem;
}

INSTANTIATE_TEST_SUITE_P(Error, ErrorFile, ::testing::ValuesIn(collect_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(ErrorFiles, FolderHoldsCases) {
  auto cases = collect_cases();
  EXPECT_GE(cases.size(), 30u) << "tests/error lost its cases: " << error_dir();
}

TEST(ErrorFiles, ExpectationParser) {
  std::string why;
  auto e = parse_expectation("#version 300 es\n// expect: a.frag:3:7: error: 'x' : bad\n", &why);
  ASSERT_TRUE(e.has_value()) << why;
  EXPECT_EQ(e->file, "a.frag");
  EXPECT_EQ(e->line, 3);
  EXPECT_EQ(e->column, 7);
  EXPECT_EQ(e->substring, "'x' : bad");
  e = parse_expectation("// expect: b.vert:12: error: syntax error\n", &why);
  ASSERT_TRUE(e.has_value()) << why;
  EXPECT_EQ(e->column, 0);
  e = parse_expectation("// expect: c.frag: error: Missing entry point\n", &why);
  ASSERT_TRUE(e.has_value()) << why;
  EXPECT_EQ(e->line, 0);
  EXPECT_EQ(e->substring, "Missing entry point");
  EXPECT_FALSE(parse_expectation("// expect: nonsense\n", &why).has_value());
  EXPECT_FALSE(parse_expectation("void main() {}\n", &why).has_value());
}

}  // namespace
}  // namespace fragcheck
