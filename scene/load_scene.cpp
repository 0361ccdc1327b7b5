#include "scene/scene.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "frontend/frontend.h"
#include "scene/image_io.h"
#include "scene/prepared_scene.h"
#include "scene/fields.h"
#include "interp/program.h"
#include "interp/uniforms.h"

namespace fragcheck::scene {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace detail;

bool load_scene(const std::string& path, Scene* scene, Diagnostics* diags) {
  scene->path = path;
  std::string why;
  if (!read_text_file(path, &scene->text, &why)) {
    diags->push_back(Diagnostic{Severity::kError, path, 0, 0, "cannot read scene file: " + why});
    return false;
  }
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
  std::string text = scene->text;
  return load_scene_json(path, text, j, scene, diags);
}

bool load_scene_json(const std::string& path, const std::string& text, const json& j, Scene* scene,
                     Diagnostics* diags) {
  scene->path = path;
  scene->text = text;
  scene->raw = j;
  SceneErrors err{*scene, diags};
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
    field = {"precision"};
    if (j.contains("precision")) {
      const json& p = j["precision"];
      std::optional<ir::PrecisionPolicy> policy =
          p.is_string() ? ir::parse_precision_policy(p.get<std::string>()) : std::nullopt;
      if (!policy) {
        err.error("precision", "precision must be one of " + ir::precision_policy_names());
        return false;
      }
      scene->precision = *policy;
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
    if (!parse_geometry(err, j.value("geometry", json::object()), scene)) return false;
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
        field = {"samplers", it.key()};
        SamplerBinding b;
        if (!parse_sampler(err, path, it.key(), it.value(), &b)) return false;
        scene->samplers[it.key()] = std::move(b);
      }
    }
    field = {};
    if (!parse_world(err, j, scene)) return false;
  } catch (const json::exception& e) {
    std::string where = field.empty() ? "" : " in '" + field.back() + "'";
    err.error(field, "malformed scene" + where + ": " + e.what());
    return false;
  }
  return true;
}


}  // namespace fragcheck::scene
