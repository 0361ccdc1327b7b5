// `fragcheck stability SCENE [--precisions fp16,es-min] [--against fp64] [--json FILE]
// [--out DIR] [--sweep PATH=V1,V2,...] [--strict] [--top N] [--threads N]`: how far a scene's image moves when its shaders run at a
// lower precision, and which source places cause it (docs/precision.md, "The stability report").
//
// Attribution is measured, not modelled: for each place where the policy rounds (the rounding
// ops lower_precision.cpp inserted, by source location, and the reads of each mediump uniform
// or input), the scene is rendered again with only that place rounded and everything else at
// the reference's precision (binary64 against fp64, the default), so the place's inputs are
// exact and the error is its own rounding's. Shares are
// that error against the full policy's; they need not add up to 100% (errors interact).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/text_file.h"
#include "cli/commands.h"
#include "cli/output.h"
#include "cli/precision_option.h"
#include "compare/heatmap.h"
#include "compare/metrics.h"
#include "compare/plot.h"
#include "engines/evaluator_engine.h"
#include "ir/walk.h"
#include "scene/image_io.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"

namespace fragcheck::cli {

namespace {

using nlohmann::json;

struct StabilityOptions {
  std::string scene, json_out, out_dir, sweep;
  std::vector<ir::PrecisionPolicy> precisions;  // empty: fp32, fp16 and es-min, less --against
  std::optional<ir::PrecisionPolicy> against;
  bool strict = false;
  int top = 5;
  int threads = 0;
};

/// A place where a policy rounds: a source location of the fragment stage's rounding ops, or
/// the reads of one mediump/lowp uniform or input (rounded at the stage's entry).
struct Place {
  ir::SourceLoc loc;      // line 0 for an interface variable
  std::string interface;  // its name
  std::string kind;       // "uniform" or "input"
  bool vertex = false;    // a place of the vertex shader (source locations only)
};

/// `interface`: the policy reads mediump/lowp uniforms and inputs rounded (not fp32).
std::vector<Place> rounding_places(const ir::Module& fs, bool interface = true) {
  std::map<uint64_t, ir::SourceLoc> locs;
  const bool vertex = fs.stage == ir::Stage::kVertex;
  ir::for_each_inst(fs.body, [&](const ir::Inst& i) {
    if ((i.op == ir::Op::kFQuantHalf || i.op == ir::Op::kFQuantLowp || i.op == ir::Op::kFQuantSingle || i.op == ir::Op::kSWrap ||
         i.op == ir::Op::kUWrap) &&
        i.loc.line > 0)
      locs.emplace(ir::loc_key(i.loc), i.loc);
  });
  std::vector<Place> out;
  for (const auto& [key, loc] : locs) out.push_back(Place{loc, "", "", vertex});
  if (!interface || vertex) return out;
  for (const auto* list : {&fs.uniforms, &fs.inputs})
    for (const ir::InterfaceVar& v : *list)
      if (v.used && (v.precision == ir::Precision::kMedium || v.precision == ir::Precision::kLow) &&
          !v.type.is_sampler())
        out.push_back(Place{{}, v.name, list == &fs.uniforms ? "uniform" : "input"});
  return out;
}

struct Render {
  bool ok = false;
  std::string error;
  double render_ms = 0;
  compare::EngineImage image;
  std::vector<Place> places;
  std::string fragment_text, vertex_text;
};

/// The scene's image at policy p; with `only`, every rounding place of `all` (the places the
/// policy has) but that one keeps the evaluator's own precision: binary64 with
/// `others_binary64`, else binary32.
Render render_at(scene::Scene scene, ir::PrecisionPolicy p, const Place* only, const std::vector<Place>& all,
                 int threads, bool others_binary64 = false) {
  Render r;
  scene.precision = p;
  scene.ub = ir::UbPolicy::kOff;  // this report is about precision; --ub is the commands'
  scene.binary64 = only && others_binary64;
  if (only)
    for (const Place& pl : all) {
      if (&pl == only) continue;
      if (!pl.interface.empty()) scene.precision_exempt_interface.push_back(pl.interface);
      else if (pl.vertex) scene.precision_exempt_vertex.push_back(pl.loc);
      else scene.precision_exempt.push_back(pl.loc);
    }
  scene::PreparedScene prepared;
  Diagnostics diags;
  if (!scene::prepare_scene(scene, &prepared, &diags)) {
    r.error = format_diagnostics(diags);
    return r;
  }
  engines::EngineRun run = engines::run_interpreter(scene, prepared, threads, nullptr);
  if (!run.ok) {
    r.error = run.error;
    return r;
  }
  r.ok = true;
  r.render_ms = run.render_ms;
  r.image = std::move(run.image);
  // Both stages' places: a vertex shader at a lower precision (or fp32's world transform)
  // can be where the accuracy goes.
  r.places = rounding_places(prepared.program->vertex());
  for (Place& pl : rounding_places(prepared.program->fragment())) r.places.push_back(std::move(pl));
  r.fragment_text = prepared.fragment_text;
  r.vertex_text = prepared.vertex_text;
  if (!only && p == ir::PrecisionPolicy::kFp32 && others_binary64) {
    // fp32 rounds everywhere, which only a binary64 evaluation shows as places: every float
    // op's rounding to binary32 (FQuantSingle, lower_precision.cpp).
    scene.binary64 = true;
    scene::PreparedScene wide;
    if (scene::prepare_scene(scene, &wide, &diags)) {
      r.places = rounding_places(wide.program->vertex(), false);
      for (Place& pl : rounding_places(wide.program->fragment(), false)) r.places.push_back(std::move(pl));
    }
  }
  return r;
}

/// The error the attribution ranks by: the RMSE with each NaN channel counted as an error of
/// 1 (the whole colour range), so that a place whose rounding makes NaN is not missed when the
/// RMSE over the finite channels is 0.
double error_score(const compare::CompareReport& c, int channels) {
  const double total = double(c.compared) * double(std::clamp(channels, 1, 4));
  if (total <= 0) return 0;
  const double finite = total - double(c.nan_channels);
  return std::sqrt((c.rmse * c.rmse * finite + double(c.nan_channels)) / total);
}

/// Line `line` of `text`, without its indentation and a closing ';'.
std::string source_line(const std::string& text, uint32_t line) {
  std::istringstream in(text);
  std::string l;
  for (uint32_t n = 1; std::getline(in, l); ++n)
    if (n == line) {
      size_t a = l.find_first_not_of(" \t");
      l = a == std::string::npos ? "" : l.substr(a);
      while (!l.empty() && (l.back() == ';' || l.back() == ' ' || l.back() == '\r')) l.pop_back();
      return l;
    }
  return "";
}

/// The first line that mentions `name` as a word: its declaration, GLSL declaring before use.
uint32_t declaration_line(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string l;
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (uint32_t n = 1; std::getline(in, l); ++n)
    for (size_t at = l.find(name); at != std::string::npos; at = l.find(name, at + 1))
      if ((at == 0 || !word(l[at - 1])) && (at + name.size() >= l.size() || !word(l[at + name.size()]))) return n;
  return 0;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Blame {
  Place place;
  double share = 0, rmse_without = 0;
};

/// "material.shininess=1,10,100" -> the JSON pointer /material/shininess and the values; a
/// path may index arrays: lights[0].position[1]. False with `why` when it does not parse.
bool parse_sweep(const std::string& text, json::json_pointer* path, std::string* shown, std::vector<double>* values,
                 std::string* why) {
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    *why = "--sweep takes PATH=V1,V2,... (a numeric scene field, e.g. material.shininess=1,100,10000)";
    return false;
  }
  *shown = text.substr(0, eq);
  std::string pointer;
  std::string token;
  for (size_t k = 0; k <= eq; ++k) {
    char ch = k < eq ? text[k] : '.';
    if (ch == '.' || ch == '[' || ch == ']') {
      if (!token.empty()) pointer += "/" + token;
      token.clear();
      continue;
    }
    if (ch == '/' || ch == '~') {
      *why = "--sweep: '" + *shown + "' is not a field path";
      return false;
    }
    token += ch;
  }
  *path = json::json_pointer(pointer);
  std::stringstream in(text.substr(eq + 1));
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end || !std::isfinite(v)) {
      *why = "--sweep: '" + item + "' is not a number";
      return false;
    }
    values->push_back(v);
  }
  if (values->empty() || values->size() > 64) {
    *why = "--sweep needs 1 to 64 values";
    return false;
  }
  return true;
}

