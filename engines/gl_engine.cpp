// GL implementations as engines (gl_engine.h): GL enums for the scene's state, the request,
// and the engine that keeps one renderer.
#include "engines/gl_engine.h"

#include "base/check.h"

namespace fragcheck::engines {

namespace {

uint32_t gl_filter(texture::Filter f) {
  switch (f) {
    case texture::Filter::kNearest: return 0x2600;
    case texture::Filter::kLinear: return 0x2601;
    case texture::Filter::kNearestMipmapNearest: return 0x2700;
    case texture::Filter::kLinearMipmapNearest: return 0x2701;
    case texture::Filter::kNearestMipmapLinear: return 0x2702;
    case texture::Filter::kLinearMipmapLinear: return 0x2703;
  }
  FC_CHECK_FAIL("unknown texture filter");
}

uint32_t gl_wrap(texture::Wrap w) {
  switch (w) {
    case texture::Wrap::kRepeat: return 0x2901;
    case texture::Wrap::kClampToEdge: return 0x812F;
    case texture::Wrap::kMirroredRepeat: return 0x8370;
  }
  FC_CHECK_FAIL("unknown wrap mode");
}

uint32_t gl_target(texture::TextureTarget t) {
  switch (t) {
    case texture::TextureTarget::k2D: return 0x0DE1;       // GL_TEXTURE_2D
    case texture::TextureTarget::k3D: return 0x806F;       // GL_TEXTURE_3D
    case texture::TextureTarget::kCube: return 0x8513;     // GL_TEXTURE_CUBE_MAP
    case texture::TextureTarget::k2DArray: return 0x8C1A;  // GL_TEXTURE_2D_ARRAY
  }
  FC_CHECK_FAIL("unknown texture target");
}

uint32_t gl_compare_func(texture::CompareFunc f) {
  switch (f) {
    case texture::CompareFunc::kLequal: return 0x0203;
    case texture::CompareFunc::kGequal: return 0x0206;
    case texture::CompareFunc::kLess: return 0x0201;
    case texture::CompareFunc::kGreater: return 0x0204;
    case texture::CompareFunc::kEqual: return 0x0202;
    case texture::CompareFunc::kNotequal: return 0x0205;
    case texture::CompareFunc::kAlways: return 0x0207;
    case texture::CompareFunc::kNever: return 0x0200;
  }
  FC_CHECK_FAIL("unknown compare function");
}

/// internal_format / format / type for glTexImage*. An ES 2.0 scene uses ES 2.0's unsized
/// internal formats for the 8-bit formats (ES 2.0 §3.7.1 table 3.3: internal format = format);
/// otherwise the ES 3.0 sized ones (ES 3.0 §3.8.3 table 3.2). LUMINANCE, LUMINANCE_ALPHA and
/// ALPHA have no sized form in ES 3.0 and stay unsized (the worker's context is desktop GL,
/// where LUMINANCE8 and friends exist only in the compatibility profile).
void gl_format(texture::TexelFormat f, interp::Api api, reference::GlTexture* g) {
  constexpr uint32_t kRgba = 0x1908, kRgb = 0x1907, kLum = 0x1909, kLumAlpha = 0x190A, kAlpha = 0x1906;
  constexpr uint32_t kUByte = 0x1401, kByte = 0x1400, kHalf = 0x140B, kFloat = 0x1406, kInt = 0x1404, kUInt = 0x1405;
  constexpr uint32_t kRgbaInteger = 0x8D99, kDepth = 0x1902;
  const bool es2 = api == interp::Api::kGles2;
  auto set = [&](uint32_t internal, uint32_t format, uint32_t type) {
    g->internal_format = internal;
    g->format = format;
    g->type = type;
  };
  switch (f) {
    case texture::TexelFormat::kRgba8: set(es2 ? kRgba : 0x8058 /*GL_RGBA8*/, kRgba, kUByte); break;
    case texture::TexelFormat::kRgb8: set(es2 ? kRgb : 0x8051 /*GL_RGB8*/, kRgb, kUByte); break;
    case texture::TexelFormat::kLuminance8: set(kLum, kLum, kUByte); break;
    case texture::TexelFormat::kLuminanceAlpha8: set(kLumAlpha, kLumAlpha, kUByte); break;
    case texture::TexelFormat::kAlpha8: set(kAlpha, kAlpha, kUByte); break;
    case texture::TexelFormat::kSrgb8Alpha8: set(0x8C43 /*GL_SRGB8_ALPHA8*/, kRgba, kUByte); break;
    case texture::TexelFormat::kRgba16f: set(0x881A /*GL_RGBA16F*/, kRgba, kHalf); break;
    case texture::TexelFormat::kRgba32f: set(0x8814 /*GL_RGBA32F*/, kRgba, kFloat); break;
    case texture::TexelFormat::kRgba8i: set(0x8D8E /*GL_RGBA8I*/, kRgbaInteger, kByte); break;
    case texture::TexelFormat::kRgba8ui: set(0x8D7C /*GL_RGBA8UI*/, kRgbaInteger, kUByte); break;
    case texture::TexelFormat::kRgba32i: set(0x8D82 /*GL_RGBA32I*/, kRgbaInteger, kInt); break;
    case texture::TexelFormat::kRgba32ui: set(0x8D70 /*GL_RGBA32UI*/, kRgbaInteger, kUInt); break;
    case texture::TexelFormat::kDepth32f: set(0x8CAC /*GL_DEPTH_COMPONENT32F*/, kDepth, kFloat); break;
  }
}

}  // namespace

reference::GlRenderRequest gl_request(const scene::Scene& scene, const scene::PreparedScene& prepared) {
  reference::GlRenderRequest r;
  r.vertex_source = prepared.vertex_text;
  r.fragment_source = prepared.fragment_text;
  r.vertex_name = scene.vertex_shader;
  r.fragment_name = scene.fragment_shader;
  r.width = scene.width;
  r.height = scene.height;
  r.clear_color = scene.clear_color;
  r.depth_test = scene.depth_test;
  // ES 3.0 cube maps are always seamless (§3.8.9.1), as the interpreter samples them; ES 2.0 and
  // desktop GL sample the selected face alone.
  r.seamless_cube = prepared.api == interp::Api::kGles3;
  r.cull = scene.cull == interp::RenderState::Cull::kBack    ? reference::GlRenderRequest::Cull::kBack
           : scene.cull == interp::RenderState::Cull::kFront ? reference::GlRenderRequest::Cull::kFront
                                                             : reference::GlRenderRequest::Cull::kNone;
  r.topology = scene.topology == interp::Topology::kTriangles       ? 0x0004u
               : scene.topology == interp::Topology::kTriangleStrip ? 0x0005u
                                                                    : 0x0006u;
  r.vertex_count = scene.vertex_count;
  r.indices = scene.indices;
  for (const interp::VertexAttrib& a : scene.attribs) r.attributes.push_back({a.name, a.components, a.data});
  for (const scene::PreparedUniform& u : prepared.uniforms)
    for (scene::UniformLeaf& leaf : scene::uniform_leaves(u)) r.uniforms.push_back({leaf.name, std::move(leaf.values)});
  for (const scene::PreparedTexture& t : prepared.textures) {
    reference::GlTexture g;
    g.unit = t.unit;
    g.target = gl_target(t.target);
    gl_format(t.format, prepared.api, &g);
    // Every level explicitly, exactly the texels the interpreter samples; GL never generates.
    for (const scene::PreparedLevel& l : t.levels) g.levels.push_back({l.width, l.height, l.data, l.depth});
    g.min_filter = gl_filter(t.state.min_filter);
    g.mag_filter = gl_filter(t.state.mag_filter);
    g.wrap_s = gl_wrap(t.state.wrap_s);
    g.wrap_t = gl_wrap(t.state.wrap_t);
    g.wrap_r = gl_wrap(t.state.wrap_r);
    g.min_lod = t.state.min_lod;
    g.max_lod = t.state.max_lod;
    g.base_level = t.state.base_level;
    g.max_level = t.state.max_level;
    g.compare_mode = t.state.compare ? 0x884E /*GL_COMPARE_REF_TO_TEXTURE*/ : 0 /*GL_NONE*/;
    g.compare_func = gl_compare_func(t.state.compare_func);
    r.textures.push_back(std::move(g));
    r.uniforms.push_back({t.sampler, {double(t.unit)}});
  }
  return r;
}

EngineRun run_gl(reference::GlRenderer& renderer, const scene::Scene& scene, const scene::PreparedScene& prepared) {
  EngineRun run;
  run.name = renderer.name();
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

namespace {

class GlEngine : public Engine {
 public:
  GlEngine(const EngineInfo& info, const reference::OsmesaOptions& options) : Engine(info), options_(options) {}

  bool applies(const EngineInput&, std::string*) const override { return true; }

  EngineRun run(const EngineInput& in) override {
    if (!renderer_) renderer_ = reference::make_osmesa_renderer(options_);
    EngineRun r = run_gl(*renderer_, in.scene, in.prepared);
    r.name = name();
    return r;
  }

 private:
  reference::OsmesaOptions options_;
  std::unique_ptr<reference::GlRenderer> renderer_;
};

}  // namespace

std::unique_ptr<Engine> make_gl_engine(const EngineInfo& info, const reference::OsmesaOptions& options) {
  return std::make_unique<GlEngine>(info, options);
}

}  // namespace fragcheck::engines
