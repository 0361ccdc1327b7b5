// The texture-reference engine (texture_reference_engine.h). Its derivatives are fine
// differences (the pixel's row for d/dx, its column for d/dy), as the interpreter takes them, so
// both see the same fp32 coordinates and differ only in sampling arithmetic; pixels on an exact
// filter, level or texel boundary can still round to the other side, and
// judge_against_reference asks the lookup verifier about them.
#include "engines/texture_reference_engine.h"

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "base/stopwatch.h"
#include "engines/reference_texture.h"
#include "interp/framebuffer.h"
#include "reference/texture/lookup_verifier.h"
#include "reference/texture/sampler.h"
#include "reference/texture/sampler_3d.h"
#include "reference/texture/sampler_cube.h"

namespace fragcheck::engines {

namespace {

/// The sampler state and the API rules as reference/texture spells them. ES 2.0 has no LOD
/// range, base/max level or comparison: the reference refuses non-default values under kGles2,
/// and the interpreter applies them even to gles2 scenes (docs/scene-format.md), so such a
/// scene is sampled with ES 3.0's rules here.
reference::Api ref_api(const scene::PreparedScene& prepared, const texture::SamplerState& s) {
  if (prepared.api != interp::Api::kGles2) return reference::Api::kGles3;
  const texture::SamplerState d;
  bool es3_state = s.min_lod != d.min_lod || s.max_lod != d.max_lod || s.base_level != d.base_level ||
                   s.max_level != d.max_level || s.compare;
  return es3_state ? reference::Api::kGles3 : reference::Api::kGles2;
}

reference::SamplerState ref_sampler(const texture::SamplerState& s) {
  reference::SamplerState r;
  r.min = to_reference(s.min_filter);
  r.mag = to_reference(s.mag_filter);
  r.s = to_reference(s.wrap_s);
  r.t = to_reference(s.wrap_t);
  r.r = to_reference(s.wrap_r);
  r.min_lod = s.min_lod;
  r.max_lod = s.max_lod;
  r.base_level = s.base_level;
  r.max_level = s.max_level;
  r.compare = s.compare;
  r.compare_func = to_reference(s.compare_func);
  return r;
}

/// The prepared texture's levels.
const std::vector<scene::PreparedLevel>& levels_of(const scene::PreparedTexture& t) { return t.levels; }

/// Everything one case's lookups need, converted once.
struct RefTexture {
  texture::TextureTarget target = texture::TextureTarget::k2D;
  reference::Api api = reference::Api::kGles2;
  reference::SamplerState sampler;
  reference::Texture2D tex2d;      // 2D; for 2D arrays the level sizes (LOD only)
  reference::TextureCube cube;
  reference::Texture2DArray array;
  reference::Texture3D tex3d;
  bool bound = false;              // false: the sampler has no texture (samples (0,0,0,1))
};

RefTexture make_ref_texture(const scene::PreparedScene& prepared, const TextureCaseSpec& spec) {
  RefTexture r;
  r.target = spec.target;
  const scene::PreparedTexture* t = prepared.texture(spec.sampler);
  if (!t) return r;
  r.bound = true;
  if (t->target != spec.target)
    throw std::invalid_argument(std::string("texture_case.target is ") + texture::target_name(spec.target) +
                                " but sampler '" + spec.sampler + "' has a " + texture::target_name(t->target) +
                                " texture");
  r.api = ref_api(prepared, t->state);
  r.sampler = ref_sampler(t->state);
  for (const scene::PreparedLevel& l : levels_of(*t)) {
    switch (t->target) {
      case texture::TextureTarget::k2D:
        r.tex2d.levels.push_back(to_reference_level(l, t->format, 0, l.width, l.height, 1));
        break;
      case texture::TextureTarget::kCube:
        if (l.depth != texture::kCubeFaces) throw std::invalid_argument("a cube level without 6 faces");
        for (int f = 0; f < texture::kCubeFaces; ++f)
          r.cube.faces[size_t(f)].push_back(to_reference_level(l, t->format, size_t(f) * l.width * l.height, l.width, l.height, 1));
        break;
      case texture::TextureTarget::k2DArray: {
        r.array.levels.push_back(to_reference_level(l, t->format, 0, l.width, l.height, l.depth));
        reference::TextureLevel size_only;
        size_only.width = l.width;
        size_only.height = l.height;
        r.tex2d.levels.push_back(size_only);
        break;
      }
      case texture::TextureTarget::k3D:
        r.tex3d.levels.push_back(to_reference_level(l, t->format, 0, l.width, l.height, l.depth));
        break;
    }
  }
  return r;
}

/// A LookupValue's numbers, as the interpreter receives them (uniforms are fp32).
std::vector<double> resolve(const scene::PreparedScene& prepared, const LookupValue& v, size_t want, const char* what) {
  std::vector<double> out;
  if (v.uniform.empty()) {
    out = v.values;
  } else {
    const scene::PreparedUniform* u = nullptr;
    for (const scene::PreparedUniform& p : prepared.uniforms)
      if (p.name == v.uniform) u = &p;
    if (!u) throw std::invalid_argument(std::string(what) + ": uniform '" + v.uniform + "' is not set by the scene");
    size_t first = 0;
    if (v.index >= 0) {
      if (!u->type.is_array() || uint32_t(v.index) >= u->type.array_size)
        throw std::invalid_argument(std::string(what) + ": '" + v.uniform + "[" + std::to_string(v.index) +
                                    "]' is not an element of " + u->type.str());
      first = size_t(v.index) * u->type.element->slot_count();
    }
    out.assign(u->values.begin() + long(first), u->values.begin() + long(std::min(u->values.size(), first + want)));
    for (double& x : out) x = double(float(x));
  }
  if (out.size() != want)
    throw std::invalid_argument(std::string(what) + " needs " + std::to_string(want) + " number(s), got " +
                                std::to_string(out.size()));
  return out;
}

/// Where each captured input's values sit in a pixel's record.
struct InputSlots {
  std::vector<std::string> names;
  std::vector<uint32_t> offsets, sizes;
  int find(const std::string& n) const {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return int(i);
    return -1;
  }
};

InputSlots slots_of(const interp::FragmentCapture& c) {
  InputSlots s;
  s.names = c.inputs;
  s.offsets = c.offsets;
  for (size_t i = 0; i < c.offsets.size(); ++i)
    s.sizes.push_back((i + 1 < c.offsets.size() ? c.offsets[i + 1] : c.stride) - c.offsets[i]);
  return s;
}

/// The per-case evaluator: the reference lookup at one pixel, and the data the verifier needs.
class Evaluator {
 public:
  Evaluator(const scene::PreparedScene& prepared, const TextureCaseSpec& spec,
            const interp::FragmentCapture& capture)
      : spec_(spec), capture_(capture), tex_(make_ref_texture(prepared, spec)), slots_(slots_of(capture)) {
    for (const TextureLookup& l : spec.lookups) {
      Resolved r;
      int coord_slot = slots_.find(l.coord);
      if (coord_slot < 0) throw std::invalid_argument("the coordinate input '" + l.coord + "' was not captured");
      r.coord_slot = coord_slot;
      const int dims = spec.target == texture::TextureTarget::k2D ? 2 : 3;
      const int need = l.proj ? l.proj : dims;
      if (int(slots_.sizes[size_t(coord_slot)]) < need)
        throw std::invalid_argument("input '" + l.coord + "' has " + std::to_string(slots_.sizes[size_t(coord_slot)]) +
                                    " components; the lookup reads " + std::to_string(need));
      if (l.when) {
        r.when_slot = slots_.find(l.when->input);
        if (r.when_slot < 0 || uint32_t(l.when->component) >= slots_.sizes[size_t(r.when_slot)])
          throw std::invalid_argument("condition input '" + l.when->input + "' was not captured");
      }
      if (l.has_coord_add) {
        const size_t n = l.proj ? size_t(l.proj) : size_t(dims);
        std::vector<double> add = resolve(prepared, l.coord_add, n, "coord_add");
        for (size_t k = 0; k < n; ++k) r.add[k] = float(add[k]);
      }
      if (l.lod == TextureLookup::Lod::kBias) r.bias = resolve(prepared, l.bias, 1, "bias")[0];
      if (l.lod == TextureLookup::Lod::kLod) r.lod = resolve(prepared, l.lod_value, 1, "lod")[0];
      if (l.lod == TextureLookup::Lod::kGrad) {
        const size_t gd = spec.target == texture::TextureTarget::kCube || spec.target == texture::TextureTarget::k3D ? 3 : 2;
        std::vector<double> dx = resolve(prepared, l.dpdx, gd, "dPdx"), dy = resolve(prepared, l.dpdy, gd, "dPdy");
        for (size_t k = 0; k < gd; ++k) r.dx[int(k)] = dx[k], r.dy[int(k)] = dy[k];
      }
      resolved_.push_back(r);
    }
    if (tex_.bound) {
      switch (tex_.target) {
        case texture::TextureTarget::k2D: complete_ = reference::is_complete_2d(tex_.tex2d, tex_.sampler, tex_.api); break;
        case texture::TextureTarget::kCube: complete_ = reference::is_complete_cube(tex_.cube, tex_.sampler, tex_.api); break;
        case texture::TextureTarget::k2DArray:
          complete_ = reference::is_complete_2d_array(tex_.array, tex_.sampler, tex_.api);
          break;
        case texture::TextureTarget::k3D: complete_ = reference::is_complete_3d(tex_.tex3d, tex_.sampler, tex_.api); break;
      }
    }
    if (tex_.bound && spec.target == texture::TextureTarget::k2D) {
      // Offset lookups sample each level they read on its own (ES 3.0 §3.8.11: the offset is
      // in texels of that level), so keep every level as a one-level texture too.
      for (const reference::TextureLevel& l : tex_.tex2d.levels) single_levels_.push_back(reference::Texture2D{{l}});
    }
  }

