#include "mesh/obj_loader.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace fragcheck::mesh {
namespace {

constexpr uint32_t kAbsent = std::numeric_limits<uint32_t>::max();

// Where one face vertex points into the position, texcoord and normal lists.
struct VertexRef {
  uint32_t position = kAbsent, texcoord = kAbsent, normal = kAbsent;
  bool operator==(const VertexRef&) const = default;
};

uint64_t hash_triple(uint32_t a, uint32_t b, uint32_t c) {
  uint64_t h = a;
  h = (h * 0x9E3779B97F4A7C15ull) ^ b;
  h = (h * 0xBF58476D1CE4E5B9ull) ^ c;
  h *= 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}
uint64_t hash_key(const VertexRef& r) { return hash_triple(r.position, r.texcoord, r.normal); }
uint64_t hash_key(const std::array<uint32_t, 3>& k) { return hash_triple(k[0], k[1], k[2]); }

// Numbers distinct keys 0, 1, 2, ... in order of first appearance. Open addressing with 4-byte
// slots: at the 2^24-vertex limit it needs a few hundred MiB where std::unordered_map's nodes
// would need over a GiB.
template <typename Key>
class DenseIndex {
 public:
  /// The number of `key`, giving it the next one if it is new (then *added is true).
  uint32_t index_of(const Key& key, bool* added) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    const size_t slot = find_slot(key);
    *added = slots_[slot] == kEmpty;
    if (*added) {
      slots_[slot] = uint32_t(keys_.size());
      keys_.push_back(key);
    }
    return slots_[slot];
  }
  size_t size() const { return keys_.size(); }

 private:
  static constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();

  size_t find_slot(const Key& key) const {
    const size_t mask = slots_.size() - 1;  // the size is a power of two
    for (size_t slot = size_t(hash_key(key)) & mask;; slot = (slot + 1) & mask) {
      if (slots_[slot] == kEmpty || keys_[slots_[slot]] == key) return slot;
    }
  }
  void grow() {
    slots_.assign(std::max<size_t>(1024, 2 * slots_.size()), kEmpty);
    for (uint32_t i = 0; i < keys_.size(); ++i) slots_[find_slot(keys_[i])] = i;
  }

  std::vector<uint32_t> slots_;
  std::vector<Key> keys_;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// Splits off the next whitespace-separated token; empty once the line is used up.
std::string_view next_token(std::string_view& rest) {
  size_t begin = 0;
  while (begin < rest.size() && is_space(rest[begin])) ++begin;
  size_t end = begin;
  while (end < rest.size() && !is_space(rest[end])) ++end;
  std::string_view token = rest.substr(begin, end - begin);
  rest.remove_prefix(end);
  return token;
}

// Diagnostics quote tokens from hostile files: cap their length and hide control bytes so
// that one message stays one readable line.
std::string quoted(std::string_view token) {
  constexpr size_t kMaxQuoted = 40;
  std::string text = "'";
  for (size_t i = 0; i < token.size() && i < kMaxQuoted; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    text += (c >= 0x20 && c < 0x7F) ? char(c) : '?';
  }
  if (token.size() > kMaxQuoted) text += "...";
  return text + "'";
}

class ObjParser {
 public:
  explicit ObjParser(const std::string& name) : name_(name) {}

  bool parse(std::string_view text, Mesh* out, std::string* error) {
    if (text.size() > kMaxObjBytes) {
      return fail_file(error, "file is larger than " + std::to_string(kMaxObjBytes >> 20) + " MiB");
    }
    size_t pos = 0;
    while (pos < text.size()) {
      size_t end = text.find_first_of("\r\n", pos);
      if (end == std::string_view::npos) end = text.size();
      ++line_;
      if (!parse_line(text.substr(pos, end - pos))) return fail_line(error);
      pos = end;
      if (pos < text.size())
        pos += (text[pos] == '\r' && pos + 1 < text.size() && text[pos + 1] == '\n') ? 2 : 1;
    }
    if (mesh_.indices.empty()) return fail_file(error, "no faces (f statements)");
    if (!layout_has_normal_) mesh_.normals.clear();
    if (!layout_has_texcoord_) mesh_.texcoords.clear();
    *out = std::move(mesh_);
    return true;
  }

