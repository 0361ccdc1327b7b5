// The engine table (registry.h). Each row names an engine, says what it is and makes it; the
// order is the order of every table fragcheck prints.
#include "engines/registry.h"

#include <algorithm>

#include "codegen/cpp_engine.h"
#include "engines/evaluator_engine.h"
#include "engines/gl_engine.h"
#include "engines/phong_engine.h"
#include "engines/texture_reference_engine.h"

namespace fragcheck::engines {

namespace {

using Factory = std::unique_ptr<Engine> (*)(const EngineInfo&, const EngineOptions&);

struct Row {
  EngineInfo info;
  Factory make;
};

reference::OsmesaOptions mesa_options(const EngineOptions& o, reference::OsmesaOptions::Driver driver, bool exact) {
  reference::OsmesaOptions m;
  m.driver = driver;
  m.exact = exact;
  m.timeout_seconds = o.mesa_timeout_s;
  m.llvmpipe_threads = o.llvmpipe_threads;
  return m;
}

const std::vector<Row>& rows() {
  using Driver = reference::OsmesaOptions::Driver;
  static const std::vector<Row> table = {
      {{"interp", "fragcheck's quad-batched interpreter (binary32)", EngineKind::kEvaluator, true},
       [](const EngineInfo& i, const EngineOptions&) { return make_evaluator_engine(i, nullptr); }},
      {{"cpp", "the stages compiled to C++ by the host compiler, on the interpreter's renderer",
        EngineKind::kEvaluator, false},
       [](const EngineInfo& i, const EngineOptions&) { return make_evaluator_engine(i, &codegen::cpp_engine()); }},
      {{"mesa-llvmpipe", "Mesa's llvmpipe through OSMesa (mediump in fp16, 8-bit texture filtering)", EngineKind::kGl,
        true},
       [](const EngineInfo& i, const EngineOptions& o) {
         return make_gl_engine(i, mesa_options(o, Driver::kLlvmpipe, false));
       }},
      {{"mesa-llvmpipe-exact", "llvmpipe with fp16 lowering and fixed-point texture filtering switched off",
        EngineKind::kGl, true},
       [](const EngineInfo& i, const EngineOptions& o) {
         return make_gl_engine(i, mesa_options(o, Driver::kLlvmpipe, true));
       }},
      {{"mesa-softpipe", "Mesa's softpipe through OSMesa (binary32 throughout)", EngineKind::kGl, true},
       [](const EngineInfo& i, const EngineOptions& o) {
         return make_gl_engine(i, mesa_options(o, Driver::kSoftpipe, false));
       }},
      {{"phong", "analytic Phong in double on the interpreter's interpolated inputs", EngineKind::kOracle, true},
       [](const EngineInfo& i, const EngineOptions&) { return make_phong_engine(i); }},
      {{"phong-raycast", "analytic Phong in double on ray-cast analytic surfaces", EngineKind::kOracle, true},
       [](const EngineInfo& i, const EngineOptions&) { return make_phong_raycast_engine(i); }},
      {{"texture-reference",
        "exact double-precision texture lookups on the interpreter's inputs (texture case files)",
        EngineKind::kOracle, true},
       [](const EngineInfo& i, const EngineOptions&) { return make_texture_reference_engine(i); }},
  };
  return table;
}

const Row* find_row(std::string_view name) {
  for (const Row& r : rows())
    if (r.info.name == name) return &r;
  return nullptr;
}

}  // namespace

const std::vector<EngineInfo>& all_engines() {
  static const std::vector<EngineInfo> infos = [] {
    std::vector<EngineInfo> v;
    for (const Row& r : rows()) v.push_back(r.info);
    return v;
  }();
  return infos;
}

const EngineInfo* find_engine(std::string_view name) {
  for (const EngineInfo& e : all_engines())
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> engine_names(const std::function<bool(const EngineInfo&)>& keep) {
  std::vector<std::string> names;
  for (const EngineInfo& e : all_engines())
    if (!keep || keep(e)) names.push_back(e.name);
  return names;
}

std::string engine_list(const std::function<bool(const EngineInfo&)>& keep) {
  std::string s;
  for (const std::string& n : engine_names(keep)) s += (s.empty() ? "" : ", ") + n;
  return s;
}

bool check_engine_name(std::string_view name, const std::function<bool(const EngineInfo&)>& keep, std::string* error) {
  const EngineInfo* e = find_engine(name);
  if (e && (!keep || keep(*e))) return true;
  *error = "unknown engine '" + std::string(name) + "' (known: " + engine_list(keep) + ")";
  return false;
}

std::unique_ptr<Engine> make_engine(std::string_view name, const EngineOptions& options, std::string* error) {
  const Row* r = find_row(name);
  if (!r) {
    check_engine_name(name, {}, error);
    return nullptr;
  }
  return r->make(r->info, options);
}

bool evaluator_kernels(std::string_view name, const interp::KernelProvider** out, std::string* error) {
  if (!check_engine_name(name, is_evaluator, error)) return false;
  std::unique_ptr<Engine> e = make_engine(name, EngineOptions{}, error);
  *out = e->kernels();
  return true;
}

}  // namespace fragcheck::engines
