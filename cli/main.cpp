// The fragcheck command line. Each command lives in its own cli/<name>_command.cpp and adds
// itself here with one line; main() only parses and runs the chosen one, turning an internal
// error into a message and exit status 3 instead of a crash.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <vector>

#include "base/check.h"
#include "cli/commands.h"
#include "cli/version.h"

int main(int argc, char** argv) {
  using namespace fragcheck;
  CLI::App app{"fragcheck: GLSL ES reference evaluator and test harness"};
  app.set_version_flag("--version", [] { return cli::version_text(); },
                       "print the versions of fragcheck, glslang, Mesa and the host compiler, and exit");
  app.require_subcommand(1);
  const std::vector<cli::Command> commands = {
      cli::add_ir_command(app),      cli::add_render_command(app),   cli::add_test_command(app),
      cli::add_compare_command(app), cli::add_emit_cpp_command(app), cli::add_stability_command(app),
      cli::add_fuzz_diff_command(app),
  };
  CLI11_PARSE(app, argc, argv);
  try {
    for (const cli::Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const InternalError& e) {
    std::fprintf(stderr, "fragcheck: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fragcheck: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