  /// Which lookup applies at the pixel, or -1.
  int lookup_at(int x, int y) const {
    const float* rec = capture_.at(x, y);
    for (size_t i = 0; i < spec_.lookups.size(); ++i) {
      const auto& w = spec_.lookups[i].when;
      if (!w) return int(i);
      double v = rec[capture_.offsets[size_t(resolved_[i].when_slot)] + uint32_t(w->component)];
      if (v >= w->ge && v < w->lt) return int(i);
    }
    return -1;
  }

  /// The coordinate lookup `i` uses at a pixel (projected in double when proj).
  glm::dvec3 coord(size_t i, int x, int y) const {
    const float* in = capture_.at(x, y) + capture_.offsets[size_t(resolved_[i].coord_slot)];
    const TextureLookup& l = spec_.lookups[i];
    float c[4] = {0, 0, 0, 0};
    for (uint32_t k = 0; k < std::min<uint32_t>(4, slots_.sizes[size_t(resolved_[i].coord_slot)]); ++k)
      c[k] = in[k] + resolved_[i].add[k];  // fp32, as the shader adds
    glm::dvec3 p(c[0], c[1], spec_.target == texture::TextureTarget::k2D ? 0.0 : double(c[2]));
    if (l.proj) {
      double q = c[l.proj - 1];
      p.x /= q;
      p.y /= q;
      if (spec_.target != texture::TextureTarget::k2D) p.z /= q;
    }
    return p;
  }

