// The data model of the dEQP shader-library format: value types, versions, names, and dEQP's
// spec validation (gluShaderLibrary.cpp isValid). Kept apart from the parser proper so that
// each file stays about one thing.
#include <string>

#include "conformance/deqp/parser.h"

namespace fragcheck::conformance::deqp {

namespace {

struct TypeInfo {
  DataType type;
  const char* name;
  ScalarKind scalar;
  int cols, rows;  // non-matrix: cols = 1, rows = components
};

// Order matches DataType.
constexpr TypeInfo kTypes[] = {
    {DataType::kFloat, "float", ScalarKind::kFloat, 1, 1},
    {DataType::kVec2, "vec2", ScalarKind::kFloat, 1, 2},
    {DataType::kVec3, "vec3", ScalarKind::kFloat, 1, 3},
    {DataType::kVec4, "vec4", ScalarKind::kFloat, 1, 4},
    {DataType::kMat2, "mat2", ScalarKind::kFloat, 2, 2},
    {DataType::kMat2x3, "mat2x3", ScalarKind::kFloat, 2, 3},
    {DataType::kMat2x4, "mat2x4", ScalarKind::kFloat, 2, 4},
    {DataType::kMat3x2, "mat3x2", ScalarKind::kFloat, 3, 2},
    {DataType::kMat3, "mat3", ScalarKind::kFloat, 3, 3},
    {DataType::kMat3x4, "mat3x4", ScalarKind::kFloat, 3, 4},
    {DataType::kMat4x2, "mat4x2", ScalarKind::kFloat, 4, 2},
    {DataType::kMat4x3, "mat4x3", ScalarKind::kFloat, 4, 3},
    {DataType::kMat4, "mat4", ScalarKind::kFloat, 4, 4},
    {DataType::kInt, "int", ScalarKind::kInt, 1, 1},
    {DataType::kIvec2, "ivec2", ScalarKind::kInt, 1, 2},
    {DataType::kIvec3, "ivec3", ScalarKind::kInt, 1, 3},
    {DataType::kIvec4, "ivec4", ScalarKind::kInt, 1, 4},
    {DataType::kUint, "uint", ScalarKind::kUint, 1, 1},
    {DataType::kUvec2, "uvec2", ScalarKind::kUint, 1, 2},
    {DataType::kUvec3, "uvec3", ScalarKind::kUint, 1, 3},
    {DataType::kUvec4, "uvec4", ScalarKind::kUint, 1, 4},
    {DataType::kBool, "bool", ScalarKind::kBool, 1, 1},
    {DataType::kBvec2, "bvec2", ScalarKind::kBool, 1, 2},
    {DataType::kBvec3, "bvec3", ScalarKind::kBool, 1, 3},
    {DataType::kBvec4, "bvec4", ScalarKind::kBool, 1, 4},
};

const TypeInfo& info(DataType t) { return kTypes[static_cast<int>(t)]; }

}  // namespace

const char* data_type_name(DataType t) { return info(t).name; }

std::optional<DataType> data_type_from_name(const std::string& s) {
  for (const auto& t : kTypes)
    if (s == t.name) return t.type;
  return std::nullopt;
}

ScalarKind scalar_kind(DataType t) { return info(t).scalar; }
int scalar_count(DataType t) { return info(t).cols * info(t).rows; }
bool is_matrix(DataType t) { return info(t).cols > 1; }
int matrix_columns(DataType t) { return info(t).cols; }
int matrix_rows(DataType t) { return info(t).rows; }

DataType float_type_of(DataType t) {
  if (scalar_kind(t) == ScalarKind::kFloat) return t;
  switch (scalar_count(t)) {
    case 1:
      return DataType::kFloat;
    case 2:
      return DataType::kVec2;
    case 3:
      return DataType::kVec3;
    default:
      return DataType::kVec4;
  }
}

std::vector<double> Value::row(int r) const {
  const int n = scalar_count(type);
  return std::vector<double>(elements.begin() + static_cast<ptrdiff_t>(r) * n,
                             elements.begin() + static_cast<ptrdiff_t>(r + 1) * n);
}

const char* expect_name(Expect e) {
  switch (e) {
    case Expect::kPass:
      return "pass";
    case Expect::kCompileFail:
      return "compile_fail";
    case Expect::kLinkFail:
      return "link_fail";
    case Expect::kCompileOrLinkFail:
      return "compile_or_link_fail";
    case Expect::kValidationFail:
      return "validation_fail";
    case Expect::kBuildSuccessful:
      return "build_successful";
  }
  return "?";
}

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::kVertex:
      return "vertex";
    case Stage::kFragment:
      return "fragment";
    case Stage::kGeometry:
      return "geometry";
    case Stage::kTessControl:
      return "tessellation_control";
    case Stage::kTessEval:
      return "tessellation_evaluation";
  }
  return "?";
}

