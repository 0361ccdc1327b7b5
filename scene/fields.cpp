#include "scene/fields.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fragcheck::scene::detail {

namespace fs = std::filesystem;
using nlohmann::json;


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

void SceneErrors::error(const std::vector<std::string>& path, const std::string& msg, Severity sev) {
  Diagnostic d;
  d.severity = sev;
  d.file = scene.path;
  d.line = line_of_key(scene.text, path);
  d.message = msg;
  diags->push_back(d);
}

bool int_field(SceneErrors& err, const json& obj, const std::vector<std::string>& path, int64_t def, int64_t lo,
               int64_t hi, int64_t* out) {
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

bool number_field(SceneErrors& err, const json& obj, const std::vector<std::string>& path, double def, double* out,
                  bool positive) {
  const std::string& key = path.back();
  if (!obj.contains(key)) {
    *out = def;
    return true;
  }
  const json& v = obj[key];
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    err.error(path, "'" + key + "' must be a finite number");
    return false;
  }
  *out = v.get<double>();
  if (positive && !(*out > 0)) {
    err.error(path, "'" + key + "' is " + v.dump() + "; it must be positive");
    return false;
  }
  return true;
}

bool vec3_field(SceneErrors& err, const json& obj, const std::vector<std::string>& path, glm::dvec3 def,
                glm::dvec3* out) {
  const std::string& key = path.back();
  if (!obj.contains(key)) {
    *out = def;
    return true;
  }
  const json& v = obj[key];
  if (!v.is_array() || v.size() != 3 || !std::all_of(v.begin(), v.end(), [](const json& x) {
        return x.is_number() && std::isfinite(x.get<double>());
      })) {
    err.error(path, "'" + key + "' must be 3 finite numbers");
    return false;
  }
  *out = glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  return true;
}

bool mat4_value(const json& v, glm::dmat4* out) {
  std::vector<double> nums;
  if (!v.is_array()) return false;
  for (const json& e : v) {
    if (e.is_array()) {
      for (const json& x : e) {
        if (!x.is_number() || !std::isfinite(x.get<double>())) return false;
        nums.push_back(x.get<double>());
      }
    } else if (e.is_number() && std::isfinite(e.get<double>())) {
      nums.push_back(e.get<double>());
    } else {
      return false;
    }
  }
  if (nums.size() != 16) return false;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) (*out)[c][r] = nums[size_t(c * 4 + r)];
  return true;
}

std::string resolve(const std::string& scene_path, const std::string& rel) {
  fs::path p(rel);
  if (p.is_absolute()) return rel;
  return (fs::path(scene_path).parent_path() / p).lexically_normal().string();
}

}  // namespace fragcheck::scene::detail
