// The "samplers" section of a scene file: texture target, format, the one texel source (image,
// faces, layers, levels or pattern) and the sampler state (docs/scene-format.md). Only the
// file's own rules are checked here; whether the target and format fit the shader's sampler
// type is decided once the shaders are compiled (prepared_scene.cpp), and files are read only
// for samplers the shaders use.
#include <algorithm>
#include <cmath>

#include "scene/fields.h"

namespace fragcheck::scene::detail {

using nlohmann::json;

namespace {

bool parse_compare(const std::string& name, texture::CompareFunc* out) {
  std::string n;
  for (char c : name) n += char(std::tolower(static_cast<unsigned char>(c)));
  if (n.rfind("gl_", 0) == 0) n = n.substr(3);
  static const struct {
    const char* name;
    texture::CompareFunc f;
  } kFuncs[] = {{"lequal", texture::CompareFunc::kLequal},   {"gequal", texture::CompareFunc::kGequal},
                {"less", texture::CompareFunc::kLess},       {"greater", texture::CompareFunc::kGreater},
                {"equal", texture::CompareFunc::kEqual},     {"notequal", texture::CompareFunc::kNotequal},
                {"always", texture::CompareFunc::kAlways},   {"never", texture::CompareFunc::kNever}};
  for (const auto& f : kFuncs)
    if (n == f.name) {
      *out = f.f;
      return true;
    }
  return false;
}

// The texel source fields; a sampler gives exactly one.
constexpr const char* kSources[] = {"image", "faces", "layers", "levels", "pattern"};

class SamplerParser {
 public:
  SamplerParser(SceneErrors& err, const std::string& scene_path, const std::string& name, const json& s,
                SamplerBinding* b)
      : err_(err), scene_path_(scene_path), name_(name), s_(s), b_(b) {}

  bool parse() {
    b_->name = name_;
    b_->field = "samplers." + name_;
    if (!s_.is_object()) {
      error({}, "needs an object with one texel source (" + sources() + ")");
      return false;
    }
    // A misspelt field would silently keep its default: say so.
    static const char* kKnown[] = {"target",     "format",     "image",     "faces",   "layers",
                                   "levels",     "pattern",    "min_filter", "mag_filter", "wrap_s",
                                   "wrap_t",     "wrap_r",     "compare",   "min_lod", "max_lod",
                                   "base_level", "max_level"};
    for (auto it = s_.begin(); it != s_.end(); ++it)
      if (std::none_of(std::begin(kKnown), std::end(kKnown), [&](const char* k) { return it.key() == k; }))
        err_.error({"samplers", name_, it.key()}, field(it.key()) + ": unknown sampler field; ignored",
                   Severity::kWarning);
    return parse_kind() && parse_source() && parse_state();
  }

 private:
  std::string field(const std::string& key) const { return b_->field + (key.empty() ? "" : "." + key); }
  void error(const std::vector<std::string>& keys, const std::string& msg) {
    std::vector<std::string> path{"samplers", name_};
    path.insert(path.end(), keys.begin(), keys.end());
    std::string f = b_->field;
    for (const std::string& k : keys) f += "." + k;
    err_.error(path, f + ": " + msg);
  }
  static std::string sources() { return "image, faces, layers, levels or pattern"; }

  bool parse_kind() {
    if (s_.contains("target")) {
      const json& v = s_["target"];
      if (!v.is_string() || !texture::parse_texture_target(v.get<std::string>(), &b_->target)) {
        error({"target"}, "unknown texture target " + v.dump() + " (2d, 3d, cube, 2d_array)");
        return false;
      }
    }
    if (s_.contains("format")) {
      const json& v = s_["format"];
      if (!v.is_string() || !texture::parse_texel_format(v.get<std::string>(), &b_->format)) {
        error({"format"}, "unknown texel format " + v.dump() +
                              " (rgba8, rgb8, luminance, luminance_alpha, alpha, srgb8_alpha8, rgba16f, rgba32f, "
                              "rgba8i, rgba8ui, rgba32i, rgba32ui, depth32f)");
        return false;
      }
    }
    return true;
  }