  /// Whether the pixel's 2x2 quad is fully covered (its differences exist).
  bool quad_covered(int x, int y) const {
    int x0 = x & ~1, y0 = y & ~1;
    if (x0 + 1 >= capture_.width || y0 + 1 >= capture_.height) return false;
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        if (!capture_.covered[size_t(y0 + j) * capture_.width + size_t(x0 + k)]) return false;
    return true;
  }

  /// The pixel's fine derivatives of lookup i's coordinate: its row's difference for x, its
  /// column's for y (interp/exec.cpp lane_lod), in double from the fp32 coordinates.
  void derivatives(size_t i, int x, int y, glm::dvec3* dx, glm::dvec3* dy) const {
    int x0 = x & ~1, y0 = y & ~1;
    *dx = coord(i, x0 + 1, y) - coord(i, x0, y);
    *dy = coord(i, x, y0 + 1) - coord(i, x, y0);
  }

  bool needs_quad(size_t i) const {
    TextureLookup::Lod m = spec_.lookups[i].lod;
    return m == TextureLookup::Lod::kImplicit || m == TextureLookup::Lod::kBias;
  }

  /// λ_base for lookup i at the pixel (before bias and the LOD clamp).
  double lambda_base(size_t i, int x, int y, glm::dvec3 p) const {
    const Resolved& r = resolved_[i];
    glm::dvec3 dx = r.dx, dy = r.dy;
    if (needs_quad(i)) derivatives(i, x, y, &dx, &dy);
    switch (tex_.target) {
      case texture::TextureTarget::k2D:
      case texture::TextureTarget::k2DArray:
        return reference::lambda_base_2d(tex_.tex2d, tex_.sampler, tex_.api, glm::dvec2(dx), glm::dvec2(dy));
      case texture::TextureTarget::kCube:
        return reference::lambda_base_cube(tex_.cube, tex_.sampler, tex_.api, p, dx, dy);
      case texture::TextureTarget::k3D:
        return reference::lambda_base_3d(tex_.tex3d, tex_.sampler, tex_.api, dx, dy);
    }
    return 0;
  }

