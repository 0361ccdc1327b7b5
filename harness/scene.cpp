#include "harness/scene.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "frontend/frontend.h"
#include "harness/image_io.h"
#include "interp/program.h"
#include "interp/uniforms.h"

namespace fragcheck::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool read_file(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  *out = s.str();
  return true;
}

/// Line of "key" in the scene text, to point a field error at its line. A path of keys finds
/// each one after the previous ("samplers", "s_tex0", "min_filter"), so a key that occurs in
/// several objects is found in the right one; the line of the deepest key found is returned.
int line_of_key(const std::string& text, const std::vector<std::string>& path) {
  size_t at = std::string::npos, from = 0;
  for (const std::string& key : path) {
    if (key.empty()) continue;
    size_t pos = text.find("\"" + key + "\"", from);
    if (pos == std::string::npos) break;
    at = from = pos;
  }
  if (at == std::string::npos) return 0;
  return 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
}

struct SceneErrors {
  const Scene& scene;
  Diagnostics* diags;
  void error(const std::vector<std::string>& path, const std::string& msg, Severity sev = Severity::kError) {
    Diagnostic d;
    d.severity = sev;
    d.file = scene.path;
    d.line = line_of_key(scene.text, path);
    d.message = msg;
    diags->push_back(d);
  }
  void error(const std::string& key, const std::string& msg, Severity sev = Severity::kError) {
    error(std::vector<std::string>{key}, msg, sev);
  }
  void error(const char* key, const std::string& msg, Severity sev = Severity::kError) {
    error(std::vector<std::string>{key}, msg, sev);
  }
};

/// An integer field in [lo, hi]: JSON floats ("width": 1e10) and strings are errors, not
/// conversions.
bool int_field(SceneErrors& err, const json& obj, const std::vector<std::string>& path, int64_t def,
               int64_t lo, int64_t hi, int64_t* out) {
  const std::string& key = path.back();
  if (!obj.contains(key)) {
    *out = def;
    return true;
  }
  const json& v = obj[key];
  bool in_range = false;
  if (v.is_number_unsigned()) {
    in_range = v.get<uint64_t>() <= uint64_t(hi);
    *out = in_range ? int64_t(v.get<uint64_t>()) : hi;
  } else if (v.is_number_integer()) {
    *out = v.get<int64_t>();
    in_range = *out >= lo && *out <= hi;
  } else {
    err.error(path, "'" + key + "' must be an integer");
    return false;
  }
  if (in_range && *out >= lo) return true;
  err.error(path, "'" + key + "' is " + v.dump() + "; it must be in " + std::to_string(lo) + ".." + std::to_string(hi));
  return false;
}

std::string resolve(const std::string& scene_path, const std::string& rel) {
  fs::path p(rel);
  if (p.is_absolute()) return rel;
  return (fs::path(scene_path).parent_path() / p).lexically_normal().string();
}

bool flatten(const ir::Type& t, const json& v, std::vector<double>& out, std::string* why) {
  switch (t.kind) {
    case ir::Type::Kind::kArray: {
      if (!v.is_array() || v.size() != t.array_size) {
        *why = "expected an array of " + std::to_string(t.array_size) + " " + t.element->str();
        return false;
      }
      for (const json& e : v)
        if (!flatten(*t.element, e, out, why)) return false;
      return true;
    }
    case ir::Type::Kind::kStruct: {
      if (!v.is_object()) {
        *why = "expected an object with the fields of " + t.str();
        return false;
      }
      for (const ir::StructField& f : *t.fields) {
        if (!v.contains(f.name)) {
          *why = "missing field '" + f.name + "'";
          return false;
        }
        if (!flatten(f.type, v[f.name], out, why)) return false;
      }
      return true;
    }
    default: {
      std::vector<double> nums;
      std::function<bool(const json&)> walk = [&](const json& j) {
        if (j.is_number()) nums.push_back(j.get<double>());
        else if (j.is_boolean()) nums.push_back(j.get<bool>() ? 1 : 0);
        else if (j.is_array()) {
          for (const json& e : j)
            if (!walk(e)) return false;
        } else return false;
        return true;
      };
      if (!walk(v) || nums.size() != t.slot_count()) {
        *why = "expected " + std::to_string(t.slot_count()) + " number(s) for " + t.str() +
               (t.is_matrix() ? " (column-major)" : "");
        return false;
      }
      out.insert(out.end(), nums.begin(), nums.end());
      return true;
    }
  }
}

}  // namespace

