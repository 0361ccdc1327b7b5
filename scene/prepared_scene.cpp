#include "scene/prepared_scene.h"

#include <functional>

#include "base/stopwatch.h"
#include "frontend/frontend.h"
#include "scene/fields.h"
#include "scene/prepare_texture.h"

namespace fragcheck::scene {

using nlohmann::json;
using namespace detail;

namespace {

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

void leaves(const ir::Type& t, const std::string& name, const double* values, std::vector<UniformLeaf>* out) {
  if (t.is_array()) {
    uint32_t per = t.element->slot_count();
    for (uint32_t i = 0; i < t.array_size; ++i)
      leaves(*t.element, name + "[" + std::to_string(i) + "]", values + size_t(i) * per, out);
  } else if (t.is_struct()) {
    uint32_t off = 0;
    for (const ir::StructField& f : *t.fields) {
      leaves(f.type, name + "." + f.name, values + off, out);
      off += f.type.slot_count();
    }
  } else {
    out->push_back({name, std::vector<double>(values, values + t.slot_count())});
  }
}

}  // namespace

const PreparedTexture* PreparedScene::texture(const std::string& sampler) const {
  for (const PreparedTexture& t : textures)
    if (t.sampler == sampler) return &t;
  return nullptr;
}

std::vector<UniformLeaf> uniform_leaves(const PreparedUniform& u) {
  std::vector<UniformLeaf> out;
  leaves(u.type, u.name, u.values.data(), &out);
  return out;
}

bool prepare_scene(const Scene& scene, PreparedScene* out, Diagnostics* diags) {
  SceneErrors err{scene, diags};
  Stopwatch t0;
  std::string why;
  if (!read_text_file(scene.vertex_shader, &out->vertex_text, &why)) {
    err.error("vertex_shader", "cannot read vertex shader '" + scene.vertex_shader + "': " + why);
    return false;
  }
  if (!read_text_file(scene.fragment_shader, &out->fragment_text, &why)) {
    err.error("fragment_shader", "cannot read fragment shader '" + scene.fragment_shader + "': " + why);
    return false;
  }
  out->read_ms = t0.ms();
  Stopwatch t1;
  frontend::CompileOptions options;
  options.precision = scene.precision;
  options.ub = scene.ub;
  options.precision_exempt = scene.precision_exempt;
  options.precision_exempt_interface = scene.precision_exempt_interface;
  options.precision_exempt_vertex = scene.precision_exempt_vertex;
  options.binary64 = scene.binary64;
  frontend::BuildResult built = frontend::build_program({out->vertex_text, scene.vertex_shader},
                                                        {out->fragment_text, scene.fragment_shader}, options);
  diags->insert(diags->end(), built.diagnostics.begin(), built.diagnostics.end());
  if (!built.ok()) return false;
  out->program = std::make_unique<interp::Program>(std::move(built.vertex), std::move(built.fragment));
  out->compile_ms = t1.ms();
  const interp::Program& program = *out->program;
  const ir::Module& fsm = program.fragment();
  // The texture rules of the API the shaders are written for, unless the scene says otherwise.
  out->api = !fsm.es ? interp::Api::kDesktopGl : fsm.version >= 300 ? interp::Api::kGles3 : interp::Api::kGles2;
  if (scene.api == "gles2") out->api = interp::Api::kGles2;
  else if (scene.api == "gles3") out->api = interp::Api::kGles3;
  else if (scene.api == "gl") out->api = interp::Api::kDesktopGl;

  for (auto it = scene.uniforms.begin(); it != scene.uniforms.end(); ++it) {
    const interp::ProgramUniform* u = program.find_uniform(it.key());
    if (!u) {
      err.error({"uniforms", it.key()}, "uniform '" + it.key() + "' is not declared by the shaders; ignored",
                Severity::kWarning);
      continue;
    }
    PreparedUniform pu{it.key(), u->type, {}};
    std::string why;
    if (it.value().is_string()) {
      // A binding to scene data: only float scalars, vectors and matrices take one.
      std::string binding = it.value().get<std::string>();
      if (!derived_uniform(scene, binding, &pu.values, &why)) {
        err.error({"uniforms", it.key()}, "uniform '" + it.key() + "': " + why);
        return false;
      }
      if (u->type.is_array() || u->type.is_struct() || u->type.is_sampler() ||
          u->type.scalar != ir::ScalarType::kFloat || pu.values.size() != u->type.slot_count()) {
        err.error({"uniforms", it.key()}, "uniform '" + it.key() + "' is " + u->type.str() + " but '" + binding +
                                              "' gives " + std::to_string(pu.values.size()) + " float(s)");
        return false;
      }
      if (!scene.camera.given &&
          (binding == "view" || binding == "projection" || binding == "view_projection" || binding == "model_view" ||
           binding == "model_view_projection" || binding == "eye_position" || binding == "eye_normal_matrix"))
        err.error({"uniforms", it.key()}, "uniform '" + it.key() + "' is bound to '" + binding +
                                              "' but the scene has no camera; the identity is used",
                  Severity::kWarning);
    } else if (!flatten(u->type, it.value(), pu.values, &why)) {
      err.error({"uniforms", it.key()}, "uniform '" + it.key() + "' (" + u->type.str() + "): " + why);
      return false;
    }
    out->uniforms.push_back(std::move(pu));
  }

  Stopwatch t2;
  int unit = 0;
  for (const auto& [name, b] : scene.samplers) {
    const interp::ProgramUniform* u = program.find_uniform(name);
    if (!u) {
      err.error({"samplers", name}, "sampler '" + name + "' is not declared by the shaders; ignored", Severity::kWarning);
      continue;
    }
    bool for_oracle = scene.material && scene.material->diffuse_texture == name;
    if (!u->used && !for_oracle) continue;  // DCE found no lookup through it: do not load the image
    if (!u->type.is_sampler()) {
      err.error({"samplers", name}, "'" + name + "' is a " + u->type.str() + ", not a sampler");
      return false;
    }
    if (unit >= texture::kMaxTextureUnits) {
      err.error({"samplers", name}, "more than " + std::to_string(texture::kMaxTextureUnits) +
                                        " samplers are used; sampler '" + name + "' has no texture unit");
      return false;
    }
    PreparedTexture t;
    t.sampler = name;
    t.unit = unit++;
    if (!prepare_texture(err, b, u->type, &t)) return false;
    out->textures.push_back(std::move(t));
  }
  for (const interp::ProgramUniform& u : program.uniforms())
    if (u.type.is_sampler() && u.used && !scene.samplers.count(u.name))
      err.error("samplers", "sampler '" + u.name + "' has no texture bound; it samples (0, 0, 0, 1)", Severity::kWarning);
  out->textures_ms = t2.ms();
  return true;
}


}  // namespace fragcheck::scene
