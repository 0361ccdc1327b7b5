// `fragcheck fuzz-diff`: random differential testing. Generates --count well-defined shaders
// (fuzz_diff/generator.h) from --seed, runs each on --engines, judges every engine per pixel
// against the precision tables' bounds, and reduces each shader that shows a disagreement,
// writing the original and the reduced shader to --out.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "base/text_file.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "fuzz_diff/differential.h"
#include "fuzz_diff/generator.h"
#include "fuzz_diff/reducer.h"

namespace fragcheck::cli {

namespace {

struct FuzzDiffOptions {
  int count = 100;
  uint64_t seed = 1;
  std::string engines = "interp,mesa-softpipe";
  std::string version = "both";  // 100, 300 or both (alternating)
  std::string out_dir = "fuzz-diff";
  int reduce_attempts = 300;
  double mesa_timeout_s = 30;
};

int run_fuzz_diff(const FuzzDiffOptions& o) {
  std::vector<std::string> names;
  std::stringstream ss(o.engines);
  for (std::string e; std::getline(ss, e, ',');)
    if (!e.empty()) names.push_back(e);
  namespace fs = std::filesystem;
  fuzz_diff::Differential diff(names, (fs::path(o.out_dir) / "work").string(), o.mesa_timeout_s);
  std::string error;
  if (!diff.ok(&error)) {
    std::fprintf(stderr, "fragcheck fuzz-diff: %s\n", error.c_str());
    return 2;
  }
  std::map<std::string, int> by_kind;
  int judged = 0, found = 0;
  Progress progress("programs", size_t(o.count));
  for (int i = 0; i < o.count; ++i) {
    const uint64_t seed = o.seed + uint64_t(i);
    fuzz_diff::GeneratorOptions g;
    g.version = o.version == "300" ? 300 : o.version == "100" ? 100 : (i % 2 ? 300 : 100);
    const fuzz_diff::ShaderProgram p = fuzz_diff::generate_shader(seed, g);
    const fuzz_diff::Outcome r = diff.run(p);
    judged += r.judged ? 1 : 0;
    if (r.disagreement) {
      ++found;
      ++by_kind[r.kind];
      progress.clear();
      fuzz_diff::ReduceStats st;
      const fuzz_diff::ShaderProgram reduced = fuzz_diff::reduce(
          p, [&](const fuzz_diff::ShaderProgram& q) { return diff.run(q).kind == r.kind; }, o.reduce_attempts, &st);
      const fuzz_diff::Outcome again = diff.run(reduced);
      const std::string stem = (fs::path(o.out_dir) / ("seed-" + std::to_string(seed))).string();
      std::string err;
      write_text_file(stem + ".frag", fuzz_diff::print_fragment(p), &err);
      write_text_file(stem + ".reduced.frag", fuzz_diff::print_fragment(reduced), &err);
      write_text_file(stem + ".txt", "kind: " + r.kind + "\n\noriginal:\n" + r.detail + "\nreduced (" +
                                         std::to_string(st.kept) + " of " + std::to_string(st.attempts) +
                                         " edits kept):\n" + again.detail,
                      &err);
      std::printf("seed %llu (GLSL ES %d): %s; reduced to %s.reduced.frag\n  %s", (unsigned long long)seed, g.version,
                  r.kind.c_str(), stem.c_str(), again.detail.c_str());
      std::fflush(stdout);
    }
    progress.step("seed " + std::to_string(seed));
  }
  progress.clear();
  std::printf("%d program(s) from seed %llu on %s: %d judged against the spec's bounds, %d disagreement(s)\n", o.count,
              (unsigned long long)o.seed, o.engines.c_str(), judged, found);
  for (const auto& [kind, n] : by_kind) std::printf("  %s: %d\n", kind.c_str(), n);
  return found ? 1 : 0;
}

}  // namespace

Command add_fuzz_diff_command(CLI::App& app) {
  auto o = std::make_shared<FuzzDiffOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fuzz-diff", "random differential testing: generated shaders on several engines, judged against the spec's bounds");
  cmd->add_option("--count", o->count, "programs to generate and run")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "seed of the first program (program k uses seed + k)");
  cmd->add_option("--engines", o->engines, "comma-separated engines (default interp,mesa-softpipe)");
  cmd->add_option("--version", o->version, "GLSL ES version of the programs: 100, 300 or both")
      ->check(CLI::IsMember({"100", "300", "both"}));
  cmd->add_option("--out", o->out_dir, "directory for the shaders that disagree, original and reduced");
  cmd->add_option("--reduce-attempts", o->reduce_attempts, "most edits the reducer tries per shader");
  cmd->add_option("--mesa-timeout", o->mesa_timeout_s, "seconds before a Mesa render is killed");
  return {cmd, [o] { return run_fuzz_diff(*o); }};
}

}  // namespace fragcheck::cli