 private:
  bool fail_file(std::string* error, const std::string& message) {
    if (error) *error = name_ + ": error: " + message;
    return false;
  }
  bool fail_line(std::string* error) {
    if (error) *error = name_ + ":" + std::to_string(line_) + ": error: " + message_;
    return false;
  }
  bool reject(std::string message) {
    message_ = std::move(message);
    return false;
  }

  bool parse_line(std::string_view line) {
    if (size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::string_view rest = line;
    const std::string_view keyword = next_token(rest);
    if (keyword == "v") return parse_vertex(rest);
    if (keyword == "vt") return parse_texcoord(rest);
    if (keyword == "vn") return parse_normal(rest);
    if (keyword == "f") return parse_face(rest);
    return true;  // blank, grouping, material, l/p and unknown statements: see the header
  }

  // Reads between `minimum` and `maximum` finite float values; all must be numbers even
  // when only the first few are used, so that a corrupt line is not half accepted.
  bool parse_numbers(std::string_view rest, const char* keyword, size_t minimum, size_t maximum,
                     std::array<float, 7>* values, size_t* count) {
    *count = 0;
    for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
      if (*count == maximum) {
        return reject(std::string(keyword) + ": too many values (at most " +
                      std::to_string(maximum) + ")");
      }
      std::string_view digits = token;
      // from_chars rejects a leading '+', which some exporters write.
      if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
      double value = 0;
      auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (ec == std::errc::result_out_of_range) {
        return reject("number " + quoted(token) + " is out of range");
      }
      if (ec != std::errc() || end != digits.data() + digits.size()) {
        return reject("malformed number " + quoted(token));
      }
      if (!std::isfinite(value) || std::fabs(value) > std::numeric_limits<float>::max()) {
        return reject("number " + quoted(token) + " is not a finite float");
      }
      (*values)[(*count)++] = static_cast<float>(value);
    }
    if (*count < minimum) {
      return reject(std::string(keyword) + ": expected at least " + std::to_string(minimum) +
                    " values, got " + std::to_string(*count));
    }
    return true;
  }

  bool check_list_size(size_t elements, const char* what) {
    if (elements < kMaxMeshVertices) return true;
    return reject(std::string("too many ") + what + " (more than " +
                  std::to_string(kMaxMeshVertices) + ")");
  }

  bool parse_vertex(std::string_view rest) {
    std::array<float, 7> values{};
    size_t count = 0;
    if (!check_list_size(positions_.size() / 3, "positions") ||
        !parse_numbers(rest, "v", 3, 7, &values, &count)) {
      return false;
    }
    positions_.insert(positions_.end(), values.begin(), values.begin() + 3);
    return true;
  }

  bool parse_texcoord(std::string_view rest) {
    std::array<float, 7> values{};
    size_t count = 0;
    if (!check_list_size(texcoords_.size() / 2, "texture coordinates") ||
        !parse_numbers(rest, "vt", 1, 3, &values, &count)) {
      return false;
    }
    texcoords_.insert(texcoords_.end(), values.begin(), values.begin() + 2);
    return true;
  }

  bool parse_normal(std::string_view rest) {
    std::array<float, 7> values{};
    size_t count = 0;
    if (!check_list_size(normals_.size() / 3, "normals") ||
        !parse_numbers(rest, "vn", 3, 3, &values, &count)) {
      return false;
    }
    normals_.insert(normals_.end(), values.begin(), values.begin() + 3);
    return true;
  }

  // Resolves one 1-based or negative (relative) OBJ index against the `defined` elements.
  bool resolve_index(std::string_view text, std::string_view token, size_t defined,
                     const char* what, uint32_t* index) {
    int64_t value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
      return reject("malformed face vertex " + quoted(token));
    }
    if (value == 0)
      return reject(std::string(what) + " index 0 in " + quoted(token) +
                    " is invalid (OBJ indices start at 1)");
    const int64_t resolved = value > 0 ? value - 1 : int64_t(defined) + value;
    if (resolved < 0 || resolved >= int64_t(defined)) {
      return reject(std::string(what) + " index " + std::to_string(value) + " in " + quoted(token) +
                    " is out of range (" + std::to_string(defined) + " defined above)");
    }
    *index = uint32_t(resolved);
    return true;
  }