/// The scene re-loaded with the field at `path` set to `v`; false (diagnostics printed) when
/// the field does not exist or the scene is then bad.
bool scene_with(const scene::Scene& base, const json::json_pointer& path, const std::string& shown, double v,
                scene::Scene* out) {
  json j = base.raw;
  if (!j.contains(path) || !j.at(path).is_number()) {
    std::fprintf(stderr, "%s: error: --sweep: the scene has no numeric field '%s'\n", base.path.c_str(), shown.c_str());
    return false;
  }
  j[path] = v;
  Diagnostics d;
  if (!scene::load_scene_json(base.path, base.text, j, out, &d)) {
    print_diagnostics(d);
    return false;
  }
  return true;
}

/// --sweep: each precision's error against the reference for every value of the field, with
/// the render time; printed, added to the report and plotted (with --out).
struct Sweep {
  json::json_pointer path;
  std::string shown;  // the path as the user wrote it
  std::vector<double> values;
};

int run_sweep(const StabilityOptions& o, const Sweep& sweep, const scene::Scene& base, ir::PrecisionPolicy against,
              const compare::Tolerance& tol, json* report) {
  const json::json_pointer& path = sweep.path;
  const std::string& shown = sweep.shown;
  const std::vector<double>& values = sweep.values;
  std::printf("\nsweep of %s (error against %s)\n%-12s %-8s %12s %10s %10s\n", shown.c_str(),
              ir::precision_policy_name(against), shown.c_str(), "policy", "RMSE", "over", "render ms");
  json rows = json::array();
  std::vector<compare::PlotPoint> by_value, by_time;
  for (double v : values) {
    scene::Scene s;
    if (!scene_with(base, path, shown, v, &s)) return 1;
    Render ref = render_at(s, against, nullptr, {}, o.threads);
    if (!ref.ok) {
      std::fprintf(stderr, "%s=%g: the reference did not render:\n%s\n", shown.c_str(), v, ref.error.c_str());
      return 1;
    }
    for (ir::PrecisionPolicy p : o.precisions) {
      Render run = render_at(s, p, nullptr, {}, o.threads);
      if (!run.ok) {
        std::fprintf(stderr, "%s=%g: %s did not render:\n%s\n", shown.c_str(), v, ir::precision_policy_name(p),
                     run.error.c_str());
        return 1;
      }
      compare::CompareReport c = compare::compare_images(run.image, ref.image, tol);
      // RMSE is over the finite channels: NaN ones are said, not averaged away.
      std::printf("%-12g %-8s %12s %9s%% %10.2f\n", v, ir::precision_policy_name(p),
                  (fmt("%.3g", c.rmse) + (c.nan_channels ? "+NaN" : "")).c_str(),
                  fmt("%.2f", 100.0 * c.fraction_over).c_str(), run.render_ms);
      rows.push_back({{"value", v}, {"precision", ir::precision_policy_name(p)}, {"rmse", c.rmse},
                      {"nan_channels", c.nan_channels},
                      {"max_abs", c.max_abs}, {"fraction_over", c.fraction_over}, {"render_ms", run.render_ms}});
      std::string label = std::string(ir::precision_policy_name(p)) + " @ " + fmt("%g", v);
      by_value.push_back({label, v, c.rmse});
      by_time.push_back({label, run.render_ms, c.rmse});
    }
  }
  (*report)["sweep"] = {{"path", shown}, {"rows", rows}};
  if (!o.out_dir.empty()) {
    std::string err;
    std::string title = "RMSE against " + std::string(ir::precision_policy_name(against));
    if (!write_text_file(o.out_dir + "/sweep_error_vs_value.svg",
                         compare::error_time_svg(by_value, title + " by " + shown, shown, "RMSE"), &err) ||
        !write_text_file(o.out_dir + "/sweep_error_vs_time.svg",
                         compare::error_time_svg(by_time, title + " by render time", "render time (ms)", "RMSE"),
                         &err)) {
      std::fprintf(stderr, "fragcheck stability: %s\n", err.c_str());
      return 1;
    }
  }
  return 0;
}

