// dEQP shader-library runner: ShaderLibraryCase::execute (glsShaderLibraryCase.cpp) on top of
// fragcheck's frontend and renderer. See RUNNER-NOTES.md Part B for the semantics followed.
//
// Decisions where dEQP's verdicts do not map 1:1 onto pass/fail/skip:
// - NotSupported -> kSkip (unsupported GLSL version, limit, extension, stage, draw-buffer
//   count, validation_fail cases).
// - QualityWarning -> kPass with a "QualityWarning:" reason. dEQP gives it when a
//   compile_fail case compiles but fails to link (the implementation reported the error at
//   link time), and for a full_glsl_es_100_support case whose build failed only at link time.
//   dEQP does not count either as a failure, so neither do we; the note keeps it visible.
// - only_glsl_es_100_support: fragcheck is ES3-capable, so the case passes without running,
//   exactly as dEQP does on an ES3 context.
// - Invalid specs (row counts, stage combinations) are debug asserts upstream; here they fail.
//
// Names are "<file stem>.<group>...<case>[_vertex|_fragment]", i.e. dEQP's path below
// "dEQP-GLESn.functional.shaders.", so they are unique across files and match dEQP logs.
#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <optional>

#include "base/check.h"
#include "base/diagnostic.h"
#include "base/stopwatch.h"
#include "conformance/deqp/runner.h"
#include "conformance/deqp/expand.h"
#include "conformance/deqp/parser.h"
#include "frontend/frontend.h"
#include "interp/framebuffer.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace fragcheck::conformance {

