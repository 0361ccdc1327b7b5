// `fragcheck test` (test_command.h).
#include "cli/test_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>
#include <set>
#include <memory>

#include "base/text_file.h"
#include "cli/commands.h"
#include "cli/precision_option.h"
#include "cli/progress.h"
#include "conformance/expected_failures.h"
#include "conformance/formats.h"
#include "conformance/junit.h"
#include "engines/registry.h"

namespace fragcheck::cli {

using conformance::CaseResult;
using conformance::Outcome;

namespace {

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

struct Tally {
  int passed = 0, failed = 0, skipped = 0, expected_failed = 0, unexpected_pass = 0;
  uint64_t warnings = 0;  // undefined operations found, over all cases
};

/// One line per unexpected outcome (every case with -v), counted against the expected list.
Tally report_cases(const std::vector<CaseResult>& results, const std::map<std::string, std::string>& expected,
                   bool verbose) {
  Tally t;
  std::set<std::string> warned;  // each place once, however many cases share the shader text
  for (const CaseResult& r : results) {
    for (const std::string& w : r.warnings)
      if (warned.insert(w).second) std::fprintf(stderr, "%s (in %s)\n", w.c_str(), r.name.c_str());
    t.warnings += r.warnings.size();
    bool listed = expected.count(r.name) > 0;
    switch (r.outcome) {
      case Outcome::kPass:
        ++t.passed;
        if (listed) {
          ++t.unexpected_pass;
          std::printf("FIXED %s (listed as an expected failure: remove it from the list)\n", r.name.c_str());
        } else if (verbose) {
          std::printf("pass  %s\n", r.name.c_str());
        }
        break;
      case Outcome::kFail:
        ++t.failed;
        if (listed) {
          ++t.expected_failed;
          if (verbose) std::printf("xfail %s: %s\n", r.name.c_str(), first_line(r.reason).c_str());
        } else {
          std::printf("FAIL  %s: %s\n", r.name.c_str(), r.reason.c_str());
        }
        break;
      case Outcome::kSkip:
        ++t.skipped;
        if (verbose) std::printf("skip  %s: %s\n", r.name.c_str(), first_line(r.reason).c_str());
        break;
    }
  }
  return t;
}

/// `--list`: every case's name, one a line, in the order a run reports them; files that do not
/// parse (or are of no known format) are reported on stderr and make the exit status 1.
int list_cases(const std::vector<std::string>& files) {
  std::vector<std::unique_ptr<conformance::TestFormat>> formats = conformance::make_formats();
  int status = 0;
  for (const std::string& f : files) {
    conformance::TestFormat* format = conformance::format_for(f, formats);
    std::vector<std::string> names;
    std::string error;
    if (!format) {
      error = f + ": error: " + conformance::unknown_format_reason(formats);
    } else if (format->list_cases(f, &names, &error)) {
      for (const std::string& n : names) std::printf("%s\n", n.c_str());
      continue;
    }
    std::fprintf(stderr, "%s\n", error.c_str());
    status = 1;
  }
  return status;
}

}  // namespace

int run_test_command(const TestOptions& opts) {
  if (opts.list) return list_cases(opts.files);
  std::map<std::string, std::string> expected;
  Diagnostic bad_list;
  if (!opts.expected_fail.empty() && !conformance::read_expected_failures(opts.expected_fail, &expected, &bad_list)) {
    std::fprintf(stderr, "%s\n", bad_list.str().c_str());
    return 2;
  }
  conformance::RunOptions ro;
  ro.threads = opts.threads;
  ro.mesa_timeout_s = opts.mesa_timeout_s;
  ro.precision = opts.precision.value_or(ir::PrecisionPolicy::kFp32);
  ro.ub = opts.ub;
  std::string error;
  if (!engines::evaluator_kernels(opts.engine, &ro.kernels, &error)) {
    std::fprintf(stderr, "fragcheck test: %s\n", error.c_str());
    return 2;
  }
  std::vector<std::unique_ptr<conformance::TestFormat>> formats = conformance::make_formats();
  std::vector<CaseResult> results;
  {
    Progress progress("files", opts.files.size(), 10);
    ro.file_done = [&progress](const std::string& file) { progress.step(file); };
    results = conformance::run_test_files(opts.files, ro, formats);
  }
  Tally t = report_cases(results, expected, opts.verbose);
  if (!opts.junit.empty() && !write_text_file(opts.junit, conformance::junit_xml(results), &error)) {
    std::fprintf(stderr, "%s: error: cannot write JUnit report (%s)\n", opts.junit.c_str(), error.c_str());
    return 2;
  }
  if (!opts.results.empty())
    for (const auto& f : formats)
      if (f->has_details() && !f->write_details(opts.results, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 2;
      }
  if (t.expected_failed || t.unexpected_pass)
    std::printf("(%d failures were expected, %d expected failures passed)\n", t.expected_failed, t.unexpected_pass);
  std::printf("%d passed, %d failed, %d skipped\n", t.passed, t.failed, t.skipped);
  if (t.warnings)
    std::printf("%llu undefined operation(s) found in the cases' shaders (--ub warn; --ub error fails them)\n",
                static_cast<unsigned long long>(t.warnings));
  int unexpected = t.failed - t.expected_failed;
  if (!expected.empty()) return unexpected > 0 || t.unexpected_pass > 0 ? 1 : 0;
  return t.failed > 0 ? 1 : 0;
}

Command add_test_command(CLI::App& app) {
  auto o = std::make_shared<TestOptions>();
  CLI::App* cmd = app.add_subcommand("test", "run dEQP .test, piglit .shader_test and texture case .json files");
  cmd->add_option("files", o->files, "test files")->required();
  cmd->add_option("--junit", o->junit, "write a JUnit XML report");
  cmd->add_option("--expected-failures", o->expected_fail, "list of expected failures with reasons");
  cmd->add_flag("-v,--verbose", o->verbose, "print every case");
  cmd->add_flag("--list", o->list, "print the names of the files' cases without running them");
  cmd->add_option("--threads", o->threads, "renderer threads per draw");
  add_precision_option(cmd, &o->precision);
  add_ub_option(cmd, &o->ub);
  cmd->add_option("--results", o->results, "texture cases: write the per-case engine table (.md or .json)");
  cmd->add_option("--mesa-timeout", o->mesa_timeout_s, "texture cases: seconds before a Mesa render is killed");
  cmd->add_option("--engine", o->engine, "evaluator: " + engines::engine_list(engines::is_evaluator))
      ->check(CLI::IsMember(engines::engine_names(engines::is_evaluator)));
  return {cmd, [o] { return run_test_command(*o); }};
}

}  // namespace fragcheck::cli
