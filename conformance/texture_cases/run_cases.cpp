// The texture case runner and its results table (run_cases.h).
#include "conformance/texture_cases/run_cases.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <future>
#include <memory>
#include <sstream>

#include "base/check.h"
#include "base/stopwatch.h"
#include "base/text_file.h"
#include "compare/metrics.h"
#include "engines/evaluator_engine.h"
#include "engines/registry.h"
#include "engines/texture_reference_engine.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"

namespace fragcheck::conformance::texture_cases {

using nlohmann::json;

namespace {

// The pass criterion against softpipe: within one step on 99.9% of covered pixels.
constexpr double kSoftpipeFraction = 0.999;
// The Mesa engines every case runs on, in the results table's column order.
constexpr const char* kMesaEngines[] = {"mesa-softpipe", "mesa-llvmpipe", "mesa-llvmpipe-exact"};

std::string percent(double f) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f%%", 100.0 * f);
  return b;
}

/// One Mesa engine for the whole run: its worker process lives across cases.
struct MesaEngine {
  std::unique_ptr<engines::Engine> engine;
  int failed = 0, ran = 0;
  std::string first_error;
};

std::vector<MesaEngine> make_mesa_engines(const TextureRunOptions& opts) {
  std::vector<MesaEngine> out;
  if (!opts.mesa) return out;
  engines::EngineOptions eo;
  eo.mesa_timeout_s = opts.mesa_timeout_s;
  // One rasterizer thread: the machine's cores run the interpreter and the other engines.
  eo.llvmpipe_threads = 0;
  for (const char* name : kMesaEngines) {
    std::string error;
    MesaEngine m;
    m.engine = engines::make_engine(name, eo, &error);
    FC_CHECK_MSG(m.engine != nullptr, error);
    out.push_back(std::move(m));
  }
  return out;
}

std::string diag_text(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d)
    if (x.severity == Severity::kError) s += (s.empty() ? "" : "\n") + x.str();
  return s.empty() ? "scene could not be prepared" : s;
}

