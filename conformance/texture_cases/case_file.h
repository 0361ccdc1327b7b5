// Texture case files (conformance/cases/texture, docs/texture-conformance.md): a scene plus a
// "texture_case" section saying which lookups the fragment shader writes straight to its output
// (engines/texture_case_spec.h), and a "variants" matrix (with excludes and rules) that expands
// the file into many named cases.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engines/texture_case_spec.h"

namespace fragcheck::conformance::texture_cases {

/// One expanded case: its deterministic name (file stem, then dimension=value per variant
/// dimension in file order), the scene JSON with the variant's overrides applied, its spec.
struct TextureCase {
  std::string name;
  std::string file;
  nlohmann::json scene;
  engines::TextureCaseSpec spec;
};

/// Reads a case file and expands its variant matrix. Errors name the file and the field.
bool expand_texture_case_file(const std::string& path, std::vector<TextureCase>* out, std::string* error);
bool parse_texture_case_spec(const nlohmann::json& j, engines::TextureCaseSpec* out, std::string* error);

/// Sets `value` at a dotted path ("samplers.s.min_filter", "uniforms.u_scale",
/// "geometry.attributes.texcoord.data.3"), creating objects on the way.
bool set_dotted(nlohmann::json* root, const std::string& path, const nlohmann::json& value, std::string* error);

}  // namespace fragcheck::conformance::texture_cases
