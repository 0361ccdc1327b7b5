#include "harness/test_command.h"

#include "codegen/cpp_engine.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "harness/texture_case.h"

namespace fragcheck::harness {

using conformance::CaseResult;
using conformance::Outcome;

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') o += ' ';
        else o += c;
    }
  }
  return o;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// Expected-failure list: "case-name  # reason". A line without a reason is rejected.
bool read_expected(const std::string& path, std::map<std::string, std::string>* out) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "%s: error: cannot read expected-failure list\n", path.c_str());
    return false;
  }
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    size_t hash = line.find('#');
    std::string name = line.substr(0, hash);
    while (!name.empty() && isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    while (!name.empty() && isspace(static_cast<unsigned char>(name.front()))) name.erase(name.begin());
    if (name.empty()) continue;
    std::string reason = hash == std::string::npos ? "" : line.substr(hash + 1);
    if (reason.find_first_not_of(" \t") == std::string::npos) {
      std::fprintf(stderr, "%s:%d: error: expected failure '%s' has no reason\n", path.c_str(), n, name.c_str());
      return false;
    }
    (*out)[name] = reason;
  }
  return true;
}

}  // namespace

std::vector<CaseResult> run_test_files(const std::vector<std::string>& files, int threads,
                                       std::vector<TextureCaseRow>* texture_rows, double mesa_timeout_s,
                                       const interp::KernelProvider* kernels) {
  std::vector<CaseResult> all;
  conformance::RunOptions ro;
  ro.threads = threads;
  ro.kernels = kernels;
  // Texture case files run together, so that the Mesa renderers are made once for all of them.
  std::vector<std::string> texture_files;
  for (const std::string& f : files) {
    if (ends_with(f, ".json")) {
      texture_files.push_back(f);
    } else if (ends_with(f, ".test")) {
      std::vector<CaseResult> r = conformance::run_deqp_file(f, ro);
      all.insert(all.end(), r.begin(), r.end());
    } else if (ends_with(f, ".shader_test")) {
      all.push_back(conformance::run_piglit_file(f, ro));
    } else {
      CaseResult r;
      r.file = f;
      r.name = f;
      r.outcome = Outcome::kFail;
      r.reason = "unknown test file kind (expected .test, .shader_test or a texture case .json)";
      all.push_back(r);
    }
  }
  if (!texture_files.empty()) {
    TextureRunOptions to;
    to.threads = threads;
    to.mesa_timeout_s = mesa_timeout_s;
    to.kernels = kernels;
    std::vector<CaseResult> r = run_texture_case_files(texture_files, to, texture_rows);
    all.insert(all.end(), r.begin(), r.end());
  }
  return all;
}

bool write_junit(const std::string& path, const std::vector<CaseResult>& results) {
  std::ofstream out(path);
  if (!out) return false;
  int failures = 0, skipped = 0;
  for (const auto& r : results) {
    failures += r.outcome == Outcome::kFail;
    skipped += r.outcome == Outcome::kSkip;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuite name=\"fragcheck\" tests=\"" << results.size() << "\" failures=\"" << failures
      << "\" skipped=\"" << skipped << "\">\n";
  for (const auto& r : results) {
    out << "  <testcase classname=\"" << xml_escape(r.suite) << "\" name=\"" << xml_escape(r.name)
        << "\" time=\"" << r.ms / 1000.0 << "\"";
    if (r.outcome == Outcome::kPass) {
      out << "/>\n";
      continue;
    }
    out << ">\n";
    if (r.outcome == Outcome::kFail)
      out << "    <failure message=\"" << xml_escape(first_line(r.reason)) << "\">" << xml_escape(r.reason) << "</failure>\n";
    else
      out << "    <skipped message=\"" << xml_escape(first_line(r.reason)) << "\"/>\n";
    out << "  </testcase>\n";
  }
  out << "</testsuite>\n";
  return bool(out);
}

int run_test_command(const TestOptions& opts) {
  std::map<std::string, std::string> expected;
  if (!opts.expected_fail.empty() && !read_expected(opts.expected_fail, &expected)) return 2;
  std::vector<TextureCaseRow> texture_rows;
  const interp::KernelProvider* kernels = opts.engine == "cpp" ? &codegen::cpp_engine() : nullptr;
  std::vector<CaseResult> results =
      run_test_files(opts.files, opts.threads, &texture_rows, opts.mesa_timeout_s, kernels);
  int passed = 0, failed = 0, skipped = 0, expected_failed = 0, unexpected_pass = 0;
  std::set<std::string> seen;
  for (const CaseResult& r : results) {
    seen.insert(r.name);
    bool listed = expected.count(r.name) > 0;
    switch (r.outcome) {
      case Outcome::kPass:
        ++passed;
        if (listed) {
          ++unexpected_pass;
          std::printf("FIXED %s (listed as an expected failure: remove it from the list)\n", r.name.c_str());
        } else if (opts.verbose) {
          std::printf("pass  %s\n", r.name.c_str());
        }
        break;
      case Outcome::kFail:
        ++failed;
        if (listed) {
          ++expected_failed;
          if (opts.verbose) std::printf("xfail %s: %s\n", r.name.c_str(), first_line(r.reason).c_str());
        } else {
          std::printf("FAIL  %s: %s\n", r.name.c_str(), r.reason.c_str());
        }
        break;
      case Outcome::kSkip:
        ++skipped;
        if (opts.verbose) std::printf("skip  %s: %s\n", r.name.c_str(), first_line(r.reason).c_str());
        break;
    }
  }
  if (!opts.junit.empty() && !write_junit(opts.junit, results)) {
    std::fprintf(stderr, "%s: error: cannot write JUnit report\n", opts.junit.c_str());
    return 2;
  }
  if (!opts.results.empty()) {
    std::string err;
    if (!write_texture_results(opts.results, texture_rows, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 2;
    }
  }
  if (expected_failed || unexpected_pass)
    std::printf("(%d failures were expected, %d expected failures passed)\n", expected_failed, unexpected_pass);
  std::printf("%d passed, %d failed, %d skipped\n", passed, failed, skipped);
  int unexpected = failed - expected_failed;
  if (!expected.empty()) return unexpected > 0 || unexpected_pass > 0 ? 1 : 0;
  return failed > 0 ? 1 : 0;
}

}  // namespace fragcheck::harness