  /// A list of `n` file names (n < 0: 1..256 of them) under `keys`, resolved.
  bool files(const json& v, const std::vector<std::string>& keys, const std::string& what, int n,
             TextureLevelFiles* out) {
    std::string f = field(keys[0]);
    for (size_t k = 1; k < keys.size(); ++k) f += keys[k][0] == '[' ? keys[k] : "." + keys[k];
    bool ok = v.is_array() && (n < 0 ? !v.empty() && v.size() <= 256 : v.size() == size_t(n));
    for (size_t k = 0; ok && k < v.size(); ++k) ok = v[k].is_string();
    if (!ok) {
      std::vector<std::string> path{"samplers", name_};
      path.insert(path.end(), keys.begin(), keys.end());
      err_.error(path, f + ": " + what + " must be " +
                           (n < 0 ? std::string("a list of 1 to 256 file names")
                                  : "a list of " + std::to_string(n) + " file names (+X, -X, +Y, -Y, +Z, -Z)"));
      return false;
    }
    for (const json& e : v) {
      out->files.push_back(resolve(scene_path_, e.get<std::string>()));
      out->names.push_back(e.get<std::string>());
    }
    return true;
  }

  bool parse_source() {
    std::vector<std::string> given;
    for (const char* k : kSources)
      if (s_.contains(k)) given.push_back(k);
    if (given.size() != 1) {
      error(given.empty() ? std::vector<std::string>{} : std::vector<std::string>{given[1 % given.size()]},
            given.empty() ? "needs a texel source: one of " + sources()
                          : "gives both '" + given[0] + "' and '" + given[1] + "'; exactly one of " + sources() +
                                " is allowed");
      return false;
    }
    using T = texture::TextureTarget;
    const std::string& src = given[0];
    const char* tname = texture::target_name(b_->target);
    if (src == "image") {
      b_->source = SamplerBinding::Source::kImage;
      if (!s_["image"].is_string()) {
        error({"image"}, "'image' must be a file name");
        return false;
      }
      if (b_->target != T::k2D) {
        error({"image"}, std::string("a ") + tname + " texture takes " +
                             (b_->target == T::kCube ? "'faces'" : "'layers'") + " (or 'levels' or 'pattern'), not 'image'");
        return false;
      }
      b_->image = resolve(scene_path_, s_["image"].get<std::string>());
      b_->levels.push_back({{b_->image}, field("image"), {s_["image"].get<std::string>()}});
      return true;
    }
    if (src == "faces" || src == "layers") {
      b_->source = src == "faces" ? SamplerBinding::Source::kFaces : SamplerBinding::Source::kLayers;
      bool fits = src == "faces" ? b_->target == T::kCube : (b_->target == T::k3D || b_->target == T::k2DArray);
      if (!fits) {
        error({src}, "'" + src + "' is for " + (src == "faces" ? "\"target\": \"cube\"" : "\"target\": \"3d\" or \"2d_array\"") +
                         "; this texture's target is " + tname);
        return false;
      }
      TextureLevelFiles l{{}, field(src), {}};
      if (!files(s_[src], {src}, "'" + src + "'", src == "faces" ? texture::kCubeFaces : -1, &l)) return false;
      b_->levels.push_back(std::move(l));
      return true;
    }
    if (src == "levels") {
      b_->source = SamplerBinding::Source::kLevels;
      const json& v = s_["levels"];
      // A 4096 chain has 13 levels; more can never be the right size.
      if (!v.is_array() || v.empty() || v.size() > 13) {
        error({"levels"}, "'levels' must be a list of 1 to 13 levels, level 0 first");
        return false;
      }
      for (size_t i = 0; i < v.size(); ++i) {
        std::string idx = "[" + std::to_string(i) + "]";
        TextureLevelFiles l{{}, field("levels") + idx, {}};
        const json& e = v[i];
        if (b_->target == T::k2D) {
          if (!e.is_string()) {
            err_.error({"samplers", name_, "levels"}, l.field + ": a 2d level is a file name");
            return false;
          }
          l.files.push_back(resolve(scene_path_, e.get<std::string>()));
          l.names.push_back(e.get<std::string>());
        } else {
          const char* key = b_->target == T::kCube ? "faces" : "layers";
          if (!e.is_object() || e.size() != 1 || !e.contains(key)) {
            err_.error({"samplers", name_, "levels"},
                       l.field + ": a " + tname + " level is an object {\"" + key + "\": [file names]}");
            return false;
          }
          if (!files(e[key], {"levels", idx, key}, "'" + std::string(key) + "'",
                     b_->target == T::kCube ? texture::kCubeFaces : -1, &l))
            return false;
        }
        b_->levels.push_back(std::move(l));
      }
      return true;
    }
    b_->source = SamplerBinding::Source::kPattern;
    return parse_pattern(s_["pattern"]);
  }

