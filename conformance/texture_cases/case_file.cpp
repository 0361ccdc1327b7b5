// Texture case files (case_file.h): the "texture_case" section, the variant matrix with its
// excludes and rules, dotted overrides.
#include "conformance/texture_cases/case_file.h"

#include <filesystem>
#include <sstream>

#include "base/text_file.h"

namespace fragcheck::conformance::texture_cases {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

bool parse_value(const json& v, const std::string& field, engines::LookupValue* out, std::string* error) {
  if (v.is_number()) {
    out->values = {v.get<double>()};
    return true;
  }
  if (v.is_array()) {
    for (const json& e : v) {
      if (!e.is_number()) {
        *error = field + ": expected numbers";
        return false;
      }
      out->values.push_back(e.get<double>());
    }
    return true;
  }
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    size_t br = s.find('[');
    if (br != std::string::npos) {
      if (s.back() != ']' || br + 2 > s.size() - 1) {
        *error = field + ": '" + s + "' is not NAME or NAME[INDEX]";
        return false;
      }
      std::string idx = s.substr(br + 1, s.size() - br - 2);
      if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos || idx.size() > 6) {
        *error = field + ": '" + s + "' has a bad index";
        return false;
      }
      out->index = std::stoi(idx);
      s = s.substr(0, br);
    }
    out->uniform = s;
    return true;
  }
  *error = field + ": expected a number, numbers or a uniform name";
  return false;
}

bool parse_lookup(const json& j, const std::string& field, engines::TextureLookup* out, std::string* error) {
  if (!j.is_object()) {
    *error = field + " must be an object";
    return false;
  }
  static const char* known[] = {"coord", "coord_add", "proj", "function", "bias", "lod", "dPdx", "dPdy", "offset", "when"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok |= it.key() == k;
    if (!ok) {
      *error = field + ": unknown field '" + it.key() + "'";
      return false;
    }
  }
  if (!j.contains("coord") || !j["coord"].is_string()) {
    *error = field + ".coord must name the fragment input holding the coordinate";
    return false;
  }
  out->coord = j["coord"].get<std::string>();
  if (j.contains("proj")) {
    if (!j["proj"].is_number_integer() || (j["proj"].get<int>() != 3 && j["proj"].get<int>() != 4 && j["proj"].get<int>() != 0)) {
      *error = field + ".proj must be 3 or 4 (the projective coordinate's size)";
      return false;
    }
    out->proj = j["proj"].get<int>();
  }
  if (j.contains("coord_add")) {
    out->has_coord_add = true;
    if (!parse_value(j["coord_add"], field + ".coord_add", &out->coord_add, error)) return false;
  }
  std::string fn = j.value("function", "implicit");
  if (fn == "implicit") out->lod = engines::TextureLookup::Lod::kImplicit;
  else if (fn == "bias") out->lod = engines::TextureLookup::Lod::kBias;
  else if (fn == "lod") out->lod = engines::TextureLookup::Lod::kLod;
  else if (fn == "grad") out->lod = engines::TextureLookup::Lod::kGrad;
  else {
    *error = field + ".function must be implicit, bias, lod or grad, not '" + fn + "'";
    return false;
  }
  auto need = [&](const char* key, engines::LookupValue* v) {
    if (!j.contains(key)) {
      *error = field + ": function '" + fn + "' needs \"" + key + "\"";
      return false;
    }
    return parse_value(j[key], field + "." + key, v, error);
  };
  if (out->lod == engines::TextureLookup::Lod::kBias && !need("bias", &out->bias)) return false;
  if (out->lod == engines::TextureLookup::Lod::kLod && !need("lod", &out->lod_value)) return false;
  if (out->lod == engines::TextureLookup::Lod::kGrad && (!need("dPdx", &out->dpdx) || !need("dPdy", &out->dpdy))) return false;
  if (j.contains("offset")) {
    const json& o = j["offset"];
    if (!o.is_array() || o.size() != 2 || !o[0].is_number_integer() || !o[1].is_number_integer() ||
        std::abs(o[0].get<int>()) > 8 || std::abs(o[1].get<int>()) > 8) {
      *error = field + ".offset must be two integers in [-8, 8] (ES 3.0 MIN/MAX_PROGRAM_TEXEL_OFFSET)";
      return false;
    }
    out->has_offset = true;
    out->offset = {o[0].get<int>(), o[1].get<int>()};
  }
  if (j.contains("when")) {
    const json& w = j["when"];
    if (!w.is_object() || !w.contains("input") || !w["input"].is_string()) {
      *error = field + ".when needs \"input\" (and optional component, ge, lt)";
      return false;
    }
    engines::LookupCondition c;
    c.input = w["input"].get<std::string>();
    c.component = w.value("component", 0);
    if (c.component < 0 || c.component > 3) {
      *error = field + ".when.component must be 0..3";
      return false;
    }
    if (w.contains("ge")) c.ge = w["ge"].get<double>();
    if (w.contains("lt")) c.lt = w["lt"].get<double>();
    out->when = c;
  }
  return true;
}