  /// The final λ of lookup i (bias, min/max LOD applied; an explicit LOD clamped too).
  double lambda(size_t i, int x, int y, glm::dvec3 p, double lambda_shift = 0) const {
    const Resolved& r = resolved_[i];
    if (spec_.lookups[i].lod == TextureLookup::Lod::kLod)
      return reference::final_lambda(r.lod + lambda_shift, 0.0, tex_.sampler, tex_.api);
    double bias = spec_.lookups[i].lod == TextureLookup::Lod::kBias ? r.bias : 0.0;
    return reference::final_lambda(lambda_base(i, x, y, p) + lambda_shift, bias, tex_.sampler, tex_.api);
  }

  /// Whether lookups read texels: a bound, complete texture (else they return (0,0,0,1)
  /// without a λ, which an incomplete texture may not even have a level for).
  bool reads_texels() const { return tex_.bound && complete_; }

  glm::dvec4 sample(size_t i, glm::dvec3 p, double lambda) const {
    if (!reads_texels()) return {0, 0, 0, 1};
    const TextureLookup& l = spec_.lookups[i];
    switch (tex_.target) {
      case texture::TextureTarget::k2D:
        if (l.has_offset) return sample_2d_offset(glm::dvec2(p), lambda, l.offset);
        return reference::sample_2d(tex_.tex2d, tex_.sampler, tex_.api, glm::dvec2(p), lambda);
      case texture::TextureTarget::kCube:
        return reference::sample_cube(tex_.cube, tex_.sampler, tex_.api, p, lambda);
      case texture::TextureTarget::k2DArray:
        if (l.has_offset) throw std::invalid_argument("offsets are implemented for 2D lookups only");
        return reference::sample_2d_array(tex_.array, tex_.sampler, tex_.api, p, lambda);
      case texture::TextureTarget::k3D:
        return reference::sample_3d(tex_.tex3d, tex_.sampler, tex_.api, p, lambda);
    }
    return {0, 0, 0, 1};
  }

  /// Whether the verifier admits `colour` for lookup i at the pixel (2D, no offset only).
  bool verify(size_t i, int x, int y, glm::dvec4 colour) const {
    if (!reads_texels()) return colour == glm::dvec4(0, 0, 0, 1);
    if (tex_.target != texture::TextureTarget::k2D || spec_.lookups[i].has_offset) return false;
    glm::dvec3 p = coord(i, x, y);
    // The interpreter computes λ in fp32 (differences, sqrt, log2: a few ulps each); 2^-12 of
    // a level covers that with room, and is far below any LOD step a case is built around.
    const double eps = 1.0 / 4096;
    glm::dvec2 lod(lambda(i, x, y, p, -eps), lambda(i, x, y, p, eps));
    // Both see the same fp32 coordinate; the interpreter's own u = s*w and projection are fp32.
    reference::CoordPrecision prec;
    prec.coord_bits = 22;
    prec.uvw_bits = 16;
    glm::dvec4 threshold(1.0 / 255.0);
    return reference::is_lookup_valid(tex_.tex2d, tex_.sampler, tex_.api, glm::dvec2(p), prec, lod, colour, threshold);
  }

  const RefTexture& texture() const { return tex_; }

 private:
  struct Resolved {
    int coord_slot = -1, when_slot = -1;
    std::array<float, 4> add{0, 0, 0, 0};
    double bias = 0, lod = 0;
    glm::dvec3 dx{0.0}, dy{0.0};
  };

