// The fragcheck commands. Each cli/<name>_command.cpp adds its subcommand, with its options and
// help, to the application and says how to run it; main.cpp lists them once, in help order.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace fragcheck::cli {

/// A parsed subcommand and what running it means (the process exit code).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_ir_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_test_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_emit_cpp_command(CLI::App& app);
Command add_stability_command(CLI::App& app);
Command add_fuzz_diff_command(CLI::App& app);

}  // namespace fragcheck::cli
