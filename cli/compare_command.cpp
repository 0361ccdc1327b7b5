// `fragcheck compare` (compare_command.h). Engines come from the registry; the table, the
// cross-comparison of the interpreter, report.json, the images and the plot are written here.
#include "cli/compare_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/text_file.h"
#include "cli/commands.h"
#include "cli/output.h"
#include "cli/precision_option.h"
#include "cli/progress.h"
#include "compare/heatmap.h"
#include "compare/metrics.h"
#include "compare/plot.h"
#include "engines/registry.h"
#include "engines/run_engines.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "spec_check/pixel_bounds.h"
#include "spec_check/verdict.h"

namespace fragcheck::cli {

namespace fs = std::filesystem;
using nlohmann::json;
using engines::Engine;
using engines::EngineRun;

namespace {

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

uint64_t triangle_count(const scene::Scene& s) {
  return s.indices.empty() ? s.vertex_count / 3 : s.indices.size() / 3;
}

std::string over_text(const compare::CompareReport& c) {
  return std::to_string(c.over_tolerance) + " (" + fmt("%.2f", 100.0 * c.fraction_over) + "%)";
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
      // The RMSE is over the finite channels: NaN ones are said, not averaged away.
      if (row.report.nan_channels) rmse += "+NaN";
      steps = std::to_string(row.report.max_rgba8_steps);
      over = over_text(row.report);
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
  if (!r.findings.empty()) {
    j["findings"] = json::array();
    for (const Diagnostic& d : r.findings) j["findings"].push_back(d.str());
  }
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
  return compare::write_heatmap((fs::path(dir) / (row.run.name + "_diff.png")).string(), row.run.image, ref->image,
                                tol, error);
}

/// The engines to run: the ones asked for (each made through the registry, which refuses an
/// unknown name), else every engine of the default set that applies to the scene; the
/// reference is added when it is not among them. Empty with `error` for an unknown name.
std::vector<std::unique_ptr<Engine>> make_engines(const CompareOptions& opts, const engines::EngineInput& in,
                                                  std::string* against, std::string* error) {
  engines::EngineOptions eo;
  eo.mesa_timeout_s = opts.mesa_timeout_s;
  std::vector<std::unique_ptr<Engine>> made;
  auto has = [&made](const std::string& name) {
    return std::any_of(made.begin(), made.end(), [&](const auto& e) { return e->name() == name; });
  };
  auto add = [&](const std::string& name) {
    std::unique_ptr<Engine> e = engines::make_engine(name, eo, error);
    if (!e) return false;
    made.push_back(std::move(e));
    return true;
  };
  if (opts.engines.empty()) {
    for (const engines::EngineInfo& info : engines::all_engines()) {
      if (!info.in_default_set) continue;
      std::unique_ptr<Engine> e = engines::make_engine(info.name, eo, error);
      std::string why;
      if (e->applies(in, &why)) made.push_back(std::move(e));
    }
  } else {
    for (const std::string& n : opts.engines)
      if (!add(n)) return {};
  }
  *against = opts.against;
  if (against->empty()) {
    for (const char* pick : {"phong", "mesa-softpipe"})
      if (has(pick)) {
        *against = pick;
        break;
      }
    if (against->empty() && !made.empty()) *against = made.front()->name();
  }
  // "interp@fp64" is a --precisions row, made after these engines; its engine must be here.
  std::string base = against->substr(0, against->find('@'));
  if (base != *against) {
    std::optional<ir::PrecisionPolicy> p = ir::parse_precision_policy(against->substr(base.size() + 1));
    bool listed = p && std::find(opts.precisions.begin(), opts.precisions.end(), *p) != opts.precisions.end();
    if (!listed) {
      *error = "--against " + *against + ": the precision after '@' must be one of --precisions";
      return {};
    }
  }
  if (!has(base) && !add(base)) return {};
  return made;
}

/// The --precisions rows: every evaluator engine again on the scene compiled at each policy,
/// named "<engine>@<policy>". False (diagnostics printed) when the scene does not prepare.
bool run_precision_rows(const CompareOptions& opts, const scene::Scene& base,
                        const std::vector<std::unique_ptr<Engine>>& engines, std::vector<Row>* rows) {
  bool ok = true;
  for (ir::PrecisionPolicy p : opts.precisions) {
    scene::Scene scene = base;
    scene.precision = p;
    scene::PreparedScene prepared;
    Diagnostics diags;
    bool prepared_ok = scene::prepare_scene(scene, &prepared, &diags);
    print_diagnostics(diags);
    if (!prepared_ok) {
      ok = false;
      continue;
    }
    engines::EngineInput in{scene, prepared, opts.threads};
    std::vector<Engine*> evaluators;
    for (const auto& e : engines)
      if (e->info().kind == engines::EngineKind::kEvaluator) evaluators.push_back(e.get());
    for (EngineRun& r : engines::run_engines(evaluators, in)) {
      if (!r.ok) ok = false;
      r.name += std::string("@") + ir::precision_policy_name(p);
      Row row;
      row.run = std::move(r);
      rows->push_back(std::move(row));
    }
  }
  return ok;
}

std::vector<Engine*> pointers(const std::vector<std::unique_ptr<Engine>>& engines) {
  std::vector<Engine*> p;
  for (const auto& e : engines) p.push_back(e.get());
  return p;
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

/// One tessellation of the sweep: the scene re-loaded with geometry.tessellation set (and
/// explicit segment counts dropped), rendered by each engine that tessellates, each compared
/// with `ref`. False (diagnostics printed) when the re-loaded scene is bad.
bool sweep_step(const scene::Scene& base, int n, const CompareOptions& opts,
                const std::vector<std::unique_ptr<Engine>>& engines, const EngineRun& ref,
                const compare::Tolerance& tol, json* rows, std::vector<compare::PlotPoint>* plot, int* status) {
  json j = base.raw;
  json& g = j["geometry"];
  g["tessellation"] = n;
  for (const char* k : {"slices", "stacks", "ring_segments", "tube_segments"}) g.erase(k);
  scene::Scene scene;
  Diagnostics d;
  scene::PreparedScene p;
  if (!scene::load_scene_json(base.path, base.text, j, &scene, &d) || !scene::prepare_scene(scene, &p, &d)) {
    print_diagnostics(d);
    return false;
  }
  const uint64_t triangles = triangle_count(scene);
  engines::EngineInput in{scene, p, opts.threads};
  for (const auto& e : engines) {
    // The oracles evaluate analytic models, not the tessellated mesh: nothing to sweep.
    if (e->info().kind == engines::EngineKind::kOracle) continue;
    EngineRun r = engines::run_engines({e.get()}, in).front();
    if (!r.ok) {
      std::printf("%-6d %-20s FAILED: %s\n", n, e->name().c_str(), r.error.substr(0, r.error.find('\n')).c_str());
      *status = 1;
      continue;
    }
    compare::CompareReport c = compare::compare_images(r.image, ref.image, tol);
    std::printf("%-6d %-20s %10llu %10.2f %10s %10s %6d %12s %8llu\n", n, e->name().c_str(),
                (unsigned long long)triangles, r.render_ms, fmt_error(c.max_abs).c_str(), fmt_error(c.rmse).c_str(),
                c.max_rgba8_steps, over_text(c).c_str(), (unsigned long long)(c.only_test + c.only_reference));
    rows->push_back({{"tessellation", n}, {"engine", e->name()}, {"triangles", triangles},
                     {"render_ms", r.render_ms}, {"against_phong_raycast", compare::to_json(c)}});
    plot->push_back({e->name() + " N=" + std::to_string(n), r.render_ms, c.rmse});
  }
  return true;
}

/// The tessellation sweep: every value against the ray-cast analytic surface, which does not
/// depend on the tessellation.
int run_sweep(const scene::Scene& base, const CompareOptions& opts, const std::vector<std::unique_ptr<Engine>>& engines,
              json* report, std::vector<compare::PlotPoint>* plot) {
  std::vector<int> values;
  std::string why;
  if (!parse_sweep(opts.sweep, &values, &why)) {
    std::fprintf(stderr, "fragcheck compare: %s\n", why.c_str());
    return 1;
  }
  std::unique_ptr<Engine> raycast = engines::make_engine("phong-raycast", {}, &why);
  Diagnostics diags;
  scene::PreparedScene prepared;
  if (!scene::prepare_scene(base, &prepared, &diags)) {
    print_diagnostics(diags);
    return 1;
  }
  engines::EngineInput in{base, prepared, opts.threads};
  if (!raycast->applies(in, &why)) {
    std::fprintf(stderr, "%s: error: --sweep compares with the ray-cast Phong oracle, which does not apply: %s\n",
                 base.path.c_str(), why.c_str());
    return 1;
  }
  EngineRun ref = raycast->run(in);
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
  Progress progress("tessellations", values.size());
  for (int n : values) {
    progress.clear();  // the rows of this tessellation go to the terminal too
    if (!sweep_step(base, n, opts, engines, ref, tol, &rows, plot, &status)) return 1;
    std::fflush(stdout);
    progress.step("tessellation " + std::to_string(n));
  }
  (*report)["sweep"] = {{"parameter", "tessellation"}, {"reference", "phong-raycast"}, {"rows", rows}};
  return status;
}

/// The interpreter is what fragcheck checks: how it agrees with every other engine, printed
/// and returned for the report.
json print_interp_against_each(const std::vector<Row>& rows, const std::string& against,
                               const compare::Tolerance& tol) {
  json cross = json::array();
  const Row* interp_row = nullptr;
  for (const Row& r : rows)
    if (r.run.name == "interp" && r.run.ok) interp_row = &r;
  if (!interp_row) return cross;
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
  return cross;
}

/// --tolerance spec: every engine's pixels against the precision tables' bounds, printed and
/// returned for the report. `nonconformant` is set when some engine has a pixel outside.
json print_spec_verdicts(const scene::Scene& scene, const std::vector<Row>& rows, const CompareOptions& opts,
                         bool* nonconformant, bool* failed) {
  const int threads = opts.threads;
  spec_check::PixelBounds bounds;
  std::string error;
  if (!spec_check::compute_pixel_bounds(scene, threads, &bounds, &error)) {
    std::fprintf(stderr, "%s: error: no spec bounds: %s\n", scene.path.c_str(), error.c_str());
    *failed = true;
    return {{"error", error}};
  }
  using spec_check::PixelStatus;
  const size_t bounded = bounds.count(PixelStatus::kBounded), unbounded = bounds.count(PixelStatus::kUnbounded),
               edge = bounds.count(PixelStatus::kEdge);
  std::printf("\nagainst the spec's bounds (GLSL ES precision tables, interval evaluation; %.0f ms)\n",
              bounds.evaluate_ms);
  // How tight the bounds are: the allowed RGBA8 values per channel, on average and at most.
  double width_sum = 0;
  int width_max = 0;
  for (size_t p = 0; p < bounds.status.size(); ++p)
    if (bounds.status[p] == PixelStatus::kBounded)
      for (int k = 0; k < bounds.channels; ++k) {
        const int w = bounds.hi[p * 4 + size_t(k)] - bounds.lo[p * 4 + size_t(k)] + 1;
        width_sum += w;
        width_max = std::max(width_max, w);
      }
  const double width_mean = bounded ? width_sum / double(bounded * size_t(bounds.channels)) : 0.0;
  std::printf("%zu pixel(s) covered: %zu bounded (%.2f allowed RGBA8 values per channel on average, %d at most), "
              "%zu unbounded, %zu edge (not judged)\n",
              bounded + unbounded + edge, bounded, width_mean, width_max, unbounded, edge);
  // Why bounds blew up, most frequent first.
  std::vector<std::pair<size_t, size_t>> why(bounds.reasons.size());
  for (size_t k = 0; k < why.size(); ++k) why[k] = {0, k};
  for (size_t p = 0; p < bounds.status.size(); ++p)
    if (bounds.status[p] == PixelStatus::kUnbounded) why[bounds.reason[p]].first++;
  std::sort(why.begin(), why.end(), [](auto& a, auto& b) { return a.first > b.first; });
  json reasons = json::array();
  for (size_t k = 0; k < why.size(); ++k) {
    if (k < 5) std::printf("  unbounded at %zu px: %s\n", why[k].first, bounds.reasons[why[k].second].c_str());
    reasons.push_back({{"pixels", why[k].first}, {"why", bounds.reasons[why[k].second]}});
  }
  std::printf("%-20s %10s %10s %10s %10s %8s %10s  %s\n", "engine", "judged px", "inside", "outside", "unbounded",
              "edge", "cover diff", "verdict");
  json engines_json = json::array();
  for (const Row& r : rows) {
    if (!r.run.ok) continue;
    std::vector<spec_check::PixelVerdict> map;
    const spec_check::EngineVerdict v = spec_check::judge(bounds, r.run.image, opts.out_dir.empty() ? nullptr : &map);
    if (!opts.out_dir.empty() && !map.empty()) {
      // Where each verdict fell: the per-pixel answer, unbounded pixels included.
      std::error_code ec;
      fs::create_directories(opts.out_dir, ec);
      std::string err;
      if (!compare::write_rgb_image((fs::path(opts.out_dir) / (r.run.name + "_spec.png")).string(), bounds.width,
                                    bounds.height, spec_check::verdict_map_rgb(map), &err)) {
        std::fprintf(stderr, "fragcheck compare: %s\n", err.c_str());
        *failed = true;
      }
    }
    const char* verdict = v.judged == 0 ? "no verdict (nothing bounded)" : v.conformant() ? "conformant" : "NON-CONFORMANT";
    if (v.judged && !v.conformant()) *nonconformant = true;
    std::printf("%-20s %10llu %10llu %10llu %10llu %8llu %10llu  %s\n", r.run.name.c_str(),
                (unsigned long long)v.judged, (unsigned long long)v.inside, (unsigned long long)v.outside,
                (unsigned long long)v.unbounded, (unsigned long long)v.edge, (unsigned long long)v.coverage_differs,
                verdict);
    json outside = json::array();
    for (const spec_check::OutsidePixel& o : v.first_outside) {
      if (outside.size() < 3)
        std::printf("  %s: pixel (%d, %d) channel %c: %d, allowed %d..%d\n", r.run.name.c_str(), o.x, o.y,
                    "RGBA"[o.channel], o.value, o.lo, o.hi);
      outside.push_back({{"x", o.x}, {"y", o.y}, {"channel", o.channel}, {"value", o.value}, {"lo", o.lo}, {"hi", o.hi}});
    }
    engines_json.push_back({{"engine", r.run.name},
                            {"judged", v.judged},
                            {"inside", v.inside},
                            {"outside", v.outside},
                            {"unbounded", v.unbounded},
                            {"edge", v.edge},
                            {"coverage_differs", v.coverage_differs},
                            {"verdict", v.judged == 0 ? "none" : v.conformant() ? "conformant" : "non-conformant"},
                            {"first_outside", outside}});
  }
  return {{"bounded_pixels", bounded},
          {"allowed_values_mean", width_mean},
          {"allowed_values_max", width_max},
          {"unbounded_pixels", unbounded},
          {"edge_pixels", edge},
          {"unbounded_reasons", reasons},
          {"evaluate_ms", bounds.evaluate_ms},
          {"engines", engines_json}};
}

/// report.json, the side-by-side and heat-map images of every engine, error_vs_time.svg.
bool write_outputs(const CompareOptions& opts, const std::vector<Row>& rows, const Row* ref,
                   const compare::Tolerance& tol, const json& report, const std::vector<compare::PlotPoint>& plot,
                   const std::string& against, std::string* err) {
  std::error_code ec;
  fs::create_directories(opts.out_dir, ec);
  if (ec) {
    *err = "cannot create " + opts.out_dir + ": " + ec.message();
    return false;
  }
  for (const Row& r : rows)
    if (!write_engine_images(opts.out_dir, r, ref && ref->run.ok ? &ref->run : nullptr, tol, err)) return false;
  if (!write_text_file((fs::path(opts.out_dir) / "report.json").string(), report.dump(2) + "\n", err)) return false;
  std::string title = opts.sweep.empty() ? "error against run time (RMSE vs " + against + ")"
                                         : "tessellation sweep: RMSE vs phong-raycast against render time";
  return write_text_file(
      (fs::path(opts.out_dir) / "error_vs_time.svg").string(),
      compare::error_time_svg(plot, title, opts.sweep.empty() ? "total time (ms)" : "render time (ms)", "RMSE"), err);
}

}  // namespace

int run_compare_command(const CompareOptions& opts) {
  scene::Scene scene;
  Diagnostics diags;
  if (!scene::load_scene(opts.scene, &scene, &diags)) {
    print_diagnostics(diags);
    return 1;
  }
  if (opts.precision) scene.precision = *opts.precision;
  scene.ub = opts.ub;
  scene::PreparedScene prepared;
  bool prepared_ok = scene::prepare_scene(scene, &prepared, &diags);
  print_diagnostics(diags);
  if (!prepared_ok) {
    // Every engine here needs the program's types (uniform leaves, live samplers), so a
    // scene the front end rejects runs on none of them.
    std::fprintf(stderr, "%s: error: the scene could not be prepared; no engine ran\n", scene.path.c_str());
    return 1;
  }
  engines::EngineInput in{scene, prepared, opts.threads};
  std::string against, error;
  std::vector<std::unique_ptr<Engine>> engines = make_engines(opts, in, &against, &error);
  if (engines.empty()) {
    std::fprintf(stderr, "fragcheck compare: %s\n", error.c_str());
    return 1;
  }
  compare::Tolerance tol = tolerance_of(scene);
  std::vector<Row> rows;
  int status = 0;
  for (EngineRun& r : engines::run_engines(pointers(engines), in)) {
    if (!r.ok) status = 1;
    Row row;
    row.run = std::move(r);
    rows.push_back(std::move(row));
  }
  if (!run_precision_rows(opts, scene, engines, &rows)) status = 1;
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
              (unsigned long long)triangle_count(scene));
  print_table(rows, against, tol);
  if (ref && !ref->run.ok) std::printf("the reference %s failed, so nothing was compared\n", against.c_str());
  json cross = print_interp_against_each(rows, against, tol);
  for (const Row& r : rows)
    if (!r.run.ok) std::fprintf(stderr, "%s: %s\n", r.run.name.c_str(), r.run.error.c_str());
  {
    // Findings are the shader's, not the engine's: each place once (interp and cpp agree).
    std::set<std::string> seen;
    for (const Row& r : rows)
      for (const Diagnostic& d : r.run.findings)
        if (seen.insert(d.str()).second) std::fprintf(stderr, "%s\n", d.str().c_str());
  }

