#include "tests/support/render.h"

#include "interp/program.h"

namespace fragcheck::testing {

const char* const kPassthroughVS = R"(#version 100
attribute vec4 position;
attribute vec2 texcoord;
varying vec2 v_uv;
void main() { v_uv = texcoord; gl_Position = position; }
)";

const char* const kPassthroughVS300 = R"(#version 300 es
in vec4 position;
in vec2 texcoord;
out vec2 v_uv;
void main() { v_uv = texcoord; gl_Position = position; }
)";

RenderOutput render(const std::string& fs, const DrawSpec& spec, const std::string& vs) {
  RenderOutput out;
  frontend::BuildResult b = frontend::build_program({vs, "test.vert"}, {fs, "test.frag"}, [&] {
    frontend::CompileOptions o;
    o.precision = spec.precision;
    o.ub = spec.ub;
    o.optimize = spec.optimize;
    return o;
  }());
  if (!b.ok()) {
    out.log = format_diagnostics(b.diagnostics);
    return out;
  }
  interp::Program prog(std::move(b.vertex), std::move(b.fragment));
  interp::UniformStore store(prog);
  if (spec.uniforms) spec.uniforms(store);
  interp::DrawCall call;
  call.uniforms = &store;
  call.textures = spec.textures;
  call.finding_map = spec.finding_map;
  std::vector<float> pos = spec.positions, tc = spec.texcoords;
  if (pos.empty()) {
    pos = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1};
    if (tc.empty()) tc = {0, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1, 1};
  }
  size_t n = pos.size() / 4;
  if (tc.empty()) tc.assign(n * 2, 0.0f);
  call.attribs = {{"position", 4, pos}, {"texcoord", 2, tc}};
  call.count = uint32_t(n);
  out.fb = interp::Framebuffer(spec.width, spec.height, prog.draw_buffer_count());
  out.fb.clear_color(spec.clear);
  interp::RenderState state = spec.state;
  state.threads = spec.threads;
  state.findings_fail = state.findings_fail || spec.ub == ir::UbPolicy::kError;
  interp::DrawResult r = interp::draw(prog, call, state, out.fb);
  out.ok = r.ok;
  out.diagnostics = b.diagnostics;
  out.diagnostics.insert(out.diagnostics.end(), r.diagnostics.begin(), r.diagnostics.end());
  if (!r.ok) out.log = format_diagnostics(r.diagnostics);
  return out;
}

std::array<float, 4> pixel(const RenderOutput& out, int x, int y, int buffer) {
  const float* p = out.fb.pixel(x, y, buffer);
  return {p[0], p[1], p[2], p[3]};
}

}  // namespace fragcheck::testing