  bool parse_face_vertex(std::string_view token, VertexRef* ref) {
    std::array<std::string_view, 3> parts;
    size_t part_count = 0;
    for (std::string_view rest = token;;) {
      const size_t slash = rest.find('/');
      if (part_count == parts.size()) return reject("malformed face vertex " + quoted(token));
      parts[part_count++] = rest.substr(0, slash);
      if (slash == std::string_view::npos) break;
      rest.remove_prefix(slash + 1);
    }
    // "v/" and "v/vt/" leave an empty last part; only the middle one may be empty (v//vn).
    if (part_count >= 2 && parts[part_count - 1].empty()) {
      return reject("malformed face vertex " + quoted(token));
    }
    if (!resolve_index(parts[0], token, positions_.size() / 3, "position", &ref->position)) {
      return false;
    }
    if (part_count >= 2 && !parts[1].empty() &&
        !resolve_index(parts[1], token, texcoords_.size() / 2, "texture coordinate",
                       &ref->texcoord)) {
      return false;
    }
    if (part_count == 3 &&
        !resolve_index(parts[2], token, normals_.size() / 3, "normal", &ref->normal)) {
      return false;
    }
    return check_layout(*ref, token);
  }

  bool check_layout(const VertexRef& ref, std::string_view token) {
    const bool has_texcoord = ref.texcoord != kAbsent, has_normal = ref.normal != kAbsent;
    if (layout_line_ == 0) {
      layout_line_ = line_;
      layout_has_texcoord_ = has_texcoord;
      layout_has_normal_ = has_normal;
      return true;
    }
    if (has_texcoord == layout_has_texcoord_ && has_normal == layout_has_normal_) return true;
    const auto form = [](bool texcoord, bool normal) {
      return std::string(texcoord ? (normal ? "v/vt/vn" : "v/vt") : (normal ? "v//vn" : "v"));
    };
    return reject("mixed face attributes: " + quoted(token) + " has the form " +
                  form(has_texcoord, has_normal) + " but the first face (line " +
                  std::to_string(layout_line_) + ") uses " +
                  form(layout_has_texcoord_, layout_has_normal_) +
                  "; every face vertex must use the same form");
  }

  bool output_vertex(const VertexRef& ref, uint32_t* index) {
    bool added = false;
    *index = vertex_of_.index_of(ref, &added);
    if (added) {
      if (*index >= kMaxMeshVertices) {
        return reject("too many distinct face vertices (more than " +
                      std::to_string(kMaxMeshVertices) + ")");
      }
      const float* p = &positions_[3 * size_t(ref.position)];
      mesh_.positions.insert(mesh_.positions.end(), p, p + 3);
      // Both lists stay parallel to positions until the end, where unused ones are dropped.
      const float* t = ref.texcoord != kAbsent ? &texcoords_[2 * size_t(ref.texcoord)] : kZeros;
      mesh_.texcoords.insert(mesh_.texcoords.end(), t, t + 2);
      const float* n = ref.normal != kAbsent ? &normals_[3 * size_t(ref.normal)] : kZeros;
      mesh_.normals.insert(mesh_.normals.end(), n, n + 3);
    }
    return true;
  }

