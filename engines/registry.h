// The one list of engines. Commands validate names against it (an unknown name is an error
// that lists the known ones), take their defaults and help text from it, and make engines
// through it; the texture conformance runner makes its Mesa engines here too.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engines/engine.h"

namespace fragcheck::engines {

/// Settings the engines that need them read; the defaults are what `compare` uses.
struct EngineOptions {
  double mesa_timeout_s = 120;  // seconds before a Mesa render is killed and its worker restarted
  /// llvmpipe rasterizer threads: -1 Mesa's default (one per core), 0 rasterize on the worker's
  /// own thread (runners that keep the cores busy with several engines at once).
  int llvmpipe_threads = -1;
};

/// Every engine, in the order tables list them.
const std::vector<EngineInfo>& all_engines();
/// The row of `name`, or nullptr.
const EngineInfo* find_engine(std::string_view name);
/// The engine called `name`; nullptr with `error` naming the known engines when there is none.
std::unique_ptr<Engine> make_engine(std::string_view name, const EngineOptions& options, std::string* error);
/// The names of the engines `keep` accepts (all when empty), in table order.
std::vector<std::string> engine_names(const std::function<bool(const EngineInfo&)>& keep = {});
/// The same as one string, "interp, cpp, ...", for help texts and messages.
std::string engine_list(const std::function<bool(const EngineInfo&)>& keep = {});
/// "unknown engine 'x' (known: ...)" when `name` is not one of the engines `keep` accepts.
bool check_engine_name(std::string_view name, const std::function<bool(const EngineInfo&)>& keep, std::string* error);

/// For commands whose --engine picks an evaluator (render, test): the kernels the renderer runs
/// for `name` (nullptr for the interpreter). False with `error` when `name` is no evaluator.
bool evaluator_kernels(std::string_view name, const interp::KernelProvider** out, std::string* error);

inline bool is_evaluator(const EngineInfo& e) { return e.kind == EngineKind::kEvaluator; }

}  // namespace fragcheck::engines
