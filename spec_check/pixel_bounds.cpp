// compute_pixel_bounds (pixel_bounds.h).
//
// How a fragment's inputs get their intervals. The specs bound each operation, but leave the
// interpolation of varyings and the rasterizer's snapping of vertices without a number, so the
// judge builds an input's interval around the interpreter's own interpolated value (captured
// per pixel) from three widths:
//  - the vertex shader's: each vertex is evaluated on intervals, and an interpolated value is
//    a convex combination of the vertices' values, so two implementations differ by at most
//    the widest vertex interval of that output;
//  - interpolation arithmetic: kInterpolationRelative of the output's largest vertex
//    magnitude (fragcheck's allowance; the specs give none);
//  - vertex snapping: GL ES lets a rasterizer snap vertices to SUBPIXEL_BITS >= 4 bits, so a
//    vertex may move by 2^-5 pixel on each axis; the value at a pixel then moves by at most
//    that distance times the varying's gradient, which the judge estimates from the
//    neighbouring pixels' captured values.
// A pixel next to one no fragment covers is an edge pixel: snapping may uncover it, so it is
// counted and not judged.
#include "spec_check/pixel_bounds.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>

#include "engines/evaluator_engine.h"
#include "interp/program.h"
#include "interp/uniforms.h"
#include "scene/prepared_scene.h"
#include "spec_check/interval_evaluator.h"

