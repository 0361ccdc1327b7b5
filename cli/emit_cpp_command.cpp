// `fragcheck emit-cpp` (emit_cpp_command.h): lower each function of the shader on its own,
// emit the header, write it only when it changed (so build systems that run this at build
// time do not rebuild what includes it for nothing).
#include "cli/emit_cpp_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/commands.h"
#include "cli/output.h"
#include "base/text_file.h"
#include "cli/precision_option.h"
#include "codegen/header/cpp_types.h"
#include "codegen/header/header_emitter.h"
#include "frontend/frontend.h"

namespace fragcheck::cli {

namespace {

bool valid_namespace(const std::string& n) {
  if (n.empty()) return false;
  std::string part;
  size_t parts = 0;
  for (size_t at = 0; at <= n.size();) {  // '::'-separated identifiers
    size_t next = n.find("::", at);
    part = n.substr(at, next == std::string::npos ? std::string::npos : next - at);
    if (part.empty() || codegen::header::identifier(part) != part) return false;
    ++parts;
    if (next == std::string::npos) break;
    at = next + 2;
  }
  return parts > 0;
}

}  // namespace

int run_emit_cpp_command(const EmitCppOptions& opts) {
  std::ifstream in(opts.shader, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "%s: error: cannot read file\n", opts.shader.c_str());
    return 2;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string ns = opts.namespace_name.empty() ? codegen::header::namespace_from_path(opts.shader) : opts.namespace_name;
  if (!valid_namespace(ns)) {
    std::fprintf(stderr, "error: '%s' is not a valid C++ namespace name\n", ns.c_str());
    return 1;
  }
  const std::string& f = opts.shader;
  bool vertex = opts.stage == "vertex" || (opts.stage.empty() && f.ends_with(".vert"));
  frontend::CompileOptions copts;
  copts.precision = opts.precision.value_or(ir::PrecisionPolicy::kFp32);
  frontend::FunctionsResult r =
      frontend::lower_functions({text.str(), opts.shader}, vertex ? ir::Stage::kVertex : ir::Stage::kFragment, copts);
  print_diagnostics(r.diagnostics);
  if (!r.ok || has_errors(r.diagnostics)) return 1;
  codegen::header::HeaderOptions hopts;
  hopts.namespace_name = ns;
  hopts.source_name = opts.shader.substr(opts.shader.find_last_of('/') == std::string::npos ? 0 : opts.shader.find_last_of('/') + 1);
  hopts.source_text = text.str();
  hopts.entry_table = opts.entry_table;
  hopts.precision = ir::precision_policy_name(copts.precision);
  codegen::header::HeaderResult h = codegen::header::emit_header(r.functions, hopts);
  for (const std::string& s : h.skipped) std::fprintf(stderr, "%s: note: not generated: %s\n", opts.shader.c_str(), s.c_str());
  if (h.generated == 0) {
    std::fprintf(stderr, "%s: error: no function to generate (main is never generated)\n", opts.shader.c_str());
    return 1;
  }
  if (opts.output.empty()) {
    std::fputs(h.text.c_str(), stdout);
    return 0;
  }
  {
    std::ifstream old(opts.output, std::ios::binary);
    std::ostringstream was;
    if (old) was << old.rdbuf();
    if (old && was.str() == h.text) return 0;
  }
  std::string why;
  if (!write_text_file(opts.output, h.text, &why)) {  // atomically: never a half-written header
    std::fprintf(stderr, "%s: error: %s\n", opts.output.c_str(), why.c_str());
    return 2;
  }
  return 0;
}

Command add_emit_cpp_command(CLI::App& app) {
  auto o = std::make_shared<EmitCppOptions>();
  CLI::App* cmd = app.add_subcommand("emit-cpp", "write a C++/GLM header of the shader's functions for unit tests");
  cmd->add_option("file", o->shader, "shader or shader library file")->required();
  cmd->add_option("-o,--output", o->output, "header to write (default: standard output)");
  cmd->add_option("--namespace", o->namespace_name, "C++ namespace (default: the file's name)");
  cmd->add_option("--stage", o->stage, "vertex or fragment")->check(CLI::IsMember({"vertex", "fragment"}));
  cmd->add_flag("--entry-table", o->entry_table, "also emit word-level entry points (differential tests)");
  add_precision_option(cmd, &o->precision);
  return {cmd, [o] { return run_emit_cpp_command(*o); }};
}

}  // namespace fragcheck::cli
