// Differential (differential.h).
#include "fuzz_diff/differential.h"

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/text_file.h"
#include "engines/registry.h"
#include "engines/run_engines.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "spec_check/pixel_bounds.h"
#include "spec_check/verdict.h"

namespace fragcheck::fuzz_diff {

Differential::Differential(const std::vector<std::string>& names, std::string work_dir, double mesa_timeout_s)
    : work_dir_(std::move(work_dir)) {
  engines::EngineOptions eo;
  eo.mesa_timeout_s = mesa_timeout_s;
  for (const std::string& n : names) {
    std::string why;
    std::unique_ptr<engines::Engine> e = engines::make_engine(n, eo, &why);
    if (!e) {
      error_ = why;
      return;
    }
    engines_.push_back(std::move(e));
  }
  std::error_code ec;
  std::filesystem::create_directories(work_dir_, ec);
}

Differential::~Differential() = default;

bool Differential::ok(std::string* error) const {
  if (!error_.empty()) *error = error_;
  return error_.empty() && !engines_.empty();
}

Outcome Differential::run(const ShaderProgram& p) {
  Outcome out;
  namespace fs = std::filesystem;
  const fs::path dir(work_dir_);
  std::string err;
  nlohmann::json uniforms = nlohmann::json::object();
  for (const Uniform& u : p.uniforms) {
    if (u.values.size() == 1) uniforms[u.name] = u.values[0];
    else uniforms[u.name] = u.values;
  }
  const nlohmann::json scene_json = {{"width", 16},
                                     {"height", 16},
                                     {"vertex_shader", "fuzz.vert"},
                                     {"fragment_shader", "fuzz.frag"},
                                     {"geometry", {{"type", "fullscreen_quad"}}},
                                     {"uniforms", uniforms}};
  if (!write_text_file((dir / "fuzz.vert").string(), print_vertex(p.version), &err) ||
      !write_text_file((dir / "fuzz.frag").string(), print_fragment(p), &err) ||
      !write_text_file((dir / "scene.json").string(), scene_json.dump(2) + "\n", &err)) {
    out.disagreement = true;
    out.kind = "harness";
    out.detail = err;
    return out;
  }
  scene::Scene scene;
  Diagnostics diags;
  scene::PreparedScene prepared;
  if (!scene::load_scene((dir / "scene.json").string(), &scene, &diags) ||
      !scene::prepare_scene(scene, &prepared, &diags)) {
    out.disagreement = true;
    // The first error's message names the failure, so that reduction keeps this failure and
    // not any compile error its edits cause.
    out.kind = "fragcheck failed";
    for (const Diagnostic& d : diags)
      if (d.severity == Severity::kError) {
        out.kind += ": " + d.message;
        break;
      }
    out.detail = format_diagnostics(diags);
    return out;
  }
  std::vector<engines::Engine*> list;
  for (auto& e : engines_) list.push_back(e.get());
  engines::EngineInput in{scene, prepared, 1};
  std::vector<engines::EngineRun> runs = engines::run_engines(list, in);
  spec_check::PixelBounds bounds;
  std::string bounds_error;
  const bool bounded = spec_check::compute_pixel_bounds(scene, 1, &bounds, &bounds_error);
  std::ostringstream detail;
  for (const engines::EngineRun& r : runs) {
    if (!r.ok) {
      if (!out.disagreement) out.kind = r.name + " failed";
      out.disagreement = true;
      detail << r.name << ": " << r.error << "\n";
      continue;
    }
    if (!bounded) continue;
    const spec_check::EngineVerdict v = spec_check::judge(bounds, r.image);
    out.judged = out.judged || v.judged > 0;
    if (v.outside == 0) continue;
    if (!out.disagreement) out.kind = r.name + " outside";
    out.disagreement = true;
    detail << r.name << ": " << v.outside << " of " << v.judged << " judged pixels outside the spec's bounds";
    for (const spec_check::OutsidePixel& o : v.first_outside)
      detail << "; (" << o.x << ", " << o.y << ") " << "RGBA"[o.channel] << " = " << int(o.value) << ", allowed "
             << int(o.lo) << ".." << int(o.hi);
    detail << "\n";
  }
  if (!bounded) detail << "no bounds: " << bounds_error << "\n";
  out.detail = detail.str();
  return out;
}

}  // namespace fragcheck::fuzz_diff
