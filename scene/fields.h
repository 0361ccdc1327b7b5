// Field readers shared by the scene file's sections (load_scene.cpp, load_world.cpp,
// load_geometry.cpp): every error names the scene file and the line of the offending key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "scene/scene.h"
#include "base/diagnostic.h"
#include "base/text_file.h"

namespace fragcheck::scene::detail {

/// Line of "key" in the scene text. A path of keys finds each one after the previous
/// ("samplers", "s_tex0", "min_filter"), so a key that occurs in several objects is found in
/// the right one; the line of the deepest key found is returned.
int line_of_key(const std::string& text, const std::vector<std::string>& path);

struct SceneErrors {
  const Scene& scene;
  Diagnostics* diags;
  void error(const std::vector<std::string>& path, const std::string& msg, Severity sev = Severity::kError);
  void error(const char* key, const std::string& msg, Severity sev = Severity::kError) {
    error(std::vector<std::string>{key}, msg, sev);
  }
};

/// An integer field in [lo, hi]: JSON floats ("width": 1e10) and strings are errors, not
/// conversions.
bool int_field(SceneErrors& err, const nlohmann::json& obj, const std::vector<std::string>& path, int64_t def,
               int64_t lo, int64_t hi, int64_t* out);
/// A finite number (absent: `def`), optionally required to be positive.
bool number_field(SceneErrors& err, const nlohmann::json& obj, const std::vector<std::string>& path, double def,
                  double* out, bool positive = false);
/// Three finite numbers (absent: `def`).
bool vec3_field(SceneErrors& err, const nlohmann::json& obj, const std::vector<std::string>& path, glm::dvec3 def,
                glm::dvec3* out);
/// A 4x4 matrix: 16 numbers column-major, flat or as four columns.
bool mat4_value(const nlohmann::json& v, glm::dmat4* out);

std::string resolve(const std::string& scene_path, const std::string& rel);

}  // namespace fragcheck::scene::detail

namespace fragcheck::scene::detail {

/// Sections of the scene file, each in its own file: camera, model, lights, material, phong,
/// tolerance (load_world.cpp) and geometry (load_geometry.cpp).
bool parse_world(SceneErrors& err, const nlohmann::json& j, Scene* scene);
bool parse_geometry(SceneErrors& err, const nlohmann::json& g, Scene* scene);
/// The "stiff" section (load_stiff.cpp): generators of stiff and extreme cases that move the
/// camera, the lights and the model the rest of the file placed.
bool apply_stiff(SceneErrors& err, const nlohmann::json& s, Scene* scene);
/// Most texels a texture's level 0 may hold in all its slices, faces or layers (hostile scene
/// files: 4096 x 4096 float RGBA is 256 MiB in the interpreter).
constexpr uint64_t kMaxTexels = uint64_t(4096) * 4096;
/// One entry of "samplers" (load_samplers.cpp): target, format, texel source, sampler state.
bool parse_sampler(SceneErrors& err, const std::string& scene_path, const std::string& name,
                   const nlohmann::json& s, SamplerBinding* b);

}  // namespace fragcheck::scene::detail