bool load_scene(const std::string& path, Scene* scene, Diagnostics* diags) {
  scene->path = path;
  if (!read_file(path, &scene->text)) {
    diags->push_back(Diagnostic{Severity::kError, path, 0, 0, "cannot read scene file"});
    return false;
  }
  SceneErrors err{*scene, diags};
  json j;
  try {
    j = json::parse(scene->text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    size_t byte = std::min(e.byte, scene->text.size());
    int line = 1 + int(std::count(scene->text.begin(), scene->text.begin() + long(byte ? byte - 1 : 0), '\n'));
    size_t bol = scene->text.rfind('\n', byte ? byte - 1 : 0);
    int col = int(byte - (bol == std::string::npos ? 0 : bol + 1));
    diags->push_back(Diagnostic{Severity::kError, path, line, std::max(1, col), std::string("invalid JSON: ") + e.what()});
    return false;
  } catch (const json::exception& e) {
    // Not a parse_error: "number overflow parsing '1e400'" (out_of_range) has no position,
    // so find the quoted text.
    std::string what = e.what();
    size_t q1 = what.rfind('\'', what.size() - 2), q2 = what.size() - 1;
    int line = 0, col = 0;
    if (q1 != std::string::npos && what.back() == '\'' && q2 > q1 + 1) {
      size_t at = scene->text.find(what.substr(q1 + 1, q2 - q1 - 1));
      if (at != std::string::npos) {
        line = 1 + int(std::count(scene->text.begin(), scene->text.begin() + long(at), '\n'));
        size_t bol = scene->text.rfind('\n', at);
        col = int(at - (bol == std::string::npos ? 0 : bol + 1)) + 1;
      }
    }
    diags->push_back(Diagnostic{Severity::kError, path, line, col, "invalid JSON: " + what});
    return false;
  }
  if (!j.is_object()) {
    err.error("", "the scene must be a JSON object");
    return false;
  }
  // The field being read, for json exceptions (a string where a number belongs, ...).
  std::vector<std::string> field;
  try {
    int64_t w = 0, h = 0;
    if (!int_field(err, j, {"width"}, 256, 1, kMaxImageSize, &w) ||
        !int_field(err, j, {"height"}, 256, 1, kMaxImageSize, &h))
      return false;
    scene->width = int(w);
    scene->height = int(h);
    if (uint64_t(w) * uint64_t(h) > kMaxPixels) {
      err.error("width", "image size " + std::to_string(w) + "x" + std::to_string(h) + " has more than " +
                             std::to_string(kMaxPixels) + " pixels");
      return false;
    }
    for (const char* key : {"vertex_shader", "fragment_shader"}) {
      if (!j.contains(key) || !j[key].is_string()) {
        err.error(key, std::string("missing string field '") + key + "'");
        return false;
      }
    }
    scene->vertex_shader = resolve(path, j["vertex_shader"]);
    scene->fragment_shader = resolve(path, j["fragment_shader"]);
    field = {"clear_color"};
    if (j.contains("clear_color")) {
      const json& c = j["clear_color"];
      if (!c.is_array() || c.size() != 4) {
        err.error("clear_color", "clear_color must be 4 numbers");
        return false;
      }
      for (int k = 0; k < 4; ++k) scene->clear_color[k] = c[k].get<float>();
    }
    field = {"depth_test"};
    scene->depth_test = j.value("depth_test", false);
    field = {"api"};
    scene->api = j.value("api", "");
    if (!scene->api.empty() && scene->api != "gles2" && scene->api != "gles3" && scene->api != "gl") {
      err.error("api", "api must be gles2, gles3 or gl");
      return false;
    }
    field = {"cull"};
    std::string cull = j.value("cull", "none");
    if (cull == "back") scene->cull = interp::RenderState::Cull::kBack;
    else if (cull == "front") scene->cull = interp::RenderState::Cull::kFront;
    else if (cull != "none") {
      err.error("cull", "cull must be none, back or front");
      return false;
    }
    field = {"geometry"};
    const json& g = j.value("geometry", json::object());
    std::string type = g.value("type", "triangles");
    if (type == "fullscreen_quad") {
      // Two triangles covering NDC [-1,1]^2, with texture coordinates [0,1]^2.
      interp::VertexAttrib pos{g.value("position", "position"), 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1}};
      interp::VertexAttrib tc{g.value("texcoord", "texcoord"), 2, {0, 0, 1, 0, 0, 1, 1, 1}};
      scene->attribs = {pos, tc};
      scene->indices = {0, 1, 2, 2, 1, 3};
      scene->vertex_count = 4;
    } else if (type == "triangles" || type == "triangle_strip" || type == "triangle_fan") {
      scene->topology = type == "triangles" ? interp::Topology::kTriangles
                        : type == "triangle_strip" ? interp::Topology::kTriangleStrip
                                                   : interp::Topology::kTriangleFan;
      const json& attrs = g.value("attributes", json::object());
      uint32_t count = 0;
      bool first = true;
      for (auto it = attrs.begin(); it != attrs.end(); ++it) {
        interp::VertexAttrib a;
        a.name = it.key();
        field = {"attributes", a.name};
        int64_t components = 0;
        if (!it.value().is_object()) {
          err.error(field, "attribute '" + a.name + "' must be an object with \"components\" and \"data\"");
          return false;
        }
        if (!int_field(err, it.value(), {"attributes", a.name, "components"}, 4, 1, 16, &components)) return false;
        a.components = int(components);
        if (!it.value().contains("data") || !it.value()["data"].is_array()) {
          err.error(field, "attribute '" + a.name + "' needs a \"data\" array");
          return false;
        }
        for (const json& x : it.value().at("data")) {
          if (!x.is_number() || !std::isfinite(x.get<double>()) || std::abs(x.get<double>()) > 3.4028234663852886e38) {
            err.error(field, "attribute '" + a.name + "' has a non-numeric or non-finite value");
            return false;
          }
          a.data.push_back(x.get<float>());
        }
        if (a.data.size() % size_t(a.components)) {
          err.error(field, "attribute '" + a.name + "' has " + std::to_string(a.data.size()) +
                                " values, not a multiple of its " + std::to_string(a.components) + " components");
          return false;
        }
        uint32_t n = uint32_t(a.data.size() / size_t(a.components));
        if (!first && n != count) {
          err.error(field, "attribute '" + a.name + "' has " + std::to_string(n) + " vertices, others have " + std::to_string(count));
          return false;
        }
        count = n;
        first = false;
        scene->attribs.push_back(std::move(a));
      }
      if (count > kMaxVertices) {
        err.error("attributes", "too many vertices (limit " + std::to_string(kMaxVertices) + ")");
        return false;
      }
      scene->vertex_count = count;
      field = {"geometry", "indices"};
      if (g.contains("indices")) {
        if (!g["indices"].is_array()) {
          err.error(field, "indices must be an array of integers");
          return false;
        }
        for (const json& x : g["indices"]) {
          if (!x.is_number_integer()) {
            err.error(field, "index " + x.dump() + " is not an integer");
            return false;
          }
          int64_t i = x.is_number_unsigned() && x.get<uint64_t>() > uint64_t(INT64_MAX) ? INT64_MAX : x.get<int64_t>();
          if (i < 0 || uint64_t(i) >= count) {
            err.error("indices", "index " + std::to_string(i) + " is outside the " + std::to_string(count) + " vertices");
            return false;
          }
          scene->indices.push_back(uint32_t(i));
        }
      }
    } else {
      err.error("type", "unknown geometry type '" + type + "' (fullscreen_quad, triangles, triangle_strip, triangle_fan)");
      return false;
    }
    field = {"uniforms"};
    if (j.contains("uniforms")) {
      if (!j["uniforms"].is_object()) {
        err.error(field, "uniforms must be an object mapping names to values");
        return false;
      }
      scene->uniforms = j["uniforms"];
    }
    field = {"samplers"};
    if (j.contains("samplers")) {
      if (!j["samplers"].is_object()) {
        err.error(field, "samplers must be an object mapping sampler names to textures");
        return false;
      }
      for (auto it = j["samplers"].begin(); it != j["samplers"].end(); ++it) {
        SamplerBinding b;
        b.field = "samplers." + it.key();
        field = {"samplers", it.key()};
        const json& s = it.value();
        if (!s.is_object() || !s.contains("image") || !s["image"].is_string()) {
          err.error(field, "sampler '" + it.key() + "' needs an \"image\" file");
          return false;
        }
        b.image = resolve(path, s["image"]);
        auto filt = [&](const char* key, interp::Filter* f) {
          if (!s.contains(key)) return true;
          if (s[key].is_string() && interp::parse_filter(s[key].get<std::string>(), f)) return true;
          err.error({"samplers", it.key(), key}, "sampler '" + it.key() + "': unknown filter " + s[key].dump() +
                                                     " (nearest, linear, nearest_mipmap_nearest, linear_mipmap_nearest, "
                                                     "nearest_mipmap_linear, linear_mipmap_linear)");
          return false;
        };
        auto wrap = [&](const char* key, interp::Wrap* w) {
          if (!s.contains(key)) return true;
          if (s[key].is_string() && interp::parse_wrap(s[key].get<std::string>(), w)) return true;
          err.error({"samplers", it.key(), key}, "sampler '" + it.key() + "': unknown wrap mode " + s[key].dump() +
                                                     " (repeat, clamp_to_edge, mirrored_repeat)");
          return false;
        };
        if (!filt("min_filter", &b.state.min_filter) || !filt("mag_filter", &b.state.mag_filter) ||
            !wrap("wrap_s", &b.state.wrap_s) || !wrap("wrap_t", &b.state.wrap_t))
          return false;
        scene->samplers[it.key()] = b;
      }
    }
  } catch (const json::exception& e) {
    std::string where = field.empty() ? "" : " in '" + field.back() + "'";
    err.error(field, "malformed scene" + where + ": " + e.what());
    return false;
  }
  return true;
}

