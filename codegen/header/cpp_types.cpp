// GLSL types, names and constants spelled as C++ for emitted headers (cpp_types.h).
#include "codegen/header/cpp_types.h"

#include <bit>
#include <charconv>
#include <cmath>

namespace fragcheck::codegen::header {

std::string cpp_scalar(ir::ScalarType t) {
  switch (t) {
    case ir::ScalarType::kFloat: return "float";
    case ir::ScalarType::kInt: return "int32_t";
    case ir::ScalarType::kUint: return "uint32_t";
    case ir::ScalarType::kBool: return "bool";
  }
  return "float";
}

namespace {

const char* glm_prefix(ir::ScalarType t) {
  switch (t) {
    case ir::ScalarType::kFloat: return "";
    case ir::ScalarType::kInt: return "i";
    case ir::ScalarType::kUint: return "u";
    case ir::ScalarType::kBool: return "b";
  }
  return "";
}

}  // namespace

std::string cpp_type(const ir::Type& t) {
  switch (t.kind) {
    case ir::Type::Kind::kVoid: return "void";
    case ir::Type::Kind::kScalar: return cpp_scalar(t.scalar);
    case ir::Type::Kind::kVector: return std::string("glm::") + glm_prefix(t.scalar) + "vec" + std::to_string(t.rows);
    case ir::Type::Kind::kMatrix:
      // GLSL matCxR and GLM's matCxR both have C columns of R rows, stored column-major.
      if (t.cols == t.rows) return "glm::mat" + std::to_string(t.cols);
      return "glm::mat" + std::to_string(t.cols) + "x" + std::to_string(t.rows);
    case ir::Type::Kind::kArray:
      return "std::array<" + cpp_type(*t.element) + ", " + std::to_string(t.array_size) + ">";
    case ir::Type::Kind::kStruct: return identifier(t.struct_name.empty() ? "AnonymousStruct" : t.struct_name);
    case ir::Type::Kind::kSampler: return "int32_t";  // a texture unit; never generated
  }
  return "void";
}

std::string element_path(const std::string& base, const ir::Type& t, uint32_t k) {
  switch (t.kind) {
    case ir::Type::Kind::kVector: return base + "[" + std::to_string(k) + "]";
    case ir::Type::Kind::kMatrix:
      return base + "[" + std::to_string(k / t.rows) + "][" + std::to_string(k % t.rows) + "]";
    case ir::Type::Kind::kArray: {
      uint32_t each = t.element->slot_count();
      return element_path(base + "[" + std::to_string(k / each) + "]", *t.element, k % each);
    }
    case ir::Type::Kind::kStruct:
      for (const ir::StructField& f : *t.fields) {
        uint32_t n = f.type.slot_count();
        if (k < n) return element_path(base + "." + identifier(f.name), f.type, k);
        k -= n;
      }
      return base;
    default: return base;
  }
}

std::string element_suffix(const ir::Type& t, uint32_t k) {
  static const char* const kXyzw[4] = {"x", "y", "z", "w"};
  switch (t.kind) {
    case ir::Type::Kind::kVector: return kXyzw[k & 3];
    case ir::Type::Kind::kMatrix: return "c" + std::to_string(k / t.rows) + "r" + std::to_string(k % t.rows);
    case ir::Type::Kind::kArray: {
      uint32_t each = t.element->slot_count();
      std::string inner = element_suffix(*t.element, k % each);
      return std::to_string(k / each) + (inner.empty() ? "" : "_" + inner);
    }
    case ir::Type::Kind::kStruct:
      for (const ir::StructField& f : *t.fields) {
        uint32_t n = f.type.slot_count();
        if (k < n) {
          std::string inner = element_suffix(f.type, k);
          return identifier(f.name) + (inner.empty() ? "" : "_" + inner);
        }
        k -= n;
      }
      return "";
    default: return "";
  }
}

std::string identifier(const std::string& glsl_name) {
  // C++ keywords and alternative tokens that are not GLSL keywords (so may be GLSL names).
  static const std::set<std::string> kCppWords = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "catch", "char",
      "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "consteval", "constexpr",
      "constinit", "const_cast", "co_await", "co_return", "co_yield", "decltype", "delete",
      "double", "dynamic_cast", "enum", "explicit", "export", "extern", "friend", "goto",
      "inline", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr",
      "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
      "requires", "short", "signed", "sizeof", "static", "static_assert", "static_cast",
      "template", "this", "thread_local", "throw", "try", "typedef", "typeid", "typename",
      "union", "unsigned", "using", "virtual", "volatile", "wchar_t", "xor", "xor_eq",
      "glm", "std", "fragcheck_glsl", "int32_t", "uint32_t", "uint64_t", "size_t",
      "uniforms"};  // the name of the Uniforms parameter
  std::string s;
  for (char c : glsl_name) s += (isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (s.empty() || isdigit(static_cast<unsigned char>(s[0]))) s = "v_" + s;
  // C++ reserves names with a double underscore or a leading underscore and capital.
  for (size_t at; (at = s.find("__")) != std::string::npos;) s.replace(at, 2, "_u_");
  if (s[0] == '_') s = "u" + s;
  if (kCppWords.count(s)) s += "_";
  return s;
}

std::string literal(ir::ScalarType t, uint32_t bits) {
  switch (t) {
    case ir::ScalarType::kBool: return bits ? "true" : "false";
    case ir::ScalarType::kUint: return std::to_string(bits) + "u";
    case ir::ScalarType::kInt: {
      int32_t v = int32_t(bits);
      if (v == INT32_MIN) return "(-2147483647 - 1)";
      return v < 0 ? "(" + std::to_string(v) + ")" : std::to_string(v);
    }
    case ir::ScalarType::kFloat: {
      float f = std::bit_cast<float>(bits);
      if (std::isnan(f)) return "fragcheck_glsl::from_bits<float>(" + std::to_string(bits) + "u)";
      if (std::isinf(f)) return f > 0 ? "std::numeric_limits<float>::infinity()" : "(-std::numeric_limits<float>::infinity())";
      // The shortest decimal that reads back as exactly these bits.
      char buf[64];
      auto r = std::to_chars(buf, buf + sizeof buf, f);
      std::string s(buf, r.ptr);
      if (s.find_first_of(".e") == std::string::npos) s += ".0";
      s += "f";
      return f < 0 || std::signbit(f) ? "(" + s + ")" : s;
    }
  }
  return "0";
}

void collect_structs(const ir::Type& t, std::vector<ir::Type>& out) {
  if (t.is_array()) return collect_structs(*t.element, out);
  if (!t.is_struct()) return;
  for (const ir::Type& seen : out)
    if (seen == t) return;
  for (const ir::StructField& f : *t.fields) collect_structs(f.type, out);
  out.push_back(t);
}

std::string struct_definition(const ir::Type& t) {
  std::string s = "struct " + cpp_type(t) + " {\n";
  for (const ir::StructField& f : *t.fields) s += "  " + cpp_type(f.type) + " " + identifier(f.name) + "{};\n";
  return s + "};\n";
}

std::string NameTable::unique(const std::string& base) {
  std::string name = base;
  for (int n = 2; used_.count(name); ++n) name = base + "_" + std::to_string(n);
  used_.insert(name);
  return name;
}

}  // namespace fragcheck::codegen::header