  /// ES 3.0 §3.8.11 with texel offsets: u = s * w_level + δu in each level read.
  glm::dvec4 sample_2d_offset(glm::dvec2 st, double lambda, std::array<int, 2> off) const {
    if (!reference::is_complete_2d(tex_.tex2d, tex_.sampler, tex_.api)) return {0, 0, 0, 1};
    const reference::SamplerState& s = tex_.sampler;
    const int base = tex_.api == reference::Api::kGles2 ? 0 : s.base_level;
    const reference::TextureLevel& b = tex_.tex2d.levels[size_t(base)];
    bool mip = s.min != reference::Filter::kNearest && s.min != reference::Filter::kLinear;
    int q = base;
    if (mip) {
      int m = std::max(b.width, b.height), lg = 0;
      while (m > 1) m >>= 1, ++lg;
      q = std::min(base + lg, s.max_level);
    }
    reference::LevelSelection sel = reference::select_levels(s, tex_.api, base, q, lambda);
    auto within = [](reference::Filter f) {
      return f == reference::Filter::kNearest || f == reference::Filter::kNearestMipmapNearest ||
                     f == reference::Filter::kNearestMipmapLinear
                 ? reference::Filter::kNearest
                 : reference::Filter::kLinear;
    };
    auto level = [&](int d, reference::Filter f) {
      const reference::Texture2D& one = single_levels_[size_t(d)];
      reference::SamplerState ls;
      ls.min = ls.mag = f;
      ls.s = s.s;
      ls.t = s.t;
      const reference::TextureLevel& l = one.levels[0];
      glm::dvec2 shifted(st.x + off[0] / double(l.width), st.y + off[1] / double(l.height));
      // Offsets exist in ES 3.0 only, whose texel-index wraps apply.
      return reference::sample_2d(one, ls, reference::Api::kGles3, shifted, 0.0);
    };
    if (sel.magnified) return level(base, s.mag);
    glm::dvec4 c = level(sel.d1, within(s.min));
    if (sel.blend > 0) c = (1.0 - sel.blend) * c + sel.blend * level(sel.d2, within(s.min));
    return c;
  }