  bool parse_pattern(const json& p) {
    TexturePattern& pat = b_->pattern;
    if (!p.is_object() || !p.contains("kind") || !p["kind"].is_string()) {
      error({"pattern"}, "'pattern' must be an object with a \"kind\" (checker, gradient, noise, numbered)");
      return false;
    }
    std::string kind = p["kind"].get<std::string>();
    if (kind == "checker") pat.kind = TexturePattern::Kind::kChecker;
    else if (kind == "gradient") pat.kind = TexturePattern::Kind::kGradient;
    else if (kind == "noise") pat.kind = TexturePattern::Kind::kNoise;
    else if (kind == "numbered") pat.kind = TexturePattern::Kind::kNumbered;
    else {
      error({"pattern", "kind"}, "unknown pattern kind \"" + kind + "\" (checker, gradient, noise, numbered)");
      return false;
    }
    for (auto it = p.begin(); it != p.end(); ++it) {
      const std::string& k = it.key();
      if (k != "kind" && k != "width" && k != "height" && k != "depth" && k != "seed" && k != "levels") {
        error({"pattern", k}, "unknown pattern field '" + k + "' (kind, width, height, depth, seed, levels)");
        return false;
      }
    }
    using T = texture::TextureTarget;
    int64_t w = 0, h = 0, d = 0, seed = 0, levels = 1;
    std::vector<std::string> at{"samplers", name_, "pattern"};
    auto key = [&](const char* k) {
      std::vector<std::string> v = at;
      v.push_back(k);
      return v;
    };
    SceneErrors quiet{err_.scene, &scratch_};
    auto int_in = [&](const char* k, int64_t def, int64_t lo, int64_t hi, int64_t* out) {
      if (int_field(quiet, p, key(k), def, lo, hi, out)) return true;
      err_.error(key(k), field("pattern." + std::string(k)) + ": must be an integer in " + std::to_string(lo) + ".." +
                             std::to_string(hi) + ", not " + p[k].dump());
      return false;
    };
    bool layered = b_->target == T::k3D || b_->target == T::k2DArray;
    if (!int_in("width", 8, 1, texture::kMaxTextureSize, &w) || !int_in("height", 8, 1, texture::kMaxTextureSize, &h) ||
        !int_in("depth", 1, 1, layered ? 256 : 1, &d) || !int_in("seed", 0, 0, 0xffffffffLL, &seed))
      return false;
    if (p.contains("levels") && p["levels"].is_string() && p["levels"].get<std::string>() == "all") {
      levels = 0;
    } else if (!int_in("levels", 1, 1, 13, &levels)) {
      return false;
    }
    if (b_->target == T::kCube && w != h) {
      error({"pattern", "width"}, "cube faces must be square; the pattern is " + std::to_string(w) + "x" +
                                      std::to_string(h));
      return false;
    }
    pat.width = int(w);
    pat.height = int(h);
    pat.depth = int(d);
    pat.seed = uint32_t(seed);
    pat.levels = int(levels);
    pat.levels_given = p.contains("levels");
    if (uint64_t(w) * uint64_t(h) * uint64_t(b_->target == T::kCube ? texture::kCubeFaces : d) > kMaxTexels) {
      error({"pattern"}, "a " + std::to_string(w) + "x" + std::to_string(h) + "x" +
                             std::to_string(b_->target == T::kCube ? texture::kCubeFaces : d) +
                             " texture has more than " + std::to_string(kMaxTexels) + " texels at level 0");
      return false;
    }
    if (levels > 0) {
      // A chain ends at 1x1(x1): more levels than that have no size.
      int most = 1;
      for (int64_t m = std::max({w, h, b_->target == T::k3D ? d : int64_t(1)}); m > 1; m /= 2) ++most;
      if (levels > most) {
        error({"pattern", "levels"}, "a " + std::to_string(w) + "x" + std::to_string(h) +
                                         (b_->target == T::k3D ? "x" + std::to_string(d) : "") + " chain has " +
                                         std::to_string(most) + " levels, not " + std::to_string(levels));
        return false;
      }
    }
    return true;
  }