bool render_scene(const Scene& scene, int threads, interp::Framebuffer* fb, StageTimes* times,
                  Diagnostics* diags) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  SceneErrors err{scene, diags};
  frontend::ShaderSource vs, fsrc;
  vs.name = scene.vertex_shader;
  fsrc.name = scene.fragment_shader;
  if (!read_file(vs.name, &vs.text)) {
    err.error("vertex_shader", "cannot read vertex shader '" + vs.name + "'");
    return false;
  }
  if (!read_file(fsrc.name, &fsrc.text)) {
    err.error("fragment_shader", "cannot read fragment shader '" + fsrc.name + "'");
    return false;
  }
  auto t0 = Clock::now();
  frontend::BuildResult built = frontend::build_program(vs, fsrc, frontend::CompileOptions{});
  diags->insert(diags->end(), built.diagnostics.begin(), built.diagnostics.end());
  if (!built.ok()) return false;
  interp::Program program(std::move(built.vertex), std::move(built.fragment));
  times->compile_ms = ms(t0);

  interp::UniformStore store(program);
  for (auto it = scene.uniforms.begin(); it != scene.uniforms.end(); ++it) {
    const interp::ProgramUniform* u = program.find_uniform(it.key());
    if (!u) {
      err.error({"uniforms", it.key()}, "uniform '" + it.key() + "' is not declared by the shaders; ignored", Severity::kWarning);
      continue;
    }
    std::vector<double> flat;
    std::string why;
    if (!flatten(u->type, it.value(), flat, &why)) {
      err.error({"uniforms", it.key()}, "uniform '" + it.key() + "' (" + u->type.str() + "): " + why);
      return false;
    }
    store.set(it.key(), flat);
  }
  auto t1 = Clock::now();
  std::vector<interp::Texture2D> textures(scene.samplers.size());
  interp::DrawCall call;
  int unit = 0;
  for (const auto& [name, b] : scene.samplers) {
    const interp::ProgramUniform* u = program.find_uniform(name);
    if (!u) {
      err.error({"samplers", name}, "sampler '" + name + "' is not declared by the shaders; ignored", Severity::kWarning);
      continue;
    }
    if (!u->used) continue;  // DCE found no lookup through it: do not load the image
    if (unit >= interp::kMaxTextureUnits) {
      err.error({"samplers", name}, "more than " + std::to_string(interp::kMaxTextureUnits) +
                                        " samplers are used; sampler '" + name + "' has no texture unit");
      return false;
    }
    interp::Texture2D& tex = textures[size_t(unit)];
    std::string why;
    if (!load_texture(b.image, &tex, &why)) {
      err.error({"samplers", name}, b.field + ": " + why);
      return false;
    }
    tex.sampler = b.state;
    store.set(name, {double(unit)});
    call.textures[size_t(unit)] = &tex;
    ++unit;
  }
  for (const interp::ProgramUniform& u : program.uniforms())
    if (u.type.is_sampler() && u.used && !scene.samplers.count(u.name))
      err.error("samplers", "sampler '" + u.name + "' has no texture bound; it samples (0, 0, 0, 1)", Severity::kWarning);
  times->textures_ms = ms(t1);

  call.topology = scene.topology;
  call.attribs = scene.attribs;
  call.indices = scene.indices;
  call.count = scene.indices.empty() ? scene.vertex_count : uint32_t(scene.indices.size());
  call.uniforms = &store;
  *fb = interp::Framebuffer(scene.width, scene.height, program.draw_buffer_count());
  fb->clear_color(scene.clear_color);
  interp::RenderState state;
  // The texture rules of the API the shaders are written for, unless the scene says otherwise.
  const ir::Module& fsm = program.fragment();
  state.api = !fsm.es ? interp::Api::kDesktopGl : fsm.version >= 300 ? interp::Api::kGles3 : interp::Api::kGles2;
  if (scene.api == "gles2") state.api = interp::Api::kGles2;
  else if (scene.api == "gles3") state.api = interp::Api::kGles3;
  else if (scene.api == "gl") state.api = interp::Api::kDesktopGl;
  state.threads = threads;
  state.depth_test = scene.depth_test;
  state.cull = scene.cull;
  interp::DrawResult r = interp::draw(program, call, state, *fb);
  times->vertex_ms = r.stats.vertex_ms;
  times->fragment_ms = r.stats.fragment_ms;
  diags->insert(diags->end(), r.diagnostics.begin(), r.diagnostics.end());
  return r.ok;
}

}  // namespace fragcheck::harness
