// The interpreter and the cpp engine as engines (evaluator_engine.h).
#include "engines/evaluator_engine.h"

#include "base/stopwatch.h"
#include "interp/uniforms.h"
#include "texture/texel_convert.h"

namespace fragcheck::engines {

bool interp_texture(const scene::PreparedTexture& t, texture::Texture* out, std::string* error) {
  out->target = t.target;
  out->format = t.format;
  out->sampler = t.state;
  out->levels.clear();
  for (size_t n = 0; n < t.levels.size(); ++n) {
    const scene::PreparedLevel& l = t.levels[n];
    std::string why;
    if (!texture::convert_level(t.format, l.width, l.height, l.depth, l.data.data(), l.data.size(),
                               &out->levels.emplace_back(), &why)) {
      *error = "level " + std::to_string(n) + ": " + why;
      return false;
    }
  }
  return true;
}

interp::DrawResult draw_with_interpreter(const scene::Scene& scene, const scene::PreparedScene& prepared,
                                         int threads, interp::FragmentCapture* capture, interp::Framebuffer* fb,
                                         const interp::KernelProvider* kernels, std::vector<uint8_t>* finding_map) {
  const interp::Program& program = *prepared.program;
  interp::UniformStore store(program);
  for (const scene::PreparedUniform& u : prepared.uniforms) store.set(u.name, u.values);
  std::vector<texture::Texture> textures(prepared.textures.size());
  interp::DrawCall call;
  for (size_t i = 0; i < prepared.textures.size(); ++i) {
    const scene::PreparedTexture& t = prepared.textures[i];
    std::string why;
    if (!interp_texture(t, &textures[i], &why)) {
      interp::DrawResult out;
      out.ok = false;
      Diagnostic d;
      d.message = "samplers." + t.sampler + ": " + why;
      out.diagnostics.push_back(d);
      return out;
    }
    store.set(t.sampler, {double(t.unit)});
    call.textures[size_t(t.unit)] = &textures[i];
  }
  call.topology = scene.topology;
  call.attribs = scene.attribs;
  call.indices = scene.indices;
  call.count = scene.indices.empty() ? scene.vertex_count : uint32_t(scene.indices.size());
  call.uniforms = &store;
  call.capture = capture;
  call.finding_map = finding_map;
  *fb = interp::Framebuffer(scene.width, scene.height, program.draw_buffer_count());
  fb->clear_color(scene.clear_color);
  interp::RenderState state = render_state(scene, prepared, threads);
  state.kernels = kernels;
  return interp::draw(program, call, state, *fb);
}

EngineRun run_interpreter(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads,
                          interp::FragmentCapture* capture, const interp::KernelProvider* kernels) {
  EngineRun run;
  run.name = kernels ? "cpp" : "interp";
  run.detail = std::string(kernels ? "compiled C++ kernels, " : "") + "fp32, " + std::to_string(threads) +
               " thread(s)" + (threads == 0 ? " (one per core)" : "");
  run.setup_ms = prepared.read_ms + prepared.textures_ms;
  run.compile_ms = prepared.compile_ms;
  if (kernels) {
    // The host compiler's time is compile time: build (or load) the kernels before the render
    // clock starts; the draw then finds them in this process.
    Stopwatch tc;
    interp::StageKernels k;
    std::string why;
    bool built = kernels->kernels_for(*prepared.program, &k, &why);
    run.compile_ms += tc.ms();
    if (!built) {
      run.error = why;
      return run;
    }
  }
  interp::Framebuffer fb;
  interp::FragmentCapture coverage;  // coverage only: cheap, and every comparison wants it
  Stopwatch t0;
  interp::DrawResult d = draw_with_interpreter(scene, prepared, threads, &coverage, &fb, kernels);
  run.render_ms = t0.ms();
  if (!d.ok) {
    run.error = format_diagnostics(d.diagnostics);
    if (!run.error.empty() && run.error.back() == '\n') run.error.pop_back();
    return run;
  }
  run.findings = std::move(d.diagnostics);
  Stopwatch t1;
  run.image.width = fb.width;
  run.image.height = fb.height;
  run.image.rgba = fb.color[0];
  run.image.rgba8 = fb.to_rgba8(0);
  run.image.covered = std::move(coverage.covered);
  run.readback_ms = t1.ms();
  run.total_ms = run.setup_ms + run.compile_ms + run.render_ms + run.readback_ms;
  std::string capture_error;  // an empty capture is how the oracles learn there is none
  if (capture) capture_fragment_inputs(scene, prepared, threads, capture->inputs, capture, &capture_error, kernels);
  run.ok = true;
  return run;
}

interp::RenderState render_state(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads) {
  interp::RenderState state;
  state.api = prepared.api;
  state.threads = threads;
  state.depth_test = scene.depth_test;
  state.cull = scene.cull;
  state.findings_fail = scene.ub == ir::UbPolicy::kError;
  return state;
}

bool render_scene(const scene::Scene& scene, int threads, interp::Framebuffer* fb, StageTimes* times,
                  Diagnostics* diags, const interp::KernelProvider* kernels) {
  scene::PreparedScene prepared;
  if (!scene::prepare_scene(scene, &prepared, diags)) return false;
  times->compile_ms = prepared.compile_ms;
  times->textures_ms = prepared.textures_ms;
  interp::DrawResult d = draw_with_interpreter(scene, prepared, threads, nullptr, fb, kernels);
  times->vertex_ms = d.stats.vertex_ms;
  times->fragment_ms = d.stats.fragment_ms;
  diags->insert(diags->end(), d.diagnostics.begin(), d.diagnostics.end());
  return d.ok;
}

bool capture_fragment_inputs(const scene::Scene& scene, const scene::PreparedScene& prepared, int threads,
                             const std::vector<std::string>& inputs, interp::FragmentCapture* capture,
                             std::string* error, const interp::KernelProvider* kernels) {
  capture->inputs = inputs;
  interp::Framebuffer fb;
  interp::DrawResult d = draw_with_interpreter(scene, prepared, threads, capture, &fb, kernels);
  if (!d.ok || capture->covered.empty()) {
    capture->covered.clear();
    *error = format_diagnostics(d.diagnostics);
    if (!error->empty() && error->back() == '\n') error->pop_back();
    return false;
  }
  return true;
}

namespace {

class EvaluatorEngine : public Engine {
 public:
  EvaluatorEngine(const EngineInfo& info, const interp::KernelProvider* kernels) : Engine(info), kernels_(kernels) {}

  bool applies(const EngineInput&, std::string*) const override { return true; }

  EngineRun run(const EngineInput& in) override {
    EngineRun r = run_interpreter(in.scene, in.prepared, in.threads, nullptr, kernels_);
    r.name = name();
    return r;
  }

  const interp::KernelProvider* kernels() const override { return kernels_; }

 private:
  const interp::KernelProvider* kernels_;
};

}  // namespace

std::unique_ptr<Engine> make_evaluator_engine(const EngineInfo& info, const interp::KernelProvider* kernels) {
  return std::make_unique<EvaluatorEngine>(info, kernels);
}

}  // namespace fragcheck::engines