  bool parse_face(std::string_view rest) {
    face_.clear();
    for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
      VertexRef ref;
      uint32_t index = 0;
      if (!parse_face_vertex(token, &ref) || !output_vertex(ref, &index)) return false;
      face_.push_back(index);
      if (face_.size() >= 3 && !emit_triangle()) return false;
    }
    if (face_.size() < 3) {
      return reject("face has " + std::to_string(face_.size()) +
                    " vertices; at least 3 are needed");
    }
    return true;
  }

  // Emits the fan triangle closing at the face's newest vertex, so that a polygon is
  // triangulated as it is read, without a second pass over its vertices.
  bool emit_triangle() {
    if (mesh_.indices.size() / 3 >= kMaxObjTriangles) {
      return reject("too many triangles (more than " + std::to_string(kMaxObjTriangles) + ")");
    }
    const size_t k = face_.size() - 1;
    mesh_.indices.insert(mesh_.indices.end(), {face_[0], face_[k - 1], face_[k]});
    return true;
  }

  static constexpr float kZeros[3] = {0, 0, 0};

  const std::string& name_;
  size_t line_ = 0;
  std::string message_;
  std::vector<float> positions_, texcoords_, normals_;  // the file's v, vt and vn lists
  std::vector<uint32_t> face_;                          // output indices of the current face
  DenseIndex<VertexRef> vertex_of_;                     // output vertex of each distinct triple
  size_t layout_line_ = 0;  // line of the first face vertex, which fixes the form for all
  bool layout_has_texcoord_ = false, layout_has_normal_ = false;
  Mesh mesh_;
};

}  // namespace

bool parse_obj(std::string_view text, const std::string& name, Mesh* out, std::string* error) {
  return ObjParser(name).parse(text, out, error);
}

bool load_obj(const std::string& path, Mesh* out, std::string* error) {
  const auto fail = [&](const std::string& message) {
    if (error) *error = path + ": error: " + message;
    return false;
  };
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) {
    return fail("cannot open: no such file");
  }
  if (ec) return fail("cannot open: " + ec.message());
  // Only regular files: a FIFO or a device such as /dev/zero has no size and never ends.
  if (!std::filesystem::is_regular_file(status)) return fail("not a regular file");
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return fail("cannot read size: " + ec.message());
  if (size > kMaxObjBytes) {
    return fail("file is larger than " + std::to_string(kMaxObjBytes >> 20) + " MiB");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) return fail(std::string("cannot open: ") + std::strerror(errno));
  std::string text(size_t(size), '\0');
  file.read(text.data(), std::streamsize(text.size()));
  if (file.bad()) return fail("read failed");
  text.resize(size_t(file.gcount()));
  // A file that grew after the size check would otherwise be parsed truncated.
  if (file.peek() != std::ifstream::traits_type::eof()) return fail("file changed while reading");
  return parse_obj(text, path, out, error);
}

void compute_smooth_normals(Mesh& mesh) {
  const size_t vertices = mesh.vertex_count();
  // Welds by exact position; +0 and -0 compare equal as floats but not as bits, so they are
  // folded first.
  const auto key_of = [&](size_t v) {
    std::array<uint32_t, 3> key{};
    for (int c = 0; c < 3; ++c) {
      const float x = mesh.positions[3 * v + c] + 0.0f;
      std::memcpy(&key[c], &x, sizeof x);
    }
    return key;
  };
  DenseIndex<std::array<uint32_t, 3>> group_of_position;
  std::vector<uint32_t> group(vertices);
  for (size_t v = 0; v < vertices; ++v) {
    bool added = false;
    group[v] = group_of_position.index_of(key_of(v), &added);
  }

  std::vector<glm::dvec3> sum(group_of_position.size(), glm::dvec3(0.0));
  const auto position = [&](uint32_t v) {
    return glm::dvec3(mesh.positions[3 * size_t(v)], mesh.positions[3 * size_t(v) + 1],
                      mesh.positions[3 * size_t(v) + 2]);
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    if (a >= vertices || b >= vertices || c >= vertices) continue;
    const glm::dvec3 pa = position(a);
    const glm::dvec3 face = glm::cross(position(b) - pa, position(c) - pa);
    for (uint32_t v : {a, b, c}) sum[group[v]] += face;
  }

  mesh.normals.assign(3 * vertices, 0.0f);
  for (size_t v = 0; v < vertices; ++v) {
    const glm::dvec3 n = sum[group[v]];
    const double length = glm::length(n);
    const glm::dvec3 unit =
        (length > 0 && std::isfinite(length)) ? n / length : glm::dvec3(0.0, 0.0, 1.0);
    for (int c = 0; c < 3; ++c) mesh.normals[3 * v + c] = static_cast<float>(unit[c]);
  }
}

}  // namespace fragcheck::mesh