namespace {

using namespace deqp;

// ---- What this implementation claims to be: an ES 3.0 context. One place for all of it. ----

/// Extensions `require extension` may pick (what the frontend/glslang accept in ES shaders).
constexpr const char* kSupportedExtensions[] = {
    "GL_OES_standard_derivatives",
    "GL_EXT_shader_texture_lod",
    "GL_OES_texture_3D",
};

bool extension_supported(const std::string& name) {
  for (const char* e : kSupportedExtensions)
    if (name == e) return true;
  return false;
}

/// glGetIntegerv answers for `require limit`: the ES 3.0 minimums, except draw buffers, which
/// follow frontend::CompileOptions::max_draw_buffers. ES 3.1 objects (images, atomic counters,
/// SSBOs) do not exist here, hence 0.
struct Limit {
  const char* name;
  int value;
};
constexpr Limit kLimits[] = {
    {"GL_MAX_VERTEX_ATTRIBS", 16},
    {"GL_MAX_VERTEX_UNIFORM_VECTORS", 256},
    {"GL_MAX_VERTEX_UNIFORM_COMPONENTS", 1024},
    {"GL_MAX_FRAGMENT_UNIFORM_VECTORS", 224},
    {"GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", 896},
    {"GL_MAX_VARYING_VECTORS", 15},
    {"GL_MAX_VARYING_COMPONENTS", 60},
    {"GL_MAX_VERTEX_OUTPUT_COMPONENTS", 64},
    {"GL_MAX_FRAGMENT_INPUT_COMPONENTS", 60},
    {"GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS", 16},
    {"GL_MAX_TEXTURE_IMAGE_UNITS", 16},
    {"GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS", 32},
    {"GL_MAX_DRAW_BUFFERS", 4},
    {"GL_MAX_COLOR_ATTACHMENTS", 4},
    {"GL_MAX_VERTEX_UNIFORM_BLOCKS", 12},
    {"GL_MAX_FRAGMENT_UNIFORM_BLOCKS", 12},
    {"GL_MAX_COMBINED_UNIFORM_BLOCKS", 24},
    {"GL_MAX_VERTEX_IMAGE_UNIFORMS", 0},
    {"GL_MAX_VERTEX_ATOMIC_COUNTERS", 0},
    {"GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS", 0},
    {"GL_MAX_FRAGMENT_SHADER_STORAGE_BLOCKS", 0},
};
constexpr int kMaxDrawBuffers = 4;

/// GLSL versions an ES 3.0 context compiles (isGLSLVersionSupported).
bool version_supported(GlslVersion v) { return v.es && (v.number == 100 || v.number == 300); }

// ---- dEQP's fixed execution parameters (glsShaderLibraryCase.cpp) ----
constexpr int kViewportSize = 128;  // VIEWPORT_WIDTH/HEIGHT; our target is exactly this size
constexpr std::array<float, 4> kClearColor = {0.125f, 0.25f, 0.5f, 1.0f};
constexpr size_t kMaxReasonChars = 4000;

// ---- Formatting helpers for failure reasons ----

std::string format_scalar(ScalarKind k, double v) {
  if (k == ScalarKind::kBool) return v != 0 ? "true" : "false";
  char buf[64];
  if (k != ScalarKind::kFloat) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  // Keep floats recognisable as floats ("1.0", not "1"), as the .test file writes them.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string format_value(const Value& v, int row) {
  const std::vector<double> s = v.row(row);
  const ScalarKind k = scalar_kind(v.type);
  if (s.size() == 1) return format_scalar(k, s[0]);
  std::string out = std::string(data_type_name(v.type)) + "(";
  for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + format_scalar(k, s[i]);
  return out + ")";
}

std::string format_row(const ValueBlock& vb, int row) {
  std::string out;
  auto add = [&](const char* what, const std::vector<Value>& values) {
    for (const Value& v : values) {
      if (row >= v.rows()) continue;
      out += std::string("\n  ") + what + " " + data_type_name(v.type) + " " + v.name + " = " +
             format_value(v, row);
    }
  };
  add("input", vb.inputs);
  add("expected", vb.outputs);
  add("uniform", vb.uniforms);
  return out;
}

std::string clip(std::string s) {
  if (s.size() > kMaxReasonChars) {
    s.resize(kMaxReasonChars);
    s += "\n...";
  }
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

const char* set_status_name(interp::UniformStore::SetStatus s) {
  using S = interp::UniformStore::SetStatus;
  switch (s) {
    case S::kOk:
      return "ok";
    case S::kNotFound:
      return "not found";
    case S::kTooFewValues:
      return "too few values for its type";
    case S::kTooManyValues:
      return "too many values for its type";
    case S::kBadPath:
      return "bad name";
  }
  return "?";
}

// ---- One case ----

struct Verdict {
  Outcome outcome = Outcome::kPass;
  std::string reason;
  std::vector<std::string> warnings;  // undefined operations (--ub warn)
};

Verdict pass(std::string note = "") { return {Outcome::kPass, std::move(note), {}}; }
Verdict fail(std::string why) { return {Outcome::kFail, clip(std::move(why)), {}}; }
Verdict skip(std::string why) { return {Outcome::kSkip, std::move(why), {}}; }

/// The requirement checks dEQP runs before building (init() and the start of execute()).
std::optional<Verdict> check_requirements(const CaseSpec& spec) {
  if (!version_supported(spec.version))
    return skip(version_name(spec.version) + " is not supported");
  for (const RequiredCapability& cap : spec.capabilities) {
    if (cap.kind != CapabilityKind::kLimit) continue;
    const Limit* found = nullptr;
    for (const Limit& l : kLimits)
      if (cap.limit_name == l.name) found = &l;
    if (!found) return skip("unknown limit " + cap.limit_name);
    // checkImplementationLimits: NotSupported unless strictly greater.
    if (found->value <= cap.limit_value)
      return skip("Test requires " + cap.limit_name + " > " + std::to_string(cap.limit_value) +
                  " (implementation: " + std::to_string(found->value) + ")");
  }
  if (spec.has_capability(CapabilityKind::kOnlyGlslEs100Support))
    return pass("only_glsl_es_100_support: not run on an ES3-capable implementation (as dEQP)");
  if (spec.has_capability(CapabilityKind::kExactlyOneDrawBuffer) && kMaxDrawBuffers > 1)
    return skip("Test requires exactly one draw buffer (GL_MAX_DRAW_BUFFERS = " +
                std::to_string(kMaxDrawBuffers) + ")");
  return std::nullopt;
}

/// The expect switch of ShaderLibraryCase::execute; nullopt = go on and render.
std::optional<Verdict> check_build(const CaseSpec& spec, const frontend::BuildResult& build) {
  using St = frontend::BuildResult::Status;
  const bool compiles = build.status != St::kCompileError;
  const bool links = build.status == St::kOk;
  const std::string log = format_diagnostics(build.diagnostics);
  std::string failure;
  switch (spec.expect) {
    case Expect::kPass:
    case Expect::kValidationFail:
    case Expect::kBuildSuccessful:
      if (!compiles)
        failure = "expected shaders to compile and link properly, but failed to compile.";
      else if (!links)
        failure = "expected shaders to compile and link properly, but failed to link.";
      break;
    case Expect::kCompileFail:
      if (compiles && !links)
        failure = "expected compilation to fail, but shaders compiled and link failed.";
      else if (compiles)
        failure = "expected compile failure but it compiled";
      break;
    case Expect::kLinkFail:
      if (!compiles)
        failure = "expected linking to fail, but unable to compile.";
      else if (links)
        failure = "expected linking to fail, but passed.";
      break;
    case Expect::kCompileOrLinkFail:
      if (compiles && links) failure = "expected compile or link to fail, but passed.";
      break;
  }
  if (!failure.empty()) {
    const std::string detail = log.empty() ? "" : "\n" + log;
    if (spec.has_capability(CapabilityKind::kFullGlslEs100Support)) {
      if (compiles && !links) return pass("QualityWarning: " + failure + detail);
      return skip("Full GLSL ES 100 is not supported: " + failure + detail);
    }
    if (spec.expect == Expect::kCompileFail && compiles && !links)
      return pass("QualityWarning: " + failure + detail);
    return fail(failure + detail);
  }
  switch (spec.expect) {
    case Expect::kCompileFail:
    case Expect::kLinkFail:
    case Expect::kCompileOrLinkFail:
    case Expect::kBuildSuccessful:
      return pass();
    case Expect::kValidationFail:
      return skip("validation_fail needs glValidateProgram, which fragcheck does not model");
    case Expect::kPass:
      break;
  }
  return std::nullopt;
}

bool has_input(const ir::Module& m, const std::string& name, bool need_used) {
  for (const ir::InterfaceVar& v : m.inputs)
    if (v.name == name) return !need_used || v.used;
  return false;
}

/// Renders every value row and checks for all-white pixels (the `expect pass` path).
Verdict render_rows(const CaseSpec& spec, Variant variant, interp::Program& program,
                    const RunOptions& opts) {
  const ir::Module& vs = program.vertex();
  if (!has_input(vs, "dEQP_Position", true))
    return fail("no location found for attribute 'dEQP_Position'");

  const ValueBlock& vb = spec.values;
  // One pass per output row; a case without outputs renders once with row 0 of its inputs.
  const int passes = vb.outputs.empty() ? 1 : vb.outputs[0].rows();
  static const float kPositions[16] = {-1, -1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1};
  constexpr int kVertices = 4;

  interp::Framebuffer fb(kViewportSize, kViewportSize, program.draw_buffer_count());
  interp::RenderState state;
  state.threads = opts.threads;
  state.kernels = opts.kernels;
  state.findings_fail = opts.ub == ir::UbPolicy::kError;
  std::vector<std::string> warnings;  // every row's findings, once each

  for (int row = 0; row < passes; ++row) {
    const std::string where = "row " + std::to_string(row + 1) + "/" + std::to_string(passes);
    interp::DrawCall call;
    call.topology = interp::Topology::kTriangles;
    call.indices = {0, 1, 2, 1, 3, 2};
    call.count = 6;
    call.attribs.push_back({"dEQP_Position", 4, std::vector<float>(kPositions, kPositions + 16)});
    for (const Value& in : vb.inputs) {
      const bool is_float = scalar_kind(in.type) == ScalarKind::kFloat;
      // The prefix rule of execute(): a_ for fragment-only cases and for non-float types.
      const std::string name =
          (variant == Variant::kFragmentOnly || !is_float ? "a_" : "") + in.name;
      if (!has_input(vs, name, false)) continue;  // dEQP only warns
      const std::vector<double> scalars = in.row(row);
      interp::VertexAttrib attr;
      attr.name = name;
      attr.components = static_cast<int>(scalars.size());  // matrices: cols*rows, by column
      for (int v = 0; v < kVertices; ++v) {
        for (double s : scalars) {
          // Non-float inputs go through (float)int32 as upstream (uints via their bits).
          attr.data.push_back(is_float ? static_cast<float>(s)
                                       : static_cast<float>(static_cast<int32_t>(
                                             static_cast<uint32_t>(static_cast<int64_t>(s)))));
        }
      }
      call.attribs.push_back(std::move(attr));
    }

    interp::UniformStore uniforms(program);
    auto set_uniform = [&](const std::string& name, const Value& v) -> std::optional<Verdict> {
      if (row >= v.rows())
        return fail(where + ": uniform '" + v.name + "' has only " + std::to_string(v.rows()) +
                    " rows");
      const interp::UniformStore::SetStatus st = uniforms.set(name, v.row(row));
      if (st == interp::UniformStore::SetStatus::kOk ||
          st == interp::UniformStore::SetStatus::kNotFound)  // dEQP only warns
        return std::nullopt;
      return fail(where + ": cannot set uniform '" + name + "' from " + data_type_name(v.type) +
                  " value: " + set_status_name(st));
    };
    for (const Value& out : vb.outputs)
      if (auto v = set_uniform("ref_" + out.name, out)) return *v;
    for (const Value& u : vb.uniforms)
      if (auto v = set_uniform(u.name, u)) return *v;
    call.uniforms = &uniforms;

    fb.clear_color(kClearColor);
    const interp::DrawResult dr = interp::draw(program, call, state, fb);
    if (!dr.ok)
      return fail(where + ": draw failed:\n" + format_diagnostics(dr.diagnostics) +
                  format_row(vb, row));
    for (const Diagnostic& f : dr.diagnostics)
      if (std::find(warnings.begin(), warnings.end(), f.str()) == warnings.end()) warnings.push_back(f.str());

    // The check region of execute(): x in [ceil(1), floor(w - 0.5)] = [1, w-1], same for y.
    const int w = fb.width, h = fb.height;
    int bad = 0, bad_x = -1, bad_y = -1;
    std::array<uint8_t, 4> bad_px{};
    for (int y = 1; y <= h - 1; ++y) {
      for (int x = 1; x <= w - 1; ++x) {
        const std::array<uint8_t, 4> px = fb.rgba8(x, y);
        if (px[0] == 255 && px[1] == 255 && px[2] == 255) continue;  // alpha is not checked
        if (bad++ == 0) {
          bad_x = x;
          bad_y = y;
          bad_px = px;
        }
      }
    }
    if (bad > 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, ": pixel (%d,%d) = (%d,%d,%d) not white (%d of %d pixels)",
                    bad_x, bad_y, bad_px[0], bad_px[1], bad_px[2], bad, (w - 1) * (h - 1));
      Verdict v = fail(where + buf + format_row(vb, row));
      v.warnings = std::move(warnings);
      return v;
    }
  }
  Verdict v = pass();
  v.warnings = std::move(warnings);
  return v;
}

/// Only the last component of the dotted instance name, for shader names in diagnostics.
std::string leaf_name(const std::string& name) {
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

Verdict run_instance(const CaseInstance& inst, const RunOptions& opts) {
  const CaseSpec& spec = *inst.spec;
  if (std::string invalid = validate_case(spec); !invalid.empty())
    return fail("invalid case: " + invalid);
  if (auto v = check_requirements(spec)) return *v;

  ExpandOptions eo;
  eo.extension_supported = extension_supported;
  ExpandResult ex = expand_case(spec, inst.variant, eo);
  if (ex.status == ExpandStatus::kNotSupported) return skip(ex.reason);
  if (ex.status == ExpandStatus::kError) return fail(ex.reason);

  const std::string leaf = leaf_name(inst.name);
  frontend::CompileOptions co;
  co.default_version = 100;  // version-less case text is GLSL ES 1.00; nothing is prepended
  co.max_draw_buffers = kMaxDrawBuffers;
  co.precision = opts.precision;
  co.ub = opts.ub;
  frontend::BuildResult build =
      frontend::build_program({ex.vertex, leaf + ".vert"}, {ex.fragment, leaf + ".frag"}, co);
  if (auto v = check_build(spec, build)) return *v;

  // Findings of the compile (literal calls glslang folded) go with the draws' ones.
  std::vector<std::string> compile_findings;
  for (const Diagnostic& d : build.diagnostics)
    if (d.message.rfind("undefined: ", 0) == 0) compile_findings.push_back(d.str());
  interp::Program program(std::move(build.vertex), std::move(build.fragment));
  Verdict v = render_rows(spec, inst.variant, program, opts);
  v.warnings.insert(v.warnings.begin(), compile_findings.begin(), compile_findings.end());
  return v;
}

std::string file_stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

}  // namespace

bool list_deqp_cases(const std::string& path, std::vector<std::string>* names, std::string* error) {
  const ParseResult parsed = parse_file(path);
  if (!parsed.ok()) {
    *error = parsed.error->str();
    return false;
  }
  for (const CaseInstance& inst : list_instances(parsed.nodes, file_stem(path))) names->push_back(inst.name);
  return true;
}

std::vector<CaseResult> run_deqp_file(const std::string& path, const RunOptions& opts) {
  std::vector<CaseResult> results;
  const std::string stem = file_stem(path);
  try {
    const ParseResult parsed = parse_file(path);
    if (!parsed.ok()) {
      // dEQP fails the whole file on a syntax error; one failed entry stands for it.
      results.push_back({"deqp", path, stem, Outcome::kFail, parsed.error->str(), 0, {}});
      return results;
    }
    const std::vector<CaseInstance> instances = list_instances(parsed.nodes, stem);
    results.reserve(instances.size());
    for (const CaseInstance& inst : instances) {
      CaseResult r;
      r.suite = "deqp";
      r.file = path;
      r.name = inst.name;
      const Stopwatch t0;
      try {
        Verdict v = run_instance(inst, opts);
        r.outcome = v.outcome;
        r.reason = std::move(v.reason);
        r.warnings = std::move(v.warnings);
      } catch (const InternalError& e) {
        // A fragcheck bug on this case: record it and keep going with the next one.
        r.outcome = Outcome::kFail;
        r.reason = std::string("internal error: ") + e.what();
      } catch (const std::exception& e) {
        r.outcome = Outcome::kFail;
        r.reason = std::string("exception: ") + e.what();
      } catch (...) {
        r.outcome = Outcome::kFail;
        r.reason = "unknown exception";
      }
      r.ms = t0.ms();
      results.push_back(std::move(r));
    }
  } catch (const std::exception& e) {
    // Only allocation failures can get here; report instead of escaping.
    results.push_back(
        {"deqp", path, stem, Outcome::kFail, std::string("runner error: ") + e.what(), 0, {}});
  }
  return results;
}

}  // namespace fragcheck::conformance