/// --out: where undefined operations happen (--ub checks at the reference precision), red on
/// the image dimmed to grey; the findings themselves are printed. False when it cannot write.
bool write_undefined_map(const scene::Scene& base, ir::PrecisionPolicy p, int threads, const std::string& path) {
  scene::Scene s = base;
  s.precision = p;
  s.ub = ir::UbPolicy::kWarn;
  scene::PreparedScene prepared;
  Diagnostics diags;
  if (!scene::prepare_scene(s, &prepared, &diags)) return true;  // the report's own renders said why
  interp::Framebuffer fb;
  std::vector<uint8_t> map;
  interp::DrawResult d = engines::draw_with_interpreter(s, prepared, threads, nullptr, &fb, nullptr, &map);
  if (!d.ok) return true;
  print_diagnostics(d.diagnostics);
  uint64_t marked = 0;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      float* px = fb.pixel(x, y);
      float grey = 0.5f * std::clamp(0.3f * px[0] + 0.59f * px[1] + 0.11f * px[2], 0.0f, 1.0f);
      bool hit = !map.empty() && map[size_t(y) * size_t(fb.width) + size_t(x)];
      marked += hit;
      px[0] = hit ? 1.0f : grey;
      px[1] = px[2] = hit ? 0.0f : grey;
      px[3] = 1.0f;
    }
  std::string err;
  if (!scene::write_image(path, fb, &err)) {
    std::fprintf(stderr, "fragcheck stability: %s\n", err.c_str());
    return false;
  }
  std::printf("undefined operations at %llu pixel(s): %s\n", static_cast<unsigned long long>(marked), path.c_str());
  return true;
}

