// GLSL types as the IR sees them: scalars per lane, and the aggregate shapes the frontend
// flattens into consecutive registers (vectors, column-major matrices, structs, arrays).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fragcheck::ir {

enum class ScalarType : uint8_t { kFloat, kInt, kUint, kBool };
enum class Precision : uint8_t { kNone, kLow, kMedium, kHigh };

const char* scalar_name(ScalarType t);
const char* precision_name(Precision p);

enum class SamplerDim : uint8_t { k2D, k3D, kCube, k2DArray };

struct Type;
struct StructField;

/// A GLSL type. Every value of a type occupies slot_count() consecutive scalar registers:
/// vectors in component order, matrices column by column, structs field by field, arrays
/// element by element. A sampler occupies one register holding its texture unit.
struct Type {
  enum class Kind : uint8_t { kVoid, kScalar, kVector, kMatrix, kStruct, kArray, kSampler };
  Kind kind = Kind::kVoid;
  ScalarType scalar = ScalarType::kFloat;  // component type of scalar/vector/matrix
  uint8_t rows = 1;                        // vector size, or matrix rows
  uint8_t cols = 1;                        // matrix columns
  uint32_t array_size = 0;                 // for kArray
  std::shared_ptr<const Type> element;     // for kArray
  std::shared_ptr<const std::vector<StructField>> fields;  // for kStruct
  std::string struct_name;                 // for kStruct
  SamplerDim sampler_dim = SamplerDim::k2D;
  bool sampler_shadow = false;

  static Type scalar_of(ScalarType s);
  static Type vector_of(ScalarType s, int n);
  static Type matrix_of(int cols, int rows);
  static Type array_of(const Type& element, uint32_t size);

  bool is_scalar() const { return kind == Kind::kScalar; }
  bool is_vector() const { return kind == Kind::kVector; }
  bool is_matrix() const { return kind == Kind::kMatrix; }
  bool is_array() const { return kind == Kind::kArray; }
  bool is_struct() const { return kind == Kind::kStruct; }
  bool is_sampler() const { return kind == Kind::kSampler; }
  /// scalar, vector or matrix
  bool is_numeric() const { return is_scalar() || is_vector() || is_matrix(); }
  /// number of components of a scalar/vector, or of one matrix column
  int components() const { return kind == Kind::kMatrix ? rows : rows; }

  uint32_t slot_count() const;
  /// the scalar type that register k of a value of this type holds
  ScalarType slot_scalar(uint32_t k) const;
  std::string str() const;  // GLSL spelling, e.g. "vec3", "float[4]", "struct S"
  bool operator==(const Type& o) const;
  bool operator!=(const Type& o) const { return !(*this == o); }
};

struct StructField {
  std::string name;
  Type type;
  Precision precision = Precision::kNone;
};

/// Where an op came from, so runtime findings point at the user's line.
struct SourceLoc {
  uint16_t file = 0;  // index into Module::files
  uint32_t line = 0;
  uint32_t column = 0;
};

}  // namespace fragcheck::ir