  bool parse_state() {
    texture::SamplerState& st = b_->state;
    auto filt = [&](const char* key, texture::Filter* f) {
      if (!s_.contains(key)) return true;
      if (s_[key].is_string() && texture::parse_filter(s_[key].get<std::string>(), f)) return true;
      error({key}, "unknown filter " + s_[key].dump() +
                       " (nearest, linear, nearest_mipmap_nearest, linear_mipmap_nearest, nearest_mipmap_linear, "
                       "linear_mipmap_linear)");
      return false;
    };
    auto wrap = [&](const char* key, texture::Wrap* w) {
      if (!s_.contains(key)) return true;
      if (s_[key].is_string() && texture::parse_wrap(s_[key].get<std::string>(), w)) return true;
      error({key}, "unknown wrap mode " + s_[key].dump() + " (repeat, clamp_to_edge, mirrored_repeat)");
      return false;
    };
    // ES 3.0 texture/sampler state (§3.8.7): any finite LOD; levels 0..1000 (GL's default
    // MAX_LEVEL is 1000; negative levels are INVALID_VALUE).
    auto lod = [&](const char* key, float* v) {
      if (!s_.contains(key)) return true;
      const json& x = s_[key];
      if (x.is_number() && std::isfinite(x.get<double>()) && std::fabs(x.get<double>()) <= 1000) {
        *v = float(x.get<double>());
        return true;
      }
      error({key}, std::string(key) + " must be a number in [-1000, 1000], not " + x.dump());
      return false;
    };
    auto level = [&](const char* key, int* v) {
      if (!s_.contains(key)) return true;
      const json& x = s_[key];
      if (x.is_number_integer() && x.get<int64_t>() >= 0 && x.get<int64_t>() <= 1000) {
        *v = int(x.get<int64_t>());
        return true;
      }
      error({key}, std::string(key) + " must be an integer in [0, 1000], not " + x.dump());
      return false;
    };
    if (!filt("min_filter", &st.min_filter) || !filt("mag_filter", &st.mag_filter) || !wrap("wrap_s", &st.wrap_s) ||
        !wrap("wrap_t", &st.wrap_t) || !wrap("wrap_r", &st.wrap_r) || !lod("min_lod", &st.min_lod) ||
        !lod("max_lod", &st.max_lod) || !level("base_level", &st.base_level) || !level("max_level", &st.max_level))
      return false;
    if (s_.contains("compare")) {
      const json& c = s_["compare"];
      if (!c.is_string() || !parse_compare(c.get<std::string>(), &st.compare_func)) {
        error({"compare"}, "unknown compare function " + c.dump() +
                               " (lequal, gequal, less, greater, equal, notequal, always, never)");
        return false;
      }
      // ES 3.0 §3.8.16: a comparison reads depth; TEXTURE_COMPARE_MODE on a colour format
      // leaves the result undefined.
      if (!texture::format_info(b_->format).depth) {
        error({"compare"}, std::string("depth comparison needs \"format\": \"depth32f\"; the format is ") +
                               texture::format_info(b_->format).name);
        return false;
      }
      st.compare = true;
    }
    return true;
  }

  SceneErrors& err_;
  const std::string& scene_path_;
  const std::string& name_;
  const json& s_;
  SamplerBinding* b_;
  Diagnostics scratch_;  // int_field's own messages, replaced by ones naming the field
};

}  // namespace

bool parse_sampler(SceneErrors& err, const std::string& scene_path, const std::string& name, const json& s,
                   SamplerBinding* b) {
  return SamplerParser(err, scene_path, name, s, b).parse();
}

}  // namespace fragcheck::scene::detail