std::string stem_of(const std::string& path) { return std::filesystem::path(path).stem().string(); }

/// A dimension's values in file order, each with its overrides.
struct Dimension {
  std::string name;
  std::vector<std::pair<std::string, ordered_json>> values;
};

bool excluded(const ordered_json& exclude, const std::vector<std::pair<std::string, std::string>>& picks) {
  for (const ordered_json& rule : exclude) {
    bool all = true;
    for (auto it = rule.begin(); it != rule.end() && all; ++it) {
      bool match = false;
      for (const auto& [d, v] : picks)
        if (d == it.key()) {
          if (it.value().is_string()) match = v == it.value().get<std::string>();
          else if (it.value().is_array())
            for (const auto& e : it.value()) match |= e.is_string() && e.get<std::string>() == v;
        }
      all = match;
    }
    if (all) return true;
  }
  return false;
}

}  // namespace

bool set_dotted(json* root, const std::string& path, const json& value, std::string* error) {
  json* cur = root;
  std::stringstream ss(path);
  std::vector<std::string> parts;
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  if (parts.empty() || path.empty()) {
    *error = "empty override path";
    return false;
  }
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (p.empty()) {
      *error = "override path '" + path + "' has an empty part";
      return false;
    }
    // null removes the field (a variant replacing "pattern" by "levels", say).
    if (value.is_null() && i + 1 == parts.size() && cur->is_object()) {
      cur->erase(p);
      return true;
    }
    json* next;
    if (cur->is_array()) {
      if (p.find_first_not_of("0123456789") != std::string::npos || p.size() > 6 || std::stoul(p) >= cur->size()) {
        *error = "override path '" + path + "': '" + p + "' is not an index of the array there";
        return false;
      }
      next = &(*cur)[std::stoul(p)];
    } else {
      if (cur->is_null()) *cur = json::object();
      if (!cur->is_object()) {
        *error = "override path '" + path + "': '" + p + "' is below a value that is not an object";
        return false;
      }
      next = &(*cur)[p];
    }
    cur = next;
  }
  *cur = value;
  return true;
}

bool parse_texture_case_spec(const json& j, engines::TextureCaseSpec* out, std::string* error) {
  if (!j.is_object()) {
    *error = "texture_case must be an object";
    return false;
  }
  static const char* known[] = {"description", "sampler", "target", "lookup", "lookups", "softpipe_differs",
                                "expect"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok |= it.key() == k;
    if (!ok) {
      *error = "texture_case: unknown field '" + it.key() + "'";
      return false;
    }
  }
  try {
    out->description = j.value("description", "");
    if (!j.contains("sampler") || !j["sampler"].is_string()) {
      *error = "texture_case.sampler must name the sampler uniform";
      return false;
    }
    out->sampler = j["sampler"].get<std::string>();
    std::string target = j.value("target", "2d");
    if (!texture::parse_texture_target(target, &out->target)) {
      *error = "texture_case.target: unknown target '" + target + "' (2d, 3d, cube, 2d_array)";
      return false;
    }
    out->softpipe_differs = j.value("softpipe_differs", "");
    std::string expect = j.value("expect", "");
    if (expect == "complete") out->expect = engines::TextureCaseSpec::Expect::kComplete;
    else if (expect == "incomplete") out->expect = engines::TextureCaseSpec::Expect::kIncomplete;
    else if (!expect.empty()) {
      *error = "texture_case.expect must be complete or incomplete, not '" + expect + "'";
      return false;
    }
    out->lookups.clear();
    if (j.contains("lookup") == j.contains("lookups")) {
      *error = "texture_case needs exactly one of \"lookup\" and \"lookups\"";
      return false;
    }
    if (j.contains("lookup")) {
      engines::TextureLookup l;
      if (!parse_lookup(j["lookup"], "texture_case.lookup", &l, error)) return false;
      out->lookups.push_back(l);
    } else {
      if (!j["lookups"].is_array() || j["lookups"].empty()) {
        *error = "texture_case.lookups must be a non-empty array";
        return false;
      }
      for (size_t i = 0; i < j["lookups"].size(); ++i) {
        engines::TextureLookup l;
        if (!parse_lookup(j["lookups"][i], "texture_case.lookups[" + std::to_string(i) + "]", &l, error)) return false;
        out->lookups.push_back(l);
      }
    }
  } catch (const json::exception& e) {
    *error = std::string("texture_case: ") + e.what();
    return false;
  }
  return true;
}