  const TextureCaseSpec& spec_;
  const interp::FragmentCapture& capture_;
  RefTexture tex_;
  InputSlots slots_;
  std::vector<Resolved> resolved_;
  std::vector<reference::Texture2D> single_levels_;
  bool complete_ = false;
};

uint8_t unorm8(double v) {
  if (!(v > 0)) return 0;  // NaN too
  if (v >= 1) return 255;
  return uint8_t(std::lround(v * 255.0));
}

}  // namespace

std::vector<std::string> texture_capture_inputs(const TextureCaseSpec& spec) {
  std::vector<std::string> in;
  auto add = [&](const std::string& n) {
    if (std::find(in.begin(), in.end(), n) == in.end()) in.push_back(n);
  };
  for (const TextureLookup& l : spec.lookups) {
    add(l.coord);
    if (l.when) add(l.when->input);
  }
  return in;
}

EngineRun run_texture_reference(const scene::Scene& scene, const scene::PreparedScene& prepared, const TextureCaseSpec& spec,
                                const interp::FragmentCapture& capture) {
  EngineRun run;
  run.name = "texture-reference";
  run.detail = "exact double lookups (reference/texture) on the interpreter's fragment inputs";
  if (capture.covered.empty()) {
    run.error = "the interpreter captured no fragment inputs";
    return run;
  }
  Stopwatch t0;
  try {
    Evaluator ev(prepared, spec, capture);
    run.setup_ms = t0.ms();
    Stopwatch t1;
    compare::EngineImage& img = run.image;
    img.width = scene.width;
    img.height = scene.height;
    img.exact_double = true;
    const size_t n = size_t(scene.width) * scene.height;
    img.rgba.assign(n * 4, 0.0f);
    img.covered.assign(n, 0);
    for (int y = 0; y < scene.height; ++y)
      for (int x = 0; x < scene.width; ++x) {
        const size_t pixel = size_t(y) * scene.width + x;
        if (!capture.covered[pixel]) continue;
        int i = ev.lookup_at(x, y);
        // No applicable lookup, or implicit derivatives whose quad neighbours were not drawn
        // (the capture has no helper pixels): left uncovered, so compare counts it apart.
        if (i < 0 || (ev.needs_quad(size_t(i)) && !ev.quad_covered(x, y))) continue;
        glm::dvec3 p = ev.coord(size_t(i), x, y);
        glm::dvec4 c = ev.reads_texels() ? ev.sample(size_t(i), p, ev.lambda(size_t(i), x, y, p)) : glm::dvec4(0, 0, 0, 1);
        for (int k = 0; k < 4; ++k) img.rgba[pixel * 4 + size_t(k)] = float(c[k]);
        img.covered[pixel] = 1;
      }
    img.rgba8.resize(n * 4);
    for (size_t k = 0; k < n * 4; ++k) img.rgba8[k] = unorm8(img.rgba[k]);
    run.render_ms = t1.ms();
  } catch (const std::exception& e) {
    run.error = e.what();
    return run;
  }
  run.total_ms = run.setup_ms + run.render_ms;
  run.ok = true;
  return run;
}

ReferenceJudgement judge_against_reference(const scene::Scene& scene, const scene::PreparedScene& prepared,
                                           const TextureCaseSpec& spec, const interp::FragmentCapture& capture,
                                           const compare::EngineImage& interp_image, const compare::EngineImage& reference_image) {
  ReferenceJudgement j;
  Evaluator ev(prepared, spec, capture);
  const size_t n = size_t(scene.width) * scene.height;
  for (size_t pixel = 0; pixel < n; ++pixel) {
    if (!reference_image.covered[pixel] || (!interp_image.covered.empty() && !interp_image.covered[pixel])) continue;
    ++j.compared;
    int steps = 0;
    for (int k = 0; k < 4; ++k)
      steps = std::max(steps, std::abs(int(interp_image.rgba8[pixel * 4 + size_t(k)]) -
                                       int(reference_image.rgba8[pixel * 4 + size_t(k)])));
    j.max_steps = std::max(j.max_steps, steps);
    const float* ic = &interp_image.rgba[pixel * 4];
    bool nan = false;
    for (int k = 0; k < 4; ++k) nan |= std::isnan(ic[k]) || std::isnan(reference_image.rgba[pixel * 4 + size_t(k)]);
    if (steps <= 1 && !nan) {
      ++j.within;
      continue;
    }
    const int x = int(pixel % size_t(scene.width)), y = int(pixel / size_t(scene.width));
    int i = ev.lookup_at(x, y);
    bool ok = false;
    try {
      ok = !nan && i >= 0 && ev.verify(size_t(i), x, y, glm::dvec4(ic[0], ic[1], ic[2], ic[3]));
    } catch (const std::exception&) {
      ok = false;  // a coordinate or LOD range the verifier cannot judge
    }
    if (ok) {
      ++j.boundary;
    } else {
      ++j.rejected;
      if (j.first_rejected.empty()) {
        char buf[256];
        const float* rc = &reference_image.rgba[pixel * 4];
        std::snprintf(buf, sizeof buf, "pixel (%d,%d): interp (%.4f %.4f %.4f %.4f), reference (%.4f %.4f %.4f %.4f)",
                      x, y, ic[0], ic[1], ic[2], ic[3], rc[0], rc[1], rc[2], rc[3]);
        j.first_rejected = buf;
      }
    }
  }
  return j;
}

namespace {

class TextureReferenceEngine : public Engine {
 public:
  using Engine::Engine;

  bool applies(const EngineInput& in, std::string* why) const override {
    if (in.texture_case) return true;
    *why = "the texture reference evaluates the lookups a texture case file describes "
           "(conformance/cases/texture); a plain scene has none";
    return false;
  }
  std::vector<std::string> capture_inputs(const EngineInput& in) const override {
    return in.texture_case ? texture_capture_inputs(*in.texture_case) : std::vector<std::string>{};
  }
  EngineRun run(const EngineInput& in) override {
    std::string why;
    if (!applies(in, &why)) return failed(why);
    if (!in.capture) return failed("the interpreter captured no fragment inputs");
    return run_texture_reference(in.scene, in.prepared, *in.texture_case, *in.capture);
  }
};

}  // namespace

std::unique_ptr<Engine> make_texture_reference_engine(const EngineInfo& info) {
  return std::make_unique<TextureReferenceEngine>(info);
}

}  // namespace fragcheck::engines