int run_stability(const StabilityOptions& o) {
  scene::Scene scene;
  Diagnostics diags;
  if (!scene::load_scene(o.scene, &scene, &diags)) {
    print_diagnostics(diags);
    return 1;
  }
  print_diagnostics(diags);
  const ir::PrecisionPolicy against = o.against.value_or(ir::PrecisionPolicy::kFp64);
  // Against fp64 a place rounded alone has every other op in binary64, as the reference.
  const bool others_binary64 = against == ir::PrecisionPolicy::kFp64;
  const char* others = others_binary64 ? "binary64" : "binary32";
  std::vector<ir::PrecisionPolicy> precisions = o.precisions;
  if (precisions.empty())
    for (ir::PrecisionPolicy p : {ir::PrecisionPolicy::kFp32, ir::PrecisionPolicy::kFp16, ir::PrecisionPolicy::kEsMin})
      if (p != against) precisions.push_back(p);
  Sweep sweep;
  if (!o.sweep.empty()) {  // parsed once, and a bad --sweep is said before any rendering
    std::string why;
    if (!parse_sweep(o.sweep, &sweep.path, &sweep.shown, &sweep.values, &why)) {
      std::fprintf(stderr, "fragcheck stability: %s\n", why.c_str());
      return 1;
    }
    scene::Scene probe;
    if (!scene_with(scene, sweep.path, sweep.shown, sweep.values[0], &probe)) return 1;
  }
  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) {
      std::fprintf(stderr, "fragcheck stability: cannot create %s: %s\n", o.out_dir.c_str(), ec.message().c_str());
      return 1;
    }
  }
  Render ref = render_at(scene, against, nullptr, {}, o.threads);
  if (!ref.ok) {
    std::fprintf(stderr, "fragcheck stability: the reference (%s) did not render:\n%s\n",
                 ir::precision_policy_name(against), ref.error.c_str());
    return 1;
  }
  compare::Tolerance tol;
  tol.rgba8_steps = scene.tolerance.rgba8_steps;
  tol.abs = scene.tolerance.abs;
  tol.channels = scene.tolerance.channels;

  json report = {{"scene", scene.path}, {"against", ir::precision_policy_name(against)},
                 {"tolerance_rgba8_steps", tol.rgba8_steps}, {"precisions", json::array()}};
  std::printf("%s: %dx%d, against %s, tolerance %d RGBA8 step(s)\n", scene.path.c_str(), scene.width, scene.height,
              ir::precision_policy_name(against), tol.rgba8_steps);
  {
    // GLSL ES 1.00 asks less of highp than binary32 (§4.5.2: relative 2^-16 over (-2^62, 2^62)).
    // fragcheck keeps highp binary32 under every policy, as every GPU offering highp does; the
    // report says so rather than emulating the weaker minimum.
    scene::Scene probe = scene;
    probe.ub = ir::UbPolicy::kOff;
    scene::PreparedScene prepared;
    Diagnostics d;
    if (scene::prepare_scene(probe, &prepared, &d)) {
      bool es100_highp = false;
      for (const ir::Module* m : {&prepared.program->vertex(), &prepared.program->fragment()})
        if (m->es && m->version == 100)
          for (const ir::RegInfo& r : m->regs)
            es100_highp = es100_highp || (r.type == ir::ScalarType::kFloat && r.precision == ir::Precision::kHigh);
      if (es100_highp) {
        const char* note =
            "GLSL ES 1.00 requires of highp only a relative precision of 2^-16 over (-2^62, 2^62) (section 4.5.2); "
            "fp32, fp16 and es-min keep highp binary32, as every GPU that offers highp does";
        std::printf("note: %s\n", note);
        report["notes"].push_back(note);
      }
    }
  }
  int status = 0;
  for (ir::PrecisionPolicy p : precisions) {
    const char* name = ir::precision_policy_name(p);
    Render run = render_at(scene, p, nullptr, {}, o.threads, others_binary64);
    if (!run.ok) {
      std::fprintf(stderr, "%s: did not render:\n%s\n", name, run.error.c_str());
      status = 1;
      continue;
    }
    compare::CompareReport c = compare::compare_images(run.image, ref.image, tol);
    bool safe = c.over_tolerance == 0;
    const double pct = 100.0 * c.fraction_over;
    std::string verdict =
        safe ? std::string(name) + ": every covered pixel within " + std::to_string(tol.rgba8_steps) +
                   " step(s): safe at " + name
             : std::string(name) + ": " + fmt(pct >= 0.1 ? "%.1f" : "%.2g", pct) + "% of covered pixels off by more than " +
                   std::to_string(tol.rgba8_steps) + " step(s): not safe at " + name;
    std::printf("\n%s\n  max abs %s, RMSE %s, %llu of %llu pixels over, max %d step(s)%s\n", verdict.c_str(),
                fmt("%.3g", c.max_abs).c_str(), fmt("%.3g", c.rmse).c_str(),
                static_cast<unsigned long long>(c.over_tolerance), static_cast<unsigned long long>(c.compared),
                c.max_rgba8_steps,
                c.nan_channels ? (", " + std::to_string(c.nan_channels) + " NaN channel(s) (RMSE is over the others)").c_str() : "");
    if (c.has_worst)
      std::printf("  worst pixel (%d, %d): %s (%.6g, %.6g, %.6g, %.6g), %s (%.6g, %.6g, %.6g, %.6g)\n", c.worst.x,
                  c.worst.y, name, c.worst.test[0], c.worst.test[1], c.worst.test[2], c.worst.test[3],
                  ir::precision_policy_name(against), c.worst.reference[0], c.worst.reference[1],
                  c.worst.reference[2], c.worst.reference[3]);
    json pj = {{"precision", name}, {"verdict", verdict}, {"safe", safe}, {"against_reference", compare::to_json(c)},
               {"attribution", json::array()}};
    if (!o.out_dir.empty()) {
      std::string err;
      std::string file = o.out_dir + "/" + name + "_error.png";
      if (!compare::write_heatmap(file, run.image, ref.image, tol, &err)) {
        std::fprintf(stderr, "fragcheck stability: %s\n", err.c_str());
        return 1;
      }
      pj["heatmap"] = file;
    }
    if (!safe) status = o.strict ? 1 : status;

    // Attribution: each place's own rounding, alone (every other place kept at the reference's
    // precision, so its inputs are exact): the error that rounding by itself puts in the image.
    std::vector<Blame> blames;
    const double score = error_score(c, tol.channels);
    if (score > 0 && !run.places.empty()) {
      std::vector<Place> places = run.places;
      // Bounded work on any scene: at most 64 places, and no more than 2^28 pixels rendered
      // for the attribution of one precision (a 4096x4096 scene gets 16 places).
      const uint64_t per_render = uint64_t(scene.width) * uint64_t(scene.height);
      const size_t budget = size_t(std::max<uint64_t>(1, (uint64_t(1) << 28) / std::max<uint64_t>(per_render, 1)));
      size_t limit = std::min<size_t>({places.size(), 64, budget});
      if (limit < places.size())
        std::printf("  (attribution of the first %zu of %zu places: the render budget)\n", limit, places.size());
      for (size_t k = 0; k < limit; ++k) {
        const Place& l = places[k];  // the others, all of them, stay exact in its render
        Render alone = render_at(scene, p, &l, places, o.threads, others_binary64);
        if (!alone.ok) continue;
        compare::CompareReport ca = compare::compare_images(alone.image, ref.image, tol);
        const double alone_score = error_score(ca, tol.channels);
        Blame b{l, alone_score / score, alone_score};
        if (b.share > 0.005) blames.push_back(b);
      }
      std::sort(blames.begin(), blames.end(), [](const Blame& a, const Blame& b) { return a.share > b.share; });
      if (blames.size() > size_t(std::max(o.top, 0))) blames.resize(size_t(std::max(o.top, 0)));
    }
    if (!blames.empty())
      std::printf("  where the %s error comes from (each place rounded alone, all else %s%s):\n", name, others,
                  c.nan_channels ? "; a NaN channel counts as an error of 1" : "");
    for (const Blame& b : blames) {
      const Place& pl = b.place;
      std::string where, text;
      uint32_t line = pl.loc.line, column = pl.loc.column;
      const std::string& file = pl.vertex ? scene.vertex_shader : scene.fragment_shader;
      if (pl.interface.empty()) {
        text = source_line(pl.vertex ? run.vertex_text : run.fragment_text, line);
      } else {
        line = declaration_line(run.fragment_text, pl.interface);
        column = 0;
        text = "the reads of " + pl.kind + " '" + pl.interface + "' at its precision";
      }
      where = file + ":" + std::to_string(line) + (column ? ":" + std::to_string(column) : "") + ": " + text;
      // Alone, a place can do more harm than with the rest rounded too (a unit vector rounded
      // where nothing downstream is): then the share says so instead of a percentage.
      std::string share = b.share <= 1.0 ? fmt("%.0f", 100.0 * b.share) + "% of the " + name + " error"
                                         : "more than the whole " + std::string(name) + " error";
      std::printf("    %s: RMSE %s alone, %s\n", where.c_str(), fmt("%.3g", b.rmse_without).c_str(), share.c_str());
      pj["attribution"].push_back({{"file", file},
                                   {"stage", pl.vertex ? "vertex" : "fragment"},
                                   {"line", line},
                                   {"column", column},
                                   {"text", text},
                                   {"interface", pl.interface},
                                   {"share", b.share},
                                   {"rmse_alone", b.rmse_without}});
    }
    report["precisions"].push_back(pj);
  }
  if (!o.out_dir.empty() && !write_undefined_map(scene, against, o.threads, o.out_dir + "/undefined.png")) return 1;
  StabilityOptions resolved = o;
  resolved.precisions = precisions;
  if (!o.sweep.empty() && run_sweep(resolved, sweep, scene, against, tol, &report)) return 1;
  if (!o.json_out.empty()) {
    std::string err;
    if (!write_text_file(o.json_out, report.dump(2) + "\n", &err)) {
      std::fprintf(stderr, "fragcheck stability: %s\n", err.c_str());
      return 1;
    }
  }
  return status;
}

}  // namespace