TextureCaseRow run_case(const TextureCase& c, const TextureRunOptions& opts, engines::Engine& reference_engine,
                        std::vector<MesaEngine>& mesa) {
  TextureCaseRow row;
  row.name = c.name;
  row.softpipe_judged = c.spec.softpipe_differs.empty();
  auto fail = [&](const std::string& why) {
    row.outcome = Outcome::kFail;
    row.reason = why;
    return row;
  };
  scene::Scene scene;
  Diagnostics diags;
  std::string text;
  read_text_file(c.file, &text);
  if (!scene::load_scene_json(c.file, text, c.scene, &scene, &diags)) return fail(diag_text(diags));
  scene.precision = opts.precision;
  scene.ub = opts.ub;
  scene::PreparedScene prepared;
  if (!scene::prepare_scene(scene, &prepared, &diags)) return fail(diag_text(diags));

  interp::FragmentCapture capture;
  capture.inputs = engines::texture_capture_inputs(c.spec);
  engines::EngineRun interp_run = engines::run_interpreter(scene, prepared, opts.threads, &capture, opts.kernels);
  if (!interp_run.ok) return fail("interp: " + interp_run.error);
  if (capture.covered.empty()) return fail("interp: capturing the lookup's inputs failed");
  engines::EngineInput in{scene, prepared, opts.threads, &capture, &c.spec};
  engines::EngineRun ref = reference_engine.run(in);
  if (!ref.ok) return fail("texture-reference: " + ref.error);
  try {
    row.reference = engines::judge_against_reference(scene, prepared, c.spec, capture, interp_run.image, ref.image);
  } catch (const std::exception& e) {
    return fail(std::string("texture-reference: ") + e.what());
  }
  if (row.reference.compared == 0) return fail("no pixel compared with the reference (nothing drawn?)");

  compare::Tolerance tol;  // one RGBA8 step, all four channels
  // The Mesa engines render at the same time, each in its own worker process.
  std::vector<std::future<engines::EngineRun>> runs;
  for (MesaEngine& m : mesa)
    runs.push_back(std::async(std::launch::async, [&m, &in] { return m.engine->run(in); }));
  for (size_t e = 0; e < mesa.size(); ++e) {
    MesaEngine& m = mesa[e];
    EngineAgreement a;
    a.engine = m.engine->name();
    engines::EngineRun r = runs[e].get();
    ++m.ran;
    if (!r.ok) {
      ++m.failed;
      if (m.first_error.empty()) m.first_error = r.error;
      a.error = r.error.substr(0, r.error.find('\n'));
    } else {
      compare::CompareReport rep = compare::compare_images(r.image, interp_run.image, tol);
      a.ran = true;
      a.compared = rep.compared;
      a.within = rep.compared - rep.over_tolerance;
      a.max_steps = rep.max_rgba8_steps;
    }
    row.engines.push_back(a);
  }

  std::vector<std::string> why;
  if (c.spec.expect != engines::TextureCaseSpec::Expect::kAny) {
    // The case says what completeness gives; check that the reference agrees, so that a case
    // meant to test an incomplete texture cannot silently sample a complete one (or the reverse).
    uint64_t black = 0, covered = 0;
    for (size_t p = 0; p < ref.image.covered.size(); ++p) {
      if (!ref.image.covered[p]) continue;
      ++covered;
      const float* v = &ref.image.rgba[p * 4];
      black += v[0] == 0 && v[1] == 0 && v[2] == 0 && v[3] == 1;
    }
    bool incomplete = covered > 0 && black == covered;
    if (incomplete != (c.spec.expect == engines::TextureCaseSpec::Expect::kIncomplete))
      why.push_back(std::string("texture_case.expect says ") +
                    (c.spec.expect == engines::TextureCaseSpec::Expect::kIncomplete ? "incomplete" : "complete") +
                    " but the reference sampler " + (incomplete ? "returned (0,0,0,1) everywhere" : "sampled texels"));
  }
  if (row.reference.rejected > 0)
    why.push_back("interp vs texture-reference: " + std::to_string(row.reference.rejected) + " of " +
                  std::to_string(row.reference.compared) + " pixels beyond 1 step and not admissible (max " +
                  std::to_string(row.reference.max_steps) + " steps; first " + row.reference.first_rejected + ")");
  for (const EngineAgreement& a : row.engines)
    if (a.engine == "mesa-softpipe" && a.ran && row.softpipe_judged && a.fraction() < kSoftpipeFraction)
      why.push_back("interp vs mesa-softpipe: " + percent(a.fraction()) + " of " + std::to_string(a.compared) +
                    " pixels within 1 step (needs 99.9%; max " + std::to_string(a.max_steps) + " steps)");
  if (!why.empty()) {
    row.outcome = Outcome::kFail;
    for (const std::string& w : why) row.reason += (row.reason.empty() ? "" : "; ") + w;
  }
  return row;
}

}  // namespace

