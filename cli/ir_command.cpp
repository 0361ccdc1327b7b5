// `fragcheck ir SHADER [--stage vertex|fragment] [--no-opt] [--precision P]`: the shader's IR after passes, as
// the text dump the IR tests compare (ir/print.h).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "base/text_file.h"
#include "cli/commands.h"
#include "cli/output.h"
#include "cli/precision_option.h"
#include "frontend/frontend.h"
#include "ir/print.h"

namespace fragcheck::cli {

namespace {

struct IrOptions {
  std::string file, stage;
  bool no_opt = false;
  std::optional<ir::PrecisionPolicy> precision;
  ir::UbPolicy ub = ir::UbPolicy::kOff;
};

int run_ir(const IrOptions& o) {
  std::string text;
  std::string why;
  if (!read_text_file(o.file, &text, &why)) {
    std::fprintf(stderr, "%s: error: cannot read file: %s\n", o.file.c_str(), why.c_str());
    return 2;
  }
  ir::Stage stage = o.stage == "vertex" || (o.stage.empty() && o.file.ends_with(".vert")) ? ir::Stage::kVertex
                                                                                          : ir::Stage::kFragment;
  frontend::CompileOptions opts;
  opts.optimize = !o.no_opt;
  opts.precision = o.precision.value_or(ir::PrecisionPolicy::kFp32);
  opts.ub = o.ub;
  frontend::StageResult r = frontend::compile_stage({text, o.file}, stage, opts);
  print_diagnostics(r.diagnostics);
  if (!r.ok) return 1;
  std::fputs(ir::print_module(r.module).c_str(), stdout);
  return 0;
}

}  // namespace

Command add_ir_command(CLI::App& app) {
  auto o = std::make_shared<IrOptions>();
  CLI::App* cmd = app.add_subcommand("ir", "print a shader's IR after passes");
  cmd->add_option("file", o->file, "shader file (.vert = vertex, else fragment)")->required();
  cmd->add_option("--stage", o->stage, "vertex or fragment")->check(CLI::IsMember({"vertex", "fragment"}));
  cmd->add_flag("--no-opt", o->no_opt, "skip constant folding and DCE");
  add_precision_option(cmd, &o->precision);
  cmd->add_option_function<std::string>(
         "--ub", [o](const std::string& n) { o->ub = *ir::parse_ub_policy(n); },
         "warn or error: show the undefined-operation checks in the IR (default off)")
      ->check(CLI::IsMember({"off", "warn", "error"}));
  return {cmd, [o] { return run_ir(*o); }};
}

}  // namespace fragcheck::cli
