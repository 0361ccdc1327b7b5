#include "interp/uniforms.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>

namespace fragcheck::interp {

UniformStore::UniformStore(const Program& program) {
  for (const ir::Module* m : {&program.vertex(), &program.fragment()})
    for (const ir::InterfaceVar& u : m->uniforms) {
      if (entries_.count(u.name)) continue;
      Entry e;
      e.type = u.type;
      e.bits.assign(u.type.slot_count(), 0u);
      if (u.initializer.size() == e.bits.size()) e.bits = u.initializer;
      // Built-in matrices of the desktop compatibility profile start as identity.
      if (u.name.rfind("gl_", 0) == 0 && u.type.is_matrix())
        for (int c = 0; c < u.type.cols && c < u.type.rows; ++c)
          e.bits[size_t(c * u.type.rows + c)] = std::bit_cast<uint32_t>(1.0f);
      entries_.emplace(u.name, std::move(e));
    }
}

bool UniformStore::resolve(const std::string& path, Entry** entry, uint32_t* offset, ir::Type* leaf) {
  size_t end = path.find_first_of("[.");
  std::string base = path.substr(0, end);
  auto it = entries_.find(base);
  if (it == entries_.end()) return false;
  ir::Type t = it->second.type;
  uint32_t off = 0;
  size_t pos = end;
  while (pos != std::string::npos && pos < path.size()) {
    if (path[pos] == '[') {
      size_t close = path.find(']', pos);
      if (close == std::string::npos || !t.is_array()) return false;
      std::string num = path.substr(pos + 1, close - pos - 1);
      if (num.empty() || num.size() > 9 || !std::all_of(num.begin(), num.end(), ::isdigit)) return false;
      uint32_t idx = uint32_t(std::stoul(num));
      if (idx >= t.array_size) return false;
      ir::Type e = *t.element;
      off += idx * e.slot_count();
      t = e;
      pos = close + 1;
    } else if (path[pos] == '.') {
      size_t next = path.find_first_of("[.", pos + 1);
      std::string field = path.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
      if (!t.is_struct()) return false;
      bool found = false;
      for (const ir::StructField& f : *t.fields) {
        if (f.name == field) {
          t = f.type;
          found = true;
          break;
        }
        off += f.type.slot_count();
      }
      if (!found) return false;
      pos = next;
    } else {
      return false;
    }
  }
  // An array named without an index means its first element (glGetUniformLocation rules).
  if (t.is_array() && (path.empty() || path.back() != ']')) t = *t.element;
  *entry = &it->second;
  *offset = off;
  *leaf = t;
  return true;
}

UniformStore::SetStatus UniformStore::set(const std::string& path, const std::vector<double>& values) {
  Entry* e = nullptr;
  uint32_t off = 0;
  ir::Type leaf;
  if (!resolve(path, &e, &off, &leaf)) return entries_.count(path.substr(0, path.find_first_of("[."))) ? SetStatus::kBadPath : SetStatus::kNotFound;
  if (values.size() < leaf.slot_count()) return SetStatus::kTooFewValues;
  if (off + values.size() > e->bits.size()) return SetStatus::kTooManyValues;
  for (size_t k = 0; k < values.size(); ++k) {
    double v = values[k];
    uint32_t bits = 0;
    switch (e->type.slot_scalar(off + uint32_t(k))) {
      case ir::ScalarType::kFloat: bits = std::bit_cast<uint32_t>(float(v)); break;
      case ir::ScalarType::kInt: bits = uint32_t(int32_t(std::isfinite(v) ? std::clamp(v, -2147483648.0, 2147483647.0) : 0)); break;
      case ir::ScalarType::kUint: bits = uint32_t(std::isfinite(v) ? std::clamp(v, 0.0, 4294967295.0) : 0); break;
      case ir::ScalarType::kBool: bits = v != 0 ? 1u : 0u; break;
    }
    e->bits[off + k] = bits;
  }
  return SetStatus::kOk;
}

UniformStore::SetStatus UniformStore::set_bits(const std::string& path, const std::vector<uint32_t>& bits) {
  Entry* e = nullptr;
  uint32_t off = 0;
  ir::Type leaf;
  if (!resolve(path, &e, &off, &leaf)) return SetStatus::kNotFound;
  if (bits.size() < leaf.slot_count()) return SetStatus::kTooFewValues;
  if (off + bits.size() > e->bits.size()) return SetStatus::kTooManyValues;
  for (size_t k = 0; k < bits.size(); ++k) e->bits[off + k] = bits[k];
  return SetStatus::kOk;
}

const ir::Type* UniformStore::leaf_type(const std::string& path) const {
  static thread_local ir::Type leaf;
  Entry* e = nullptr;
  uint32_t off = 0;
  if (!const_cast<UniformStore*>(this)->resolve(path, &e, &off, &leaf)) return nullptr;
  return &leaf;
}

const std::vector<uint32_t>* UniformStore::values(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second.bits;
}

}  // namespace fragcheck::interp