namespace fragcheck::spec_check {

namespace sb = reference::spec_bounds;

namespace {

constexpr double kInterpolationRelative = 1.0 / 65536;  // 2^-16 of the largest vertex value
constexpr double kSnapShift = 1.4142135623730951 / 32;  // 2^-5 px on each axis

Interval from_bits(uint32_t w, ir::ScalarType t) {
  switch (t) {
    case ir::ScalarType::kFloat: return Interval::point(double(std::bit_cast<float>(w)));
    case ir::ScalarType::kInt: return Interval::point(double(int32_t(w)));
    case ir::ScalarType::kUint: return Interval::point(double(w));
    case ir::ScalarType::kBool: return Interval::point(w ? 1 : 0);
  }
  return Interval::everything();
}

/// A value entering a stage at register r: converted to the register's precision.
Interval entering(const IntervalEvaluator& ev, const ir::Module& m, ir::Reg r, Interval v) {
  if (m.regs[r].type == ir::ScalarType::kFloat) v = sb::format_of(ev.precision_of(r)).convert(v);
  return v;
}

void set_uniforms(IntervalEvaluator& ev, const ir::Module& m, interp::UniformStore& store) {
  for (const ir::InterfaceVar& u : m.uniforms) {
    if (u.first == ir::kNoReg || !u.used) continue;
    const std::vector<uint32_t>* bits = store.values(u.name);
    if (!bits) continue;
    for (uint32_t k = 0; k < u.type.slot_count() && k < bits->size(); ++k) {
      const ir::Reg r = u.first + k;
      ev.set(r, entering(ev, m, r, from_bits((*bits)[k], m.regs[r].type)));
    }
  }
}

std::string place(const ir::Module& m, const Unbounded& u) {
  std::string s;
  if (u.loc.line) {
    s = (u.loc.file < m.files.size() ? m.files[u.loc.file] : "<shader>") + ":" + std::to_string(u.loc.line);
    if (u.loc.column) s += ":" + std::to_string(u.loc.column);
    s += ": ";
  }
  return s + u.why;
}

/// What the vertex stage contributes to each fragment input component: the widest vertex
/// interval and the largest magnitude, per varying name.
struct VaryingSpread {
  std::vector<double> width, magnitude;
  bool unbounded = false;
  std::string why;
};

struct Model {
  std::map<std::string, VaryingSpread> varyings;  // by link name
  std::string vertex_failure;                     // non-empty: every pixel unbounded
  double z_width = 0, w_width = 0;                // gl_FragCoord.z and .w
};

bool vertex_spread(const scene::Scene& scene, const ir::Module& vs, IntervalEvaluator& ev, Model* model) {
  const uint32_t count = scene.vertex_count;
  const ir::InterfaceVar* position = nullptr;
  for (const ir::InterfaceVar& o : vs.outputs)
    if (o.builtin == ir::Builtin::kPosition && o.first != ir::kNoReg) position = &o;
  for (uint32_t v = 0; v < count; ++v) {
    ev.reset();
    for (const ir::InterfaceVar& in : vs.inputs) {
      if (in.first == ir::kNoReg || !in.used) continue;
      const uint32_t slots = in.type.slot_count();
      const interp::VertexAttrib* a = nullptr;
      for (const interp::VertexAttrib& x : scene.attribs)
        if (x.name == in.name) a = &x;
      for (uint32_t k = 0; k < slots; ++k) {
        const ir::Reg r = in.first + k;
        double value = k == 3 ? 1.0 : 0.0;
        if (in.builtin == ir::Builtin::kVertexId) value = double(v);
        else if (in.builtin == ir::Builtin::kInstanceId) value = 0;
        else if (a && int(k) < a->components && size_t(v) * a->components + k < a->data.size())
          value = a->data[size_t(v) * a->components + k];
        ev.set(r, entering(ev, vs, r, Interval::point(value)));
      }
    }
    Unbounded why;
    if (!ev.run(&why)) {
      model->vertex_failure = "vertex " + std::to_string(v) + ": " + place(vs, why);
      return false;
    }
    for (const ir::InterfaceVar& o : vs.outputs) {
      if (o.first == ir::kNoReg) continue;
      VaryingSpread& s = model->varyings[ir::varying_link_name(o.name)];
      const uint32_t slots = o.type.slot_count();
      s.width.resize(slots, 0.0);
      s.magnitude.resize(slots, 0.0);
      for (uint32_t k = 0; k < slots; ++k) {
        const Interval& x = ev.get(o.first + k);
        if (!x.bounded()) {
          if (!s.unbounded) {
            const Unbounded& first = ev.first_unbounded_value();
            s.why = "vertex shader output " + o.name + " at vertex " + std::to_string(v) +
                    (first.known ? " (from " + place(vs, first) + ")" : "");
          }
          s.unbounded = true;
          continue;
        }
        s.width[k] = std::max(s.width[k], x.hi - x.lo);
        s.magnitude[k] = std::max({s.magnitude[k], std::fabs(x.lo), std::fabs(x.hi)});
      }
    }
    if (position) {
      const Interval z = ev.get(position->first + 2), w = ev.get(position->first + 3);
      const Interval zw = sb::div(z, w, sb::Precision::kHigh), iw = sb::div(Interval::point(1), w, sb::Precision::kHigh);
      if (zw.bounded()) model->z_width = std::max(model->z_width, 0.5 * (zw.hi - zw.lo));
      if (iw.bounded()) model->w_width = std::max(model->w_width, iw.hi - iw.lo);
    }
  }
  return true;
}

/// The colour output the judge reads: gl_FragColor, gl_FragData[0], or the user output at
/// location 0 (or the only one).
const ir::InterfaceVar* colour_output(const ir::Module& fs) {
  const ir::InterfaceVar* found = nullptr;
  int user = 0;
  for (const ir::InterfaceVar& o : fs.outputs) {
    if (o.first == ir::kNoReg) continue;
    if (o.builtin == ir::Builtin::kFragColor || o.builtin == ir::Builtin::kFragData) return &o;
    if (o.builtin == ir::Builtin::kNone) {
      ++user;
      if (o.location == 0 || (!found && o.location < 0)) found = &o;
    }
  }
  return found && (user == 1 || found->location == 0) ? found : nullptr;
}

uint8_t byte_below(double v) { return uint8_t(std::clamp(std::floor(std::clamp(v, 0.0, 1.0) * 255.0), 0.0, 255.0)); }
uint8_t byte_above(double v) { return uint8_t(std::clamp(std::ceil(std::clamp(v, 0.0, 1.0) * 255.0), 0.0, 255.0)); }

}  // namespace

size_t PixelBounds::count(PixelStatus s) const { return size_t(std::count(status.begin(), status.end(), s)); }

bool compute_pixel_bounds(const scene::Scene& original, int threads, PixelBounds* out, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  // The unrounded program: bounds are the spec's, not a policy's.
  scene::Scene scene = original;
  scene.precision = ir::PrecisionPolicy::kFp32;
  scene.ub = ir::UbPolicy::kOff;
  scene.binary64 = false;
  scene::PreparedScene prepared;
  Diagnostics diags;
  if (!scene::prepare_scene(scene, &prepared, &diags)) {
    *error = "the scene could not be prepared";
    for (const Diagnostic& d : diags) *error += "\n" + d.str();
    return false;
  }
  const interp::Program& program = *prepared.program;
  const ir::Module &vs = program.vertex(), &fs = program.fragment();
  const ir::InterfaceVar* colour = colour_output(fs);
  if (!colour || colour->type.slot_scalar(0) != ir::ScalarType::kFloat) {
    *error = "the fragment shader has no float colour output for draw buffer 0 to judge";
    return false;
  }

  std::vector<texture::Texture> textures(prepared.textures.size());
  std::array<const texture::Texture*, texture::kMaxTextureUnits> units{};
  interp::UniformStore store(program);
  for (const scene::PreparedUniform& u : prepared.uniforms) store.set(u.name, u.values);
  for (size_t i = 0; i < prepared.textures.size(); ++i) {
    if (!engines::interp_texture(prepared.textures[i], &textures[i], error)) return false;
    store.set(prepared.textures[i].sampler, {double(prepared.textures[i].unit)});
    units[size_t(prepared.textures[i].unit)] = &textures[i];
  }
  const texture::TextureRules rules = prepared.api == interp::Api::kGles2   ? texture::es2_rules()
                                      : prepared.api == interp::Api::kGles3 ? texture::es3_rules()
                                                                            : texture::desktop_rules();

  Model model;
  {
    IntervalEvaluator ev(vs, units, rules);
    set_uniforms(ev, vs, store);
    ev.keep_as_initial();
    vertex_spread(scene, vs, ev, &model);
  }

  // The interpreter's inputs and coverage at every pixel.
  std::vector<const ir::InterfaceVar*> inputs;
  std::vector<std::string> names;
  for (const ir::InterfaceVar& in : fs.inputs)
    if (in.first != ir::kNoReg && in.used) {
      inputs.push_back(&in);
      names.push_back(in.name);
    }
  interp::FragmentCapture capture;
  capture.inputs = names;
  if (!engines::capture_fragment_inputs(scene, prepared, threads, names, &capture, error)) return false;

  PixelBounds& b = *out;
  b.width = capture.width;
  b.height = capture.height;
  b.channels = int(std::min<uint32_t>(4, colour->type.slot_count()));
  const size_t pixels = size_t(b.width) * b.height;
  b.status.assign(pixels, PixelStatus::kNotCovered);
  b.lo.assign(pixels * 4, 0);
  b.hi.assign(pixels * 4, 255);
  b.reason.assign(pixels, 0);
  b.reasons.clear();
  auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < b.width && y < b.height; };
  // Beyond the framebuffer counts as covered: the viewport does not move when vertices snap.
  auto covered = [&](int x, int y) { return !inside(x, y) || capture.covered[size_t(y) * b.width + x]; };
  // The largest change of component `index` towards a neighbour inside the framebuffer.
  auto step_to = [&](int x, int y, int dx, int dy, uint32_t index, double c) {
    double g = 0;
    for (int s : {-1, 1})
      if (inside(x + s * dx, y + s * dy)) g = std::max(g, std::fabs(capture.at(x + s * dx, y + s * dy)[index] - c));
    return g;
  };

