#include "harness/compare_command.h"

#include "codegen/cpp_engine.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compare/heatmap.h"
#include "compare/metrics.h"
#include "harness/engines.h"
#include "base/text_file.h"
#include "compare/plot.h"
#include "scene/scene.h"
#include "scene/fields.h"
#include "reference/mesa/osmesa_renderer.h"

namespace fragcheck::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void print_diags(const Diagnostics& d) {
  for (const Diagnostic& x : d) std::fprintf(stderr, "%s\n", x.str().c_str());
}

bool is_mesa(const std::string& e) { return e.rfind("mesa-", 0) == 0; }

std::unique_ptr<reference::GlRenderer> make_mesa(const std::string& engine, double timeout_s) {
  reference::OsmesaOptions o;
  o.driver = engine.find("softpipe") != std::string::npos ? reference::OsmesaOptions::Driver::kSoftpipe
                                                           : reference::OsmesaOptions::Driver::kLlvmpipe;
  o.exact = engine.size() > 6 && engine.substr(engine.size() - 6) == "-exact";
  o.timeout_seconds = timeout_s;
  return reference::make_osmesa_renderer(o);
}

/// One engine's run on a prepared scene. `capture` is filled by the interpreter when the
/// Phong oracle's mode a needs its inputs; the oracle runs after it.
EngineRun run_engine(const std::string& engine, const scene::Scene& scene, const scene::PreparedScene& prepared,
                     const CompareOptions& opts, interp::FragmentCapture* capture, bool* captured) {
  if (engine == "interp") {
    EngineRun r = run_interpreter(scene, prepared, opts.threads, capture);
    *captured = capture && !capture->covered.empty();
    return r;
  }
  if (engine == "cpp") return run_interpreter(scene, prepared, opts.threads, nullptr, &codegen::cpp_engine());
  if (is_mesa(engine)) {
    auto renderer = make_mesa(engine, opts.mesa_timeout_s);
    return run_gl(*renderer, scene, prepared);
  }
  if (engine == "phong") {
    std::string why;
    if (!phong_inputs_read(prepared, scene, &why)) {
      EngineRun fail;
      fail.name = engine;
      fail.error = why;
      return fail;
    }
    if (!*captured) {
      // The interpreter was not asked to run: draw once for its inputs.
      EngineRun r = run_interpreter(scene, prepared, opts.threads, capture);
      *captured = r.ok && !capture->covered.empty();
      if (!*captured) {
        EngineRun fail;
        fail.name = engine;
        fail.error = "the interpreter produced no inputs for the oracle: " + r.error;
        return fail;
      }
    }
    return run_phong_interpolated(scene, prepared, *capture);
  }
  return run_phong_raycast(scene, prepared);
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string fmt_error(double v) {
  if (std::isinf(v)) return "inf";
  if (std::isnan(v)) return "nan";
  if (v == 0) return "0";
  return fmt("%.3g", v);
}

struct Row {
  EngineRun run;
  bool compared = false;
  compare::CompareReport report;
};

double mpixels(const EngineRun& r) {
  return r.render_ms > 0 ? double(r.image.width) * r.image.height / (r.render_ms * 1000.0) : 0.0;
}

void print_table(const std::vector<Row>& rows, const std::string& against, const compare::Tolerance& tol) {
  std::printf("%-20s %9s %9s %9s %9s %9s %10s %10s %6s %12s\n", "engine", "setup ms", "compile", "render",
              "readback", "Mpix/s", "max abs", "RMSE", "steps", "over tol");
  for (const Row& row : rows) {
    const EngineRun& r = row.run;
    if (!r.ok) {
      std::printf("%-20s FAILED: %s\n", r.name.c_str(), r.error.substr(0, r.error.find('\n')).c_str());
      continue;
    }
    std::string over = "-", maxabs = "-", rmse = "-", steps = "-";
    if (r.name == against) {
      over = "reference";
    } else if (row.compared) {
      maxabs = fmt_error(row.report.max_abs);
      rmse = fmt_error(row.report.rmse);
      steps = std::to_string(row.report.max_rgba8_steps);
      over = std::to_string(row.report.over_tolerance) + " (" + fmt("%.2f", 100.0 * row.report.fraction_over) + "%)";
    }
    std::printf("%-20s %9.2f %9.2f %9.2f %9.2f %9.1f %10s %10s %6s %12s\n", r.name.c_str(), r.setup_ms,
                r.compile_ms, r.render_ms, r.readback_ms, mpixels(r), maxabs.c_str(), rmse.c_str(), steps.c_str(),
                over.c_str());
  }
  std::printf("errors against %s; tolerance %d RGBA8 step(s)%s over %d channel(s)\n", against.c_str(),
              tol.rgba8_steps, tol.abs >= 0 ? (", abs " + fmt_error(tol.abs)).c_str() : "", tol.channels);
}

json run_json(const Row& row) {
  const EngineRun& r = row.run;
  json j = {{"engine", r.name}, {"detail", r.detail}, {"ok", r.ok}};
  if (!r.ok) j["error"] = r.error;
  j["times_ms"] = {{"setup", r.setup_ms}, {"compile", r.compile_ms}, {"render", r.render_ms},
                   {"readback", r.readback_ms}, {"total", r.total_ms}};
  j["mpixels_per_s"] = mpixels(r);
  if (row.compared) j["against_reference"] = compare::to_json(row.report);
  return j;
}

compare::Tolerance tolerance_of(const scene::Scene& s) {
  compare::Tolerance t;
  t.rgba8_steps = s.tolerance.rgba8_steps;
  t.abs = s.tolerance.abs;
  t.channels = s.tolerance.channels;
  return t;
}

bool write_engine_images(const std::string& dir, const Row& row, const EngineRun* ref, const compare::Tolerance& tol,
                         std::string* error) {
  if (!row.run.ok || !ref || ref == &row.run) return true;
  if (!compare::write_side_by_side((fs::path(dir) / (row.run.name + "_side_by_side.png")).string(), row.run.image,
                          ref->image, tol, error))
    return false;
  if (!compare::write_heatmap((fs::path(dir) / (row.run.name + "_diff.png")).string(), row.run.image, ref->image, tol, error))
    return false;
  return true;
}

/// Engines that apply to the scene, in table order.
std::vector<std::string> default_engines(const scene::Scene& scene, const scene::PreparedScene& prepared) {
  std::vector<std::string> e = {"interp", "mesa-llvmpipe", "mesa-llvmpipe-exact", "mesa-softpipe"};
  std::string why;
  if (phong_applies(scene, false, &why) && phong_inputs_read(prepared, scene, &why)) e.push_back("phong");
  if (phong_applies(scene, true, &why)) e.push_back("phong-raycast");
  return e;
}

bool parse_sweep(const std::string& text, std::vector<int>* values, std::string* why) {
  const std::string key = "tessellation=";
  if (text.rfind(key, 0) != 0) {
    *why = "--sweep takes tessellation=N,N,... (the only swept parameter)";
    return false;
  }
  std::stringstream s(text.substr(key.size()));
  std::string item;
  while (std::getline(s, item, ',')) {
    char* end = nullptr;
    long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end || v < 3 || v > 4096) {
      *why = "--sweep: '" + item + "' is not a tessellation in 3..4096";
      return false;
    }
    values->push_back(int(v));
  }
  if (values->empty() || values->size() > 32) {
    *why = "--sweep needs 1 to 32 values";
    return false;
  }
  return true;
}