  json spec;
  if (opts.tolerance == "spec") {
    bool nonconformant = false, failed = false;
    spec = print_spec_verdicts(scene, rows, opts, &nonconformant, &failed);
    if (failed || (opts.strict && nonconformant)) status = 1;
  }

  json report = {{"scene", scene.path},
                 {"width", scene.width},
                 {"height", scene.height},
                 {"against", against},
                 {"precision", ir::precision_policy_name(scene.precision)},
                 {"tolerance", {{"rgba8_steps", tol.rgba8_steps}, {"abs", tol.abs}, {"channels", tol.channels}}},
                 {"engines", json::array()},
                 {"interp_against", cross}};
  if (!spec.is_null()) report["spec_bounds"] = spec;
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
    std::string err;
    if (!write_outputs(opts, rows, ref, tol, report, plot, against, &err)) {
      std::fprintf(stderr, "fragcheck compare: %s\n", err.c_str());
      return 1;
    }
    std::printf("wrote %s/report.json, error_vs_time.svg and images\n", opts.out_dir.c_str());
  }
  return status;
}

Command add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  auto engines_csv = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("compare", "render a scene on several engines and compare them");
  cmd->add_option("scene", o->scene, "scene JSON file")->required();
  cmd->add_option("--engines", *engines_csv,
                  "comma-separated: " + engines::engine_list() + " (default: all that apply, cpp excepted)");
  cmd->add_option("--against", o->against, "reference engine (default: phong, else mesa-softpipe)");
  cmd->add_option("--out", o->out_dir, "directory for images, report.json and error_vs_time.svg");
  cmd->add_option("--threads", o->threads, "interpreter threads (0 = one per core)");
  cmd->add_option("--sweep", o->sweep, "tessellation=8,16,32,...: error against cost per tessellation");
  cmd->add_option("--mesa-timeout", o->mesa_timeout_s, "seconds before a Mesa render is killed");
  cmd->add_flag("--strict", o->strict, "exit 1 when an engine exceeds the tolerance (or, with --tolerance spec, is not conformant)");
  cmd->add_option("--tolerance", o->tolerance,
                  "scene: the scene file's tolerance against --against; spec: also judge every engine per pixel "
                  "against the GLSL ES precision tables' bounds")
      ->check(CLI::IsMember({"scene", "spec"}));
  add_precision_option(cmd, &o->precision);
  add_precisions_option(cmd, &o->precisions);
  add_ub_option(cmd, &o->ub);
  return {cmd, [o, engines_csv] {
            std::stringstream ss(*engines_csv);
            for (std::string e; std::getline(ss, e, ',');)
              if (!e.empty()) o->engines.push_back(e);
            return run_compare_command(*o);
          }};
}

}  // namespace fragcheck::cli