  const int workers = std::max(1, threads > 0 ? threads : int(std::thread::hardware_concurrency()));
  std::vector<std::vector<std::pair<size_t, std::string>>> unbounded(static_cast<size_t>(workers));
  auto work = [&](int worker) {
    IntervalEvaluator ev(fs, units, rules);
    set_uniforms(ev, fs, store);
    ev.keep_as_initial();
    for (int y = worker; y < b.height; y += workers)
      for (int x = 0; x < b.width; ++x) {
        const size_t pixel = size_t(y) * b.width + x;
        if (!capture.covered[pixel]) continue;
        if (!covered(x - 1, y) || !covered(x + 1, y) || !covered(x, y - 1) || !covered(x, y + 1)) {
          b.status[pixel] = PixelStatus::kEdge;
          continue;
        }
        std::string failure = model.vertex_failure;
        ev.reset();
        // No inputs: an empty record (at() would index an empty vector).
        const float* rec = capture.stride ? capture.at(x, y) : nullptr;
        for (size_t i = 0; i < inputs.size() && failure.empty(); ++i) {
          const ir::InterfaceVar& in = *inputs[i];
          const uint32_t base = capture.offsets[i];
          const VaryingSpread* spread = nullptr;
          auto it = model.varyings.find(in.name);
          if (it != model.varyings.end()) spread = &it->second;
          if (spread && spread->unbounded) failure = spread->why;
          if (in.builtin == ir::Builtin::kPointCoord) failure = "gl_PointCoord (points are not judged)";
          for (uint32_t k = 0; k < in.type.slot_count() && failure.empty(); ++k) {
            const ir::Reg r = in.first + k;
            const double c = rec[base + k];
            if (fs.regs[r].type != ir::ScalarType::kFloat) {
              ev.set(r, Interval::point(c));  // flat integers and gl_FrontFacing: exact
              continue;
            }
            double width = 0;
            if (in.builtin == ir::Builtin::kFragCoord) {
              if (k < 2) {
                ev.set(r, Interval::point(k == 0 ? x + 0.5 : y + 0.5));
                continue;
              }
              width = (k == 2 ? model.z_width : model.w_width) + kInterpolationRelative * std::fabs(c);
            } else if (spread && k < spread->width.size()) {
              width = spread->width[k];
              if (in.interpolation != ir::Interpolation::kFlat) {
                width += kInterpolationRelative * spread->magnitude[k];
                // The gradient from the neighbours, each covered (not an edge pixel).
                width += kSnapShift * std::hypot(step_to(x, y, 1, 0, base + k, c), step_to(x, y, 0, 1, base + k, c));
              }
            }
            ev.set(r, entering(ev, fs, r, Interval::of(c - width, c + width)));
          }
        }
        Unbounded why;
        bool ok = failure.empty() && ev.run(&why);
        if (failure.empty() && !ok) failure = place(fs, why);
        for (int k = 0; k < b.channels && ok; ++k) {
          const Interval& v = ev.get(colour->first + uint32_t(k));
          // NaN, or no bound on either side, allows any byte: that judges nothing.
          if (v.nan || !v.has_numbers() || (std::isinf(v.lo) && std::isinf(v.hi))) {
            ok = false;
            const Unbounded& first = ev.first_unbounded_value();
            failure = "output component " + std::to_string(k) + " unbounded" +
                      (first.known ? " (from " + place(fs, first) + ")" : "");
            break;
          }
          // Infinite bounds clamp like any other value (RGBA8 conversion clamps to [0, 1]).
          b.lo[pixel * 4 + size_t(k)] = byte_below(v.lo);
          b.hi[pixel * 4 + size_t(k)] = byte_above(v.hi);
        }
        if (ok) {
          b.status[pixel] = PixelStatus::kBounded;
        } else {
          b.status[pixel] = PixelStatus::kUnbounded;
          unbounded[size_t(worker)].push_back({pixel, failure});
        }
      }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  // Distinct reasons, in the order of the first pixel each explains (at most 1000 texts;
  // further ones share the last).
  std::map<std::string, uint16_t> index;
  for (const auto& list : unbounded)
    for (const auto& [pixel, why] : list) {
      auto it = index.find(why);
      if (it == index.end() && b.reasons.size() < 1000) {
        it = index.emplace(why, uint16_t(b.reasons.size())).first;
        b.reasons.push_back(why);
      }
      b.reason[pixel] = it == index.end() ? uint16_t(b.reasons.size() - 1) : it->second;
    }
  b.evaluate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return true;
}

}  // namespace fragcheck::spec_check
