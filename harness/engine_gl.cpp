// A GL implementation (Mesa) as a compare engine: the prepared scene becomes a plain-data
// request, so the GL side receives the same texts, vertices, uniform values and texels.
#include "harness/engines.h"

namespace fragcheck::harness {

namespace {

uint32_t gl_filter(interp::Filter f) {
  switch (f) {
    case interp::Filter::kNearest: return 0x2600;
    case interp::Filter::kLinear: return 0x2601;
    case interp::Filter::kNearestMipmapNearest: return 0x2700;
    case interp::Filter::kLinearMipmapNearest: return 0x2701;
    case interp::Filter::kNearestMipmapLinear: return 0x2702;
    case interp::Filter::kLinearMipmapLinear: return 0x2703;
  }
  return 0x2601;
}

uint32_t gl_wrap(interp::Wrap w) {
  switch (w) {
    case interp::Wrap::kRepeat: return 0x2901;
    case interp::Wrap::kClampToEdge: return 0x812F;
    case interp::Wrap::kMirroredRepeat: return 0x8370;
  }
  return 0x2901;
}

}  // namespace

reference::GlRenderRequest gl_request(const Scene& scene, const PreparedScene& prepared) {
  reference::GlRenderRequest r;
  r.vertex_source = prepared.vertex_text;
  r.fragment_source = prepared.fragment_text;
  r.vertex_name = scene.vertex_shader;
  r.fragment_name = scene.fragment_shader;
  r.width = scene.width;
  r.height = scene.height;
  r.clear_color = scene.clear_color;
  r.depth_test = scene.depth_test;
  r.cull = scene.cull == interp::RenderState::Cull::kBack    ? reference::GlRenderRequest::Cull::kBack
           : scene.cull == interp::RenderState::Cull::kFront ? reference::GlRenderRequest::Cull::kFront
                                                             : reference::GlRenderRequest::Cull::kNone;
  r.topology = scene.topology == interp::Topology::kTriangles       ? 0x0004u
               : scene.topology == interp::Topology::kTriangleStrip ? 0x0005u
                                                                    : 0x0006u;
  r.vertex_count = scene.vertex_count;
  r.indices = scene.indices;
  for (const interp::VertexAttrib& a : scene.attribs) r.attributes.push_back({a.name, a.components, a.data});
  for (const PreparedUniform& u : prepared.uniforms)
    for (UniformLeaf& leaf : uniform_leaves(u)) r.uniforms.push_back({leaf.name, std::move(leaf.values)});
  for (const PreparedTexture& t : prepared.textures) {
    reference::GlTexture g;
    g.unit = t.unit;
    // Every level explicitly: a full chain down to 1x1 is complete with GL's default
    // BASE_LEVEL 0 / MAX_LEVEL 1000, so the worker needs no other texture state.
    g.levels.push_back({t.image.width, t.image.height, t.image.rgba8, 1});
    for (const Image8& m : t.mips) g.levels.push_back({m.width, m.height, m.rgba8});
    g.min_filter = gl_filter(t.state.min_filter);
    g.mag_filter = gl_filter(t.state.mag_filter);
    g.wrap_s = gl_wrap(t.state.wrap_s);
    g.wrap_t = gl_wrap(t.state.wrap_t);
    r.textures.push_back(std::move(g));
    r.uniforms.push_back({t.sampler, {double(t.unit)}});
  }
  return r;
}

EngineRun run_gl(reference::GlRenderer& renderer, const Scene& scene, const PreparedScene& prepared) {
  EngineRun run;
  run.name = renderer.name();
  // The GL request (reference/gl_renderer.h) has no LOD range or base/max level yet: rather
  // than compare against a GL that samples other levels, refuse such scenes here.
  for (const PreparedTexture& t : prepared.textures) {
    const interp::SamplerState d;
    if (t.state.min_lod != d.min_lod || t.state.max_lod != d.max_lod || t.state.base_level != d.base_level ||
        t.state.max_level != d.max_level) {
      run.error = "sampler '" + t.sampler +
                  "': min_lod/max_lod/base_level/max_level are not passed to GL engines yet; only the "
                  "interpreter draws this scene";
      return run;
    }
  }
  reference::GlRenderResult res = renderer.render(gl_request(scene, prepared));
  run.detail = res.renderer;
  run.setup_ms = res.setup_ms;
  run.compile_ms = res.compile_ms;
  run.render_ms = res.render_ms;
  run.readback_ms = res.readback_ms;
  run.total_ms = res.total_ms;
  if (!res.ok) {
    run.error = res.error;
    return run;
  }
  run.image.width = res.width;
  run.image.height = res.height;
  run.image.rgba = std::move(res.rgba_float);
  run.image.rgba8 = std::move(res.rgba8);
  run.image.covered = std::move(res.covered);
  run.ok = true;
  return run;
}

}  // namespace fragcheck::harness
