#include "ir/types.h"

#include "base/check.h"

namespace fragcheck::ir {

const char* scalar_name(ScalarType t) {
  switch (t) {
    case ScalarType::kFloat: return "float";
    case ScalarType::kInt: return "int";
    case ScalarType::kUint: return "uint";
    case ScalarType::kBool: return "bool";
  }
  return "?";
}

const char* precision_name(Precision p) {
  switch (p) {
    case Precision::kNone: return "";
    case Precision::kLow: return "lowp";
    case Precision::kMedium: return "mediump";
    case Precision::kHigh: return "highp";
  }
  return "?";
}

Type Type::scalar_of(ScalarType s) {
  Type t;
  t.kind = Kind::kScalar;
  t.scalar = s;
  return t;
}

Type Type::vector_of(ScalarType s, int n) {
  if (n == 1) return scalar_of(s);
  Type t;
  t.kind = Kind::kVector;
  t.scalar = s;
  t.rows = static_cast<uint8_t>(n);
  return t;
}

Type Type::matrix_of(int cols, int rows) {
  Type t;
  t.kind = Kind::kMatrix;
  t.scalar = ScalarType::kFloat;
  t.cols = static_cast<uint8_t>(cols);
  t.rows = static_cast<uint8_t>(rows);
  return t;
}

Type Type::array_of(const Type& element, uint32_t size) {
  Type t;
  t.kind = Kind::kArray;
  t.array_size = size;
  t.element = std::make_shared<Type>(element);
  return t;
}

uint32_t Type::slot_count() const {
  switch (kind) {
    case Kind::kVoid: return 0;
    case Kind::kScalar: return 1;
    case Kind::kVector: return rows;
    case Kind::kMatrix: return uint32_t(rows) * cols;
    case Kind::kSampler: return 1;
    case Kind::kArray: return array_size * element->slot_count();
    case Kind::kStruct: {
      uint32_t n = 0;
      for (const auto& f : *fields) n += f.type.slot_count();
      return n;
    }
  }
  return 0;
}

ScalarType Type::slot_scalar(uint32_t k) const {
  switch (kind) {
    case Kind::kSampler: return ScalarType::kUint;
    case Kind::kArray: return element->slot_scalar(k % element->slot_count());
    case Kind::kStruct:
      for (const auto& f : *fields) {
        uint32_t n = f.type.slot_count();
        if (k < n) return f.type.slot_scalar(k);
        k -= n;
      }
      FC_CHECK_FAIL("slot index past the end of a struct");
    default: return scalar;
  }
}

std::string Type::str() const {
  auto prefix = [](ScalarType s) {
    switch (s) {
      case ScalarType::kFloat: return "";
      case ScalarType::kInt: return "i";
      case ScalarType::kUint: return "u";
      case ScalarType::kBool: return "b";
    }
    return "";
  };
  switch (kind) {
    case Kind::kVoid: return "void";
    case Kind::kScalar: return scalar_name(scalar);
    case Kind::kVector: return std::string(prefix(scalar)) + "vec" + std::to_string(rows);
    case Kind::kMatrix:
      if (rows == cols) return "mat" + std::to_string(cols);
      return "mat" + std::to_string(cols) + "x" + std::to_string(rows);
    case Kind::kArray: return element->str() + "[" + std::to_string(array_size) + "]";
    case Kind::kStruct: return "struct " + struct_name;
    case Kind::kSampler: {
      std::string s = "sampler";
      switch (sampler_dim) {
        case SamplerDim::k2D: s += "2D"; break;
        case SamplerDim::k3D: s += "3D"; break;
        case SamplerDim::kCube: s += "Cube"; break;
        case SamplerDim::k2DArray: s += "2DArray"; break;
      }
      if (sampler_shadow) s += "Shadow";
      return std::string(prefix(scalar)) + s;
    }
  }
  return "?";
}

bool Type::operator==(const Type& o) const {
  if (kind != o.kind) return false;
  switch (kind) {
    case Kind::kVoid: return true;
    case Kind::kScalar:
    case Kind::kVector: return scalar == o.scalar && rows == o.rows;
    case Kind::kMatrix: return rows == o.rows && cols == o.cols;
    case Kind::kSampler:
      return scalar == o.scalar && sampler_dim == o.sampler_dim && sampler_shadow == o.sampler_shadow;
    case Kind::kArray: return array_size == o.array_size && *element == *o.element;
    case Kind::kStruct: {
      if (struct_name != o.struct_name || fields->size() != o.fields->size()) return false;
      for (size_t i = 0; i < fields->size(); ++i) {
        if ((*fields)[i].name != (*o.fields)[i].name || (*fields)[i].type != (*o.fields)[i].type)
          return false;
      }
      return true;
    }
  }
  return false;
}

}  // namespace fragcheck::ir
