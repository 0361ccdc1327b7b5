// Parser for the dEQP shader-library `.test` format (upstream: framework/opengl/
// gluShaderLibrary.cpp). It reproduces that tokenizer and grammar, including its quirks
// (shader-source escapes, first-line indentation stripping, value literals), so that the text
// handed to the compiler is byte-for-byte what dEQP would compile. It is self-contained: no
// dependency on ir/, frontend/ or interp/, so it can be unit-tested on its own.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fragcheck::conformance::deqp {

/// The value types a `values` block can hold (dEQP's basic types minus samplers).
enum class DataType : uint8_t {
  kFloat,
  kVec2,
  kVec3,
  kVec4,
  kMat2,
  kMat2x3,
  kMat2x4,
  kMat3x2,
  kMat3,
  kMat3x4,
  kMat4x2,
  kMat4x3,
  kMat4,
  kInt,
  kIvec2,
  kIvec3,
  kIvec4,
  kUint,
  kUvec2,
  kUvec3,
  kUvec4,
  kBool,
  kBvec2,
  kBvec3,
  kBvec4,
};

enum class ScalarKind : uint8_t { kFloat, kInt, kUint, kBool };

/// GLSL spelling ("vec3", "mat2x3", ...).
const char* data_type_name(DataType t);
/// Type from its GLSL spelling, or nullopt.
std::optional<DataType> data_type_from_name(const std::string& s);
ScalarKind scalar_kind(DataType t);
/// Number of scalars (mat2x3 = 6).
int scalar_count(DataType t);
bool is_matrix(DataType t);
/// Matrix columns and rows; a non-matrix has 1 column of scalar_count rows.
int matrix_columns(DataType t);
int matrix_rows(DataType t);
/// The float type with the same number of scalars/shape (ivec3 -> vec3, bool -> float);
/// dEQP's getDataTypeFloatScalars.
DataType float_type_of(DataType t);

enum class Storage : uint8_t { kInput, kOutput, kUniform };

/// One `input|output|uniform TYPE NAME = ...;` entry. `elements` holds rows*scalar_count
/// numbers, row-major over rows, matrices column-major inside a row (as written). Floats are
/// already rounded to binary32 (dEQP parses with atof then casts to float); ints hold the
/// int32 value; uints the uint32 value; bools 0/1.
struct Value {
  Storage storage = Storage::kInput;
  DataType type = DataType::kFloat;
  std::string name;
  std::vector<double> elements;
  int line = 0;

  int rows() const { return static_cast<int>(elements.size()) / scalar_count(type); }
  /// The scalars of one row.
  std::vector<double> row(int r) const;
};

struct ValueBlock {
  std::vector<Value> inputs, outputs, uniforms;
};

enum class Expect : uint8_t {
  kPass,
  kCompileFail,
  kLinkFail,
  kCompileOrLinkFail,
  kValidationFail,
  kBuildSuccessful,
};
const char* expect_name(Expect e);

enum class Stage : uint8_t { kVertex, kFragment, kGeometry, kTessControl, kTessEval };
constexpr int kStageCount = 5;
constexpr uint32_t stage_bit(Stage s) { return 1u << static_cast<uint32_t>(s); }
constexpr uint32_t kAllStages = 0xffffffffu;
const char* stage_name(Stage s);

/// `version N [es]`; the default is 100 es.
struct GlslVersion {
  int number = 100;
  bool es = true;
  bool operator==(const GlslVersion&) const = default;
};
/// "#version 100", "#version 300 es", "#version 130", ...
std::string version_declaration(GlslVersion v);
/// "GLSL ES 3.00", "GLSL 1.30".
std::string version_name(GlslVersion v);
/// in/out instead of attribute/varying/gl_FragColor (300-320 es, 330-460).
bool uses_in_out(GlslVersion v);

/// `require extension { "A" | "B" } [in { vertex, fragment }]`: the first supported
/// alternative is enabled in the listed stages.
struct RequiredExtension {
  std::vector<std::string> alternatives;
  uint32_t stages = kAllStages;
};

enum class CapabilityKind : uint8_t {
  kLimit,
  kFullGlslEs100Support,
  kOnlyGlslEs100Support,
  kExactlyOneDrawBuffer,
};
struct RequiredCapability {
  CapabilityKind kind = CapabilityKind::kLimit;
  std::string limit_name;  // kLimit: "GL_MAX_..."
  int limit_value = 0;     // kLimit: the implementation value must be > this
};

/// Sources of one program, per stage (dEQP allows several shaders per stage).
struct ProgramSpec {
  std::vector<std::string> sources[kStageCount];
  uint32_t active_stages = 0;                 // pipeline programs only
  std::vector<RequiredExtension> extensions;  // pipeline programs only
};

/// One `case ... end`.
struct CaseSpec {
  std::string name;
  std::string desc;
  std::string file;  // the file the case text came from (imports give a different one)
  int line = 0;
  GlslVersion version;
  Expect expect = Expect::kPass;
  bool output_color = false;  // `output_color TYPE` (ignored by the GL runner)
  std::optional<DataType> output_format;
  ValueBlock values;
  std::vector<RequiredCapability> capabilities;
  std::vector<RequiredExtension> extensions;
  /// Non-empty for a `both` case (then `program` is empty); dEQP decides on emptiness too.
  std::string both_source;
  /// Explicit vertex/fragment/... sources of a complete case.
  ProgramSpec program;
  /// `pipeline_program ... end` blocks (separable programs).
  std::vector<ProgramSpec> pipeline;

  bool has_capability(CapabilityKind k) const;
};

/// A group or a case, in file order.
struct Node {
  enum class Kind : uint8_t { kGroup, kCase } kind = Kind::kCase;
  // kGroup:
  std::string name;
  std::string desc;
  int line = 0;
  std::vector<Node> children;
  // kCase:
  CaseSpec spec;
};

struct ParseError {
  std::string file;
  int line = 0;
  std::string message;
  /// "file:line: error: message".
  std::string str() const;
};

struct ParseResult {
  std::vector<Node> nodes;  // complete only when ok()
  std::optional<ParseError> error;
  bool ok() const { return !error.has_value(); }
};

/// Reads an imported file; returns nullopt when it cannot be read.
using FileLoader = std::function<std::optional<std::string>(const std::string& path)>;

/// Reads a file from disk (binary, as dEQP's resource loader does).
std::optional<std::string> read_text_file(const std::string& path);

/// Parses `.test` text. `file` names it in errors and is the base for `import` paths, which
/// `loader` reads (default: from disk). Never throws; the first syntax error stops the parse,
/// as in dEQP.
ParseResult parse_text(const std::string& text, const std::string& file,
                       const FileLoader& loader = read_text_file);

/// parse_text on a file's contents; an unreadable file is a ParseError.
ParseResult parse_file(const std::string& path, const FileLoader& loader = read_text_file);

/// dEQP's decoding of a `""..""` token body (without the quotes): drop spaces and one line
/// break after the opening quotes, decode `\n`, `\t`, `\x`, then strip the first line's
/// indentation from every line. Exposed for tests.
std::string decode_shader_source(const std::string& body);
/// dEQP's removeExtraIndentation. Exposed for tests.
std::string remove_extra_indentation(const std::string& source);

/// dEQP's spec validation (gluShaderLibrary.cpp isValid): row counts, stage combinations,
/// full_glsl_es_100_support use. Returns an empty string when valid, else the reason.
std::string validate_case(const CaseSpec& spec);

}  // namespace fragcheck::conformance::deqp