std::vector<CaseResult> run_texture_case_files(const std::vector<std::string>& files, const TextureRunOptions& opts,
                                               std::vector<TextureCaseRow>* rows) {
  std::vector<CaseResult> results;
  std::vector<MesaEngine> mesa = make_mesa_engines(opts);
  std::string error;
  std::unique_ptr<engines::Engine> reference_engine = engines::make_engine("texture-reference", {}, &error);
  FC_CHECK_MSG(reference_engine != nullptr, error);
  for (const std::string& f : files) {
    std::vector<TextureCase> cases;
    std::string error;
    if (!expand_texture_case_file(f, &cases, &error)) {
      CaseResult r;
      r.suite = "texture";
      r.file = f;
      r.name = f;
      r.outcome = Outcome::kFail;
      r.reason = error;
      results.push_back(r);
      if (opts.file_done) opts.file_done(f);
      continue;
    }
    for (const TextureCase& c : cases) {
      Stopwatch t0;
      TextureCaseRow row;
      try {
        row = run_case(c, opts, *reference_engine, mesa);
      } catch (const std::exception& e) {
        row.name = c.name;
        row.outcome = Outcome::kFail;
        row.reason = std::string("error: ") + e.what();
      }
      row.ms = t0.ms();
      CaseResult r;
      r.suite = "texture";
      r.file = f;
      r.name = c.name;
      r.outcome = row.outcome;
      r.reason = row.reason;
      r.ms = row.ms;
      results.push_back(r);
      if (rows) rows->push_back(std::move(row));
    }
    if (opts.file_done) opts.file_done(f);
  }
  for (const MesaEngine& m : mesa) {
    if (m.failed == 0) continue;
    // Reported, not failed: an engine that cannot run leaves its criterion unchecked.
    if (m.failed == m.ran)
      std::printf("%s unavailable: did not run on any of %d cases (%s)\n", m.engine->name().c_str(), m.ran,
                  m.first_error.substr(0, m.first_error.find('\n')).c_str());
    else
      std::printf("%s: did not run on %d of %d cases (first: %s)\n", m.engine->name().c_str(), m.failed, m.ran,
                  m.first_error.substr(0, m.first_error.find('\n')).c_str());
  }
  return results;
}

bool write_texture_results(const std::string& path, const std::vector<TextureCaseRow>& rows, std::string* error) {
  std::ostringstream out;  // written whole at the end, atomically
  const bool md = path.ends_with(".md");
  auto agreement = [](const TextureCaseRow& r, const std::string& engine) -> const EngineAgreement* {
    for (const EngineAgreement& a : r.engines)
      if (a.engine == engine) return &a;
    return nullptr;
  };

  if (md) {
    out << "| case | result | vs reference: within 1 / boundary / rejected (max steps) | softpipe | llvmpipe | "
           "llvmpipe-exact |\n|---|---|---|---|---|---|\n";
    for (const TextureCaseRow& r : rows) {
      out << "| " << r.name << " | " << conformance::outcome_name(r.outcome) << " | " << r.reference.within << " / "
          << r.reference.boundary << " / " << r.reference.rejected << " (" << r.reference.max_steps << ") |";
      for (const char* e : kMesaEngines) {
        const EngineAgreement* a = agreement(r, e);
        if (!a) out << " - |";
        else if (!a->ran) out << " not run |";
        else
          out << " " << percent(a->fraction()) << " (" << a->max_steps << ")"
              << (std::string(e) == "mesa-softpipe" && !r.softpipe_judged ? " †" : "") << " |";
      }
      out << "\n";
    }
    out << "\nPercentages: covered pixels within one RGBA8 step of the interpreter (max step difference). "
           "† softpipe follows another rule in this case (texture_case.softpipe_differs): recorded, not judged.\n";
  } else {
    json arr = json::array();
    for (const TextureCaseRow& r : rows) {
      json o;
      o["case"] = r.name;
      o["result"] = conformance::outcome_name(r.outcome);
      if (!r.reason.empty()) o["reason"] = r.reason;
      o["reference"] = {{"compared", r.reference.compared}, {"within_1_step", r.reference.within},
                        {"boundary_accepted", r.reference.boundary}, {"rejected", r.reference.rejected},
                        {"max_steps", r.reference.max_steps}};
      o["softpipe_judged"] = r.softpipe_judged;
      for (const EngineAgreement& a : r.engines) {
        json e;
        e["ran"] = a.ran;
        if (!a.ran) e["error"] = a.error;
        else {
          e["compared"] = a.compared;
          e["within_1_step"] = a.within;
          e["fraction"] = a.fraction();
          e["max_steps"] = a.max_steps;
        }
        o[a.engine] = e;
      }
      o["ms"] = r.ms;
      arr.push_back(o);
    }
    out << arr.dump(1) << "\n";
  }
  std::string why;
  if (!write_text_file(path, out.str(), &why)) {
    *error = path + ": error: " + why;
    return false;
  }
  return true;
}

}  // namespace fragcheck::conformance::texture_cases