/// The tessellation sweep: each value re-loads the scene with geometry.tessellation set (and
/// explicit segment counts dropped), renders with the engines and compares each with the
/// ray-cast analytic surface, which does not depend on the tessellation.
int run_sweep(const scene::Scene& base, const CompareOptions& opts, const std::vector<std::string>& engines, json* report,
              std::vector<compare::PlotPoint>* plot) {
  std::vector<int> values;
  std::string why;
  if (!parse_sweep(opts.sweep, &values, &why)) {
    std::fprintf(stderr, "fragcheck compare: %s\n", why.c_str());
    return 1;
  }
  if (!phong_applies(base, true, &why)) {
    std::fprintf(stderr, "%s: error: --sweep compares with the ray-cast Phong oracle, which does not apply: %s\n",
                 base.path.c_str(), why.c_str());
    return 1;
  }
  Diagnostics diags;
  scene::PreparedScene prepared;
  if (!scene::prepare_scene(base, &prepared, &diags)) {
    print_diags(diags);
    return 1;
  }
  EngineRun ref = run_phong_raycast(base, prepared);
  if (!ref.ok) {
    std::fprintf(stderr, "phong-raycast: %s\n", ref.error.c_str());
    return 1;
  }
  compare::Tolerance tol = tolerance_of(base);
  std::printf("\ntessellation sweep against phong-raycast (%.2f ms)\n", ref.render_ms);
  std::printf("%-6s %-20s %10s %10s %10s %10s %6s %12s %8s\n", "N", "engine", "triangles", "render ms", "max abs",
              "RMSE", "steps", "over tol", "edge px");
  json rows = json::array();
  int status = 0;
  for (int n : values) {
    json j = base.raw;
    json& g = j["geometry"];
    g["tessellation"] = n;
    for (const char* k : {"slices", "stacks", "ring_segments", "tube_segments"}) g.erase(k);
    scene::Scene scene;
    Diagnostics d;
    if (!scene::load_scene_json(base.path, base.text, j, &scene, &d)) {
      print_diags(d);
      return 1;
    }
    scene::PreparedScene p;
    if (!scene::prepare_scene(scene, &p, &d)) {
      print_diags(d);
      return 1;
    }
    uint64_t triangles = scene.indices.empty() ? scene.vertex_count / 3 : scene.indices.size() / 3;
    for (const std::string& e : engines) {
      if (e == "phong-raycast" || e == "phong") continue;  // no tessellation in them
      bool captured = false;
      EngineRun r = run_engine(e, scene, p, opts, nullptr, &captured);
      if (!r.ok) {
        std::printf("%-6d %-20s FAILED: %s\n", n, e.c_str(), r.error.substr(0, r.error.find('\n')).c_str());
        status = 1;
        continue;
      }
      compare::CompareReport c = compare::compare_images(r.image, ref.image, tol);
      std::printf("%-6d %-20s %10llu %10.2f %10s %10s %6d %12s %8llu\n", n, e.c_str(), (unsigned long long)triangles,
                  r.render_ms, fmt_error(c.max_abs).c_str(), fmt_error(c.rmse).c_str(), c.max_rgba8_steps,
                  (std::to_string(c.over_tolerance) + " (" + fmt("%.2f", 100.0 * c.fraction_over) + "%)").c_str(),
                  (unsigned long long)(c.only_test + c.only_reference));
      rows.push_back({{"tessellation", n}, {"engine", e}, {"triangles", triangles}, {"render_ms", r.render_ms},
                      {"against_phong_raycast", compare::to_json(c)}});
      plot->push_back({e + " N=" + std::to_string(n), r.render_ms, c.rmse});
    }
  }
  (*report)["sweep"] = {{"parameter", "tessellation"}, {"reference", "phong-raycast"}, {"rows", rows}};
  return status;
}

}  // namespace