bool expand_texture_case_file(const std::string& path, std::vector<TextureCase>* out, std::string* error) {
  std::string text;
  if (!read_text_file(path, &text)) {
    *error = path + ": error: cannot read texture case file";
    return false;
  }
  ordered_json root;
  try {
    root = ordered_json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    *error = path + ": error: invalid JSON: " + e.what();
    return false;
  }
  auto fail = [&](const std::string& m) {
    *error = path + ": error: " + m;
    return false;
  };
  if (!root.is_object() || !root.contains("texture_case") || !root.contains("scene"))
    return fail("a texture case file is an object with \"texture_case\" and \"scene\" (and optional \"variants\")");
  for (auto it = root.begin(); it != root.end(); ++it)
    if (it.key() != "texture_case" && it.key() != "scene" && it.key() != "variants" && it.key() != "exclude" &&
        it.key() != "rules" && it.key() != "comment")
      return fail("unknown top-level field '" + it.key() + "'");
  std::vector<Dimension> dims;
  if (root.contains("variants")) {
    const ordered_json& v = root["variants"];
    if (!v.is_object()) return fail("variants must map dimension names to {value name: overrides}");
    for (auto d = v.begin(); d != v.end(); ++d) {
      Dimension dim{d.key(), {}};
      if (!d.value().is_object() || d.value().empty())
        return fail("variants." + d.key() + " must map value names to override objects");
      for (auto val = d.value().begin(); val != d.value().end(); ++val) {
        if (!val.value().is_object()) return fail("variants." + d.key() + "." + val.key() + " must be an object of overrides");
        if (val.key().find_first_of(".= ") != std::string::npos)
          return fail("variants." + d.key() + ": value name '" + val.key() + "' may not contain '.', '=' or spaces");
        dim.values.push_back({val.key(), val.value()});
      }
      dims.push_back(std::move(dim));
    }
  }
  ordered_json exclude = root.value("exclude", ordered_json::array());
  if (!exclude.is_array()) return fail("exclude must be an array of {dimension: value} objects");
  // Overrides for some combinations only: [{"match": {dimension: value or [values]}, "set": {...}}],
  // applied after the dimensions' own overrides, in order.
  ordered_json rules = root.value("rules", ordered_json::array());
  if (!rules.is_array()) return fail("rules must be an array of {\"match\": {...}, \"set\": {...}}");
  for (const ordered_json& r : rules)
    if (!r.is_object() || !r.contains("match") || !r["match"].is_object() || !r.contains("set") || !r["set"].is_object())
      return fail("each rule needs \"match\" ({dimension: value or [values]}) and \"set\" (overrides)");

  // Odometer over the dimensions, the last one fastest, as the names read.
  std::vector<size_t> idx(dims.size(), 0);
  const std::string stem = stem_of(path);
  while (true) {
    std::vector<std::pair<std::string, std::string>> picks;
    for (size_t d = 0; d < dims.size(); ++d) picks.push_back({dims[d].name, dims[d].values[idx[d]].first});
    if (!excluded(exclude, picks)) {
      json whole = json::parse(root.dump());  // ordered -> plain json for the scene loader
      std::string name = stem;
      for (size_t d = 0; d < dims.size(); ++d) {
        name += "." + picks[d].first + "=" + picks[d].second;
        const ordered_json& ov = dims[d].values[idx[d]].second;
        for (auto o = ov.begin(); o != ov.end(); ++o) {
          std::string p = o.key(), why;
          std::string full = p.rfind("texture_case.", 0) == 0 ? p : "scene." + p;
          if (!set_dotted(&whole, full, json::parse(o.value().dump()), &why))
            return fail("variants." + dims[d].name + "." + picks[d].second + ": " + why);
        }
      }
      for (const ordered_json& r : rules) {
        if (!excluded(ordered_json::array({r["match"]}), picks)) continue;
        for (auto o = r["set"].begin(); o != r["set"].end(); ++o) {
          std::string p = o.key(), why;
          std::string full = p.rfind("texture_case.", 0) == 0 ? p : "scene." + p;
          if (!set_dotted(&whole, full, json::parse(o.value().dump()), &why)) return fail("rules: " + why);
        }
      }
      TextureCase c;
      c.name = name;
      c.file = path;
      c.scene = whole["scene"];
      std::string why;
      if (!parse_texture_case_spec(whole["texture_case"], &c.spec, &why)) return fail(why + " (case " + name + ")");
      out->push_back(std::move(c));
    }
    size_t d = dims.size();
    while (d > 0) {
      --d;
      if (++idx[d] < dims[d].values.size()) break;
      idx[d] = 0;
      if (d == 0) return true;
    }
    if (dims.empty()) return true;
  }
}

}  // namespace fragcheck::conformance::texture_cases