Command add_stability_command(CLI::App& app) {
  auto o = std::make_shared<StabilityOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stability", "how a scene's image moves at lower precisions, and which source places cause it");
  cmd->add_option("scene", o->scene, "scene JSON file")->required();
  add_precisions_option(cmd, &o->precisions)->description("precisions to judge (default fp32,fp16,es-min, less --against)");
  cmd->add_option_function<std::string>(
         "--against", [o](const std::string& n) { o->against = ir::parse_precision_policy(n); },
         "the reference precision (default fp64)")
      ->check(CLI::IsMember({"fp32", "fp16", "es-min", "fp64"}));
  cmd->add_option("--json", o->json_out, "write the report as JSON");
  cmd->add_option("--out", o->out_dir, "directory for each precision's error heat map and the sweep's SVG plots");
  cmd->add_option("--sweep", o->sweep,
                  "PATH=V1,V2,...: a numeric scene field (material.shininess, lights[0].position[1], "
                  "model.translate[0], camera.eye[2], uniforms.NAME, geometry.tessellation) over values");
  cmd->add_option("--top", o->top, "source places to name per precision (default 5)");
  cmd->add_option("--threads", o->threads, "interpreter threads (0 = one per core)");
  cmd->add_flag("--strict", o->strict, "exit 1 when a precision is not safe");
  return {cmd, [o] { return run_stability(*o); }};
}

}  // namespace fragcheck::cli