std::string version_declaration(GlslVersion v) {
  return "#version " + std::to_string(v.number) + (v.es && v.number != 100 ? " es" : "");
}

std::string version_name(GlslVersion v) {
  const std::string num = std::to_string(v.number / 100) + "." + (v.number % 100 < 10 ? "0" : "") +
                          std::to_string(v.number % 100);
  return (v.es ? "GLSL ES " : "GLSL ") + num;
}

bool uses_in_out(GlslVersion v) {
  if (v.es) return v.number >= 300;
  return v.number >= 330;
}

bool CaseSpec::has_capability(CapabilityKind k) const {
  for (const auto& c : capabilities)
    if (c.kind == k) return true;
  return false;
}

std::string ParseError::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!s.empty()) s += ": ";
  return s + "error: " + message;
}

std::string validate_case(const CaseSpec& spec) {
  // Value block (isValid(ValueBlock)): each storage class has one row count.
  const std::vector<Value>* groups[] = {&spec.values.inputs, &spec.values.outputs,
                                        &spec.values.uniforms};
  for (const auto* values : groups) {
    if (values->empty()) continue;
    const size_t rows = (*values)[0].elements.size() / scalar_count((*values)[0].type);
    for (const Value& v : *values)
      if (v.elements.size() != rows * scalar_count(v.type))
        return "value '" + v.name + "' has invalid number of scalars (" + std::to_string(v.rows()) +
               " rows, expected " + std::to_string(rows) + ")";
  }
  if (!spec.values.inputs.empty() && !spec.values.outputs.empty() &&
      spec.values.inputs[0].rows() != spec.values.outputs[0].rows())
    return "number of input and output elements don't match (" +
           std::to_string(spec.values.inputs[0].rows()) + " vs " +
           std::to_string(spec.values.outputs[0].rows()) + ")";

  if (spec.has_capability(CapabilityKind::kFullGlslEs100Support)) {
    if (!(spec.version == GlslVersion{100, true}))
      return "full GLSL ES 1.00 support requested for other GLSL version";
    if (spec.expect != Expect::kPass && spec.expect != Expect::kValidationFail &&
        spec.expect != Expect::kBuildSuccessful)
      return "full GLSL ES 1.00 support doesn't make sense when expecting compile/link failure";
  }

  if (!spec.both_source.empty()) return "";
  if (spec.pipeline.empty()) {
    const bool has_vertex = !spec.program.sources[static_cast<int>(Stage::kVertex)].empty();
    const bool has_fragment = !spec.program.sources[static_cast<int>(Stage::kFragment)].empty();
    if (!has_vertex || !has_fragment)
      return "complete case must have at least vertex and fragment shaders";
    return "";
  }
  // Separable pipeline programs.
  const uint32_t vf = stage_bit(Stage::kVertex) | stage_bit(Stage::kFragment);
  const uint32_t tess = stage_bit(Stage::kTessControl) | stage_bit(Stage::kTessEval);
  uint32_t used = 0;
  for (const ProgramSpec& p : spec.pipeline) {
    for (int s = 0; s < kStageCount; ++s) {
      const uint32_t bit = 1u << s;
      const bool has = !p.sources[s].empty();
      const bool enabled = (p.active_stages & bit) != 0;
      if (has != enabled)
        return std::string("inconsistent source/enable for shader stage ") +
               stage_name(static_cast<Stage>(s));
      if (has && (used & bit))
        return std::string("stage ") + stage_name(static_cast<Stage>(s)) +
               " enabled on multiple programs";
      if (enabled) used |= bit;
    }
  }
  if ((used & vf) != vf) return "vertex and fragment shaders are mandatory";
  if ((used & tess) != 0 && (used & tess) != tess)
    return "both tessellation control and eval shaders must be either enabled or disabled";
  return "";
}

}  // namespace fragcheck::conformance::deqp