const std::vector<std::string>& compare_engine_names() {
  static const std::vector<std::string> names = {"interp",        "cpp",   "mesa-llvmpipe", "mesa-llvmpipe-exact",
                                                 "mesa-softpipe", "phong", "phong-raycast"};
  return names;
}

int run_compare_command(const CompareOptions& opts) {
  scene::Scene scene;
  Diagnostics diags;
  if (!scene::load_scene(opts.scene, &scene, &diags)) {
    print_diags(diags);
    return 1;
  }
  scene::PreparedScene prepared;
  bool prepared_ok = scene::prepare_scene(scene, &prepared, &diags);
  print_diags(diags);
  if (!prepared_ok) {
    // Every engine here needs the program's types (uniform leaves, live samplers), so a
    // scene the front end rejects runs on none of them.
    std::fprintf(stderr, "%s: error: the scene could not be prepared; no engine ran\n", scene.path.c_str());
    return 1;
  }
  std::vector<std::string> engines = opts.engines.empty() ? default_engines(scene, prepared) : opts.engines;
  for (const std::string& e : engines)
    if (std::find(compare_engine_names().begin(), compare_engine_names().end(), e) == compare_engine_names().end()) {
      std::fprintf(stderr, "fragcheck compare: unknown engine '%s'\n", e.c_str());
      return 1;
    }
  std::string against = opts.against;
  if (against.empty()) {
    for (const char* pick : {"phong", "mesa-softpipe"})
      if (std::find(engines.begin(), engines.end(), pick) != engines.end()) {
        against = pick;
        break;
      }
    if (against.empty()) against = engines.front();
  }
  if (std::find(engines.begin(), engines.end(), against) == engines.end()) engines.push_back(against);
  compare::Tolerance tol = tolerance_of(scene);
  interp::FragmentCapture capture;
  capture.inputs = phong_capture_inputs(scene);
  bool wants_capture = std::find(engines.begin(), engines.end(), "phong") != engines.end();
  bool captured = false;
  std::vector<Row> rows;
  int status = 0;
  for (const std::string& e : engines) {
    Row row;
    row.run = run_engine(e, scene, prepared, opts, wants_capture ? &capture : nullptr, &captured);
    if (!row.run.ok) status = 1;
    rows.push_back(std::move(row));
  }
  const Row* ref = nullptr;
  for (const Row& r : rows)
    if (r.run.name == against) ref = &r;
  if (ref && ref->run.ok)
    for (Row& r : rows)
      if (r.run.ok && &r != ref) {
        r.report = compare::compare_images(r.run.image, ref->run.image, tol);
        r.compared = true;
        if (opts.strict && r.report.over_tolerance) status = 1;
      }
  std::printf("%s: %dx%d, %llu triangle(s)\n", scene.path.c_str(), scene.width, scene.height,
              (unsigned long long)(scene.indices.empty() ? scene.vertex_count / 3 : scene.indices.size() / 3));
  print_table(rows, against, tol);
  if (ref && !ref->run.ok) std::printf("the reference %s failed, so nothing was compared\n", against.c_str());

  // The interpreter is what fragcheck checks: say how it agrees with every other engine too.
  json cross = json::array();
  const Row* interp_row = nullptr;
  for (const Row& r : rows)
    if (r.run.name == "interp" && r.run.ok) interp_row = &r;
  if (interp_row) {
    bool header = false;
    for (const Row& r : rows) {
      if (&r == interp_row || !r.run.ok || r.run.name == against) continue;
      if (!header) {
        std::printf("\ninterp against each engine\n%-20s %10s %6s %12s %14s %8s\n", "engine", "max abs", "steps",
                    "within tol", "of covered px", "edge px");
        header = true;
      }
      compare::CompareReport c = compare::compare_images(interp_row->run.image, r.run.image, tol);
      std::printf("%-20s %10s %6d %12llu %13.3f%% %8llu\n", r.run.name.c_str(), fmt_error(c.max_abs).c_str(),
                  c.max_rgba8_steps, (unsigned long long)(c.compared - c.over_tolerance),
                  c.compared ? 100.0 * double(c.compared - c.over_tolerance) / double(c.compared) : 100.0,
                  (unsigned long long)(c.only_test + c.only_reference));
      cross.push_back({{"engine", r.run.name}, {"report", compare::to_json(c)}});
    }
  }
  for (const Row& r : rows)
    if (!r.run.ok) std::fprintf(stderr, "%s: %s\n", r.run.name.c_str(), r.run.error.c_str());

  json report = {{"scene", scene.path},
                 {"width", scene.width},
                 {"height", scene.height},
                 {"against", against},
                 {"tolerance", {{"rgba8_steps", tol.rgba8_steps}, {"abs", tol.abs}, {"channels", tol.channels}}},
                 {"engines", json::array()},
                 {"interp_against", cross}};
  std::vector<compare::PlotPoint> plot;
  for (const Row& r : rows) {
    report["engines"].push_back(run_json(r));
    if (r.run.ok && r.compared) plot.push_back({r.run.name, r.run.total_ms, r.report.rmse});
  }
  if (!opts.sweep.empty()) {
    plot.clear();
    if (run_sweep(scene, opts, engines, &report, &plot)) status = 1;
  }
  if (!opts.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(opts.out_dir, ec);
    std::string err;
    bool ok = !ec;
    if (ec) err = "cannot create " + opts.out_dir + ": " + ec.message();
    for (const Row& r : rows)
      if (ok) ok = write_engine_images(opts.out_dir, r, ref && ref->run.ok ? &ref->run : nullptr, tol, &err);
    if (ok) ok = write_text_file((fs::path(opts.out_dir) / "report.json").string(), report.dump(2) + "\n", &err);
    std::string title = opts.sweep.empty() ? "error against run time (RMSE vs " + against + ")"
                                           : "tessellation sweep: RMSE vs phong-raycast against render time";
    if (ok)
      ok = write_text_file((fs::path(opts.out_dir) / "error_vs_time.svg").string(),
                           compare::error_time_svg(plot, title, opts.sweep.empty() ? "total time (ms)" : "render time (ms)",
                                          "RMSE"),
                           &err);
    if (!ok) {
      std::fprintf(stderr, "fragcheck compare: %s\n", err.c_str());
      return 1;
    }
    std::printf("wrote %s/report.json, error_vs_time.svg and images\n", opts.out_dir.c_str());
  }
  return status;
}

}  // namespace fragcheck::harness
