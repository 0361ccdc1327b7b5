// piglit .shader_test parsing; see piglit_parser.h. Function and format names in comments
// refer to upstream shader_runner.c / parser_utils.c / piglit-vbo.cpp.
#include "conformance/piglit/parser.h"

#include "base/text_file.h"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fragcheck::conformance::piglit {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// parse_whitespace: skip whitespace up to the end of the line.
const char* skip_ws(const char* s) {
  while (is_space(*s) && *s != '\n') ++s;
  return s;
}

/// C's double -> float conversion as x86 performs it (out-of-range values become infinities),
/// without the undefined behaviour of a plain cast.
float narrow_to_float(double d) {
  if (std::isfinite(d) && std::fabs(d) > static_cast<double>(FLT_MAX)) {
    // Values between FLT_MAX and the rounding boundary still round to FLT_MAX.
    const double boundary = static_cast<double>(FLT_MAX) + std::ldexp(1.0, 103);
    if (std::fabs(d) < boundary) return d > 0 ? FLT_MAX : -FLT_MAX;
    return d > 0 ? INFINITY : -INFINITY;
  }
  return static_cast<float>(d);
}

/// parse_comparison_op (parser_utils.c), including its bug that "!=" means ">".
bool parse_compare(const char* s, Compare* out, const char** rest) {
  static const struct {
    const char* text;
    Compare op;
  } kOps[] = {
      {"<=", Compare::kLessEqual}, {"<", Compare::kLess},   {">=", Compare::kGreaterEqual},
      {">", Compare::kGreater},    {"==", Compare::kEqual}, {"!=", Compare::kGreater},
  };
  for (const auto& op : kOps) {
    if (parse_str(s, op.text, rest)) {
      *out = op.op;
      return true;
    }
  }
  return false;
}

bool parse_uint10(const char* s, unsigned* out, const char** rest) {
  const char* t = skip_ws(s);
  if (!is_digit(*t)) return false;
  char* e = nullptr;
  *out = static_cast<unsigned>(std::strtoul(t, &e, 10));
  *rest = e;
  return true;
}

// ---------------------------------------------------------------------------------------------
// [require]

/// The getint_limits table of process_requirement.
const char* const kLimitNames[] = {
    "GL_MAX_VERTEX_OUTPUT_COMPONENTS",
    "GL_MAX_FRAGMENT_UNIFORM_COMPONENTS",
    "GL_MAX_VERTEX_UNIFORM_COMPONENTS",
    "GL_MAX_VERTEX_ATTRIBS",
    "GL_MAX_VARYING_COMPONENTS",
    "GL_NUM_PROGRAM_BINARY_FORMATS",
    "GL_SUBGROUP_SIZE_KHR",
};

/// parse_version_comparison: [CORE] [COMPAT] [ES] <op> major.minor, then end of line.
bool parse_version(const char* s, bool glsl, Requirement* r) {
  const char* p = s;
  r->core = parse_str(p, "CORE", &p);
  r->compat = parse_str(p, "COMPAT", &p);
  r->es = parse_str(p, "ES", &p);
  if (!parse_compare(p, &r->op, &p)) {
    r->message = std::string("invalid comparison operation at: ") + skip_ws(p);
    return false;
  }
  unsigned major = 0, minor = 0;
  if (!parse_uint10(p, &major, &p) || !parse_str(p, ".", &p) || !parse_uint10(p, &minor, &p)) {
    r->message = std::string("invalid version string: ") + skip_ws(p);
    return false;
  }
  if (*skip_ws(p) != '\0') {
    r->message = "unexpected characters following version comparison";
    return false;
  }
  r->version = static_cast<int>(glsl ? major * 100 + minor : major * 10 + minor);
  return true;
}

/// One [require] line -> Requirement (nullopt for lines shader_runner ignores). Follows
/// process_requirement's order, plus SIZE/depthbuffer from parse_required_config.
std::optional<Requirement> parse_requirement(const std::string& line, int line_no) {
  Requirement r;
  r.line = line_no;
  r.text = line;
  const char* s = line.c_str();
  const char* p = nullptr;
  auto malformed = [&](std::string msg) {
    r.kind = Requirement::Kind::kMalformed;
    r.message = std::move(msg);
    return r;
  };
  if (parse_str(s, "INT ", &p)) {
    r.kind = Requirement::Kind::kIntQuery;
    if (!parse_word(p, &r.name, &p) || r.name.rfind("GL_", 0) != 0)
      return malformed("invalid comparison enum at: " + std::string(skip_ws(p)));
    if (!parse_compare(p, &r.op, &p))
      return malformed("invalid comparison operation at: " + std::string(skip_ws(p)));
    int32_t v = 0;
    if (parse_ints(p, &v, 1, &p) != 1)
      return malformed("invalid comparison value at: " + std::string(skip_ws(p)));
    r.value = v;
    return r;
  }
  for (const char* name : kLimitNames) {
    if (!parse_str(s, name, &p)) continue;
    r.kind = Requirement::Kind::kLimit;
    r.name = name;
    if (!parse_compare(p, &r.op, &p))
      return malformed("invalid comparison operation at: " + std::string(skip_ws(p)));
    r.value = std::atoi(p);
    return r;
  }
  if (parse_str(s, "GL_")) {
    r.kind = Requirement::Kind::kExtension;
    parse_word(s, &r.name);
    return r;
  }
  if (parse_str(s, "!", &p) && parse_str(p, "GL_")) {
    r.kind = Requirement::Kind::kExtension;
    r.negated = true;
    parse_word(p, &r.name);
    return r;
  }
  if (parse_str(s, "GLSL", &p)) {
    r.kind = Requirement::Kind::kGlslVersion;
    if (!parse_version(p, true, &r)) return malformed(r.message);
    return r;
  }
  if (parse_str(s, "GL", &p)) {
    r.kind = Requirement::Kind::kGlVersion;
    if (!parse_version(p, false, &r)) return malformed(r.message);
    return r;
  }
  if (parse_str(s, "rlimit", &p)) {
    uint32_t v = 0;
    if (parse_uints(p, &v, 1) != 1) return malformed("invalid rlimit argument");
    r.kind = Requirement::Kind::kRlimit;
    r.value = v;
    return r;
  }
  if (parse_str(s, "SSO", &p) && parse_str(p, "ENABLED")) {
    r.kind = Requirement::Kind::kSso;
    return r;
  }
  if (parse_str(s, "SEPARABLE PROGRAM", &p) && parse_str(p, "ENABLED")) {
    r.kind = Requirement::Kind::kSeparableProgram;
    return r;
  }
  if (parse_str(s, "SPIRV", &p)) {
    if (parse_str(p, "ONLY")) {
      r.name = "ONLY";
    } else if (parse_str(p, "YES")) {
      r.name = "YES";
    } else {
      return malformed("unknown SPIRV line in [require]");
    }
    r.kind = Requirement::Kind::kSpirv;
    return r;
  }
  if (parse_str(s, "ignore_missing_uniforms")) {
    r.kind = Requirement::Kind::kIgnoreMissingUniforms;
    return r;
  }
  // parse_required_config (the pass before the context exists) also reads these two.
  if (parse_str(s, "SIZE", &p)) {
    uint32_t wh[2] = {0, 0};
    if (parse_uints(p, wh, 2) != 2 || wh[0] == 0 || wh[1] == 0 || wh[0] > 16384 || wh[1] > 16384)
      return malformed("SIZE needs two positive integers");
    r.kind = Requirement::Kind::kSize;
    r.width = static_cast<int>(wh[0]);
    r.height = static_cast<int>(wh[1]);
    return r;
  }
  if (parse_str(s, "depthbuffer")) {
    r.kind = Requirement::Kind::kDepthBuffer;
    return r;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// [vertex data]

struct GlTypeInfo {
  const char* name;
  bool integer;
  bool is_signed;
  int bits;
};
const GlTypeInfo kGlTypes[] = {
    {"byte", true, true, 8},     {"ubyte", true, false, 8},  {"short", true, true, 16},
    {"ushort", true, false, 16}, {"int", true, true, 32},    {"uint", true, false, 32},
    {"half", false, true, 16},   {"float", false, true, 32}, {"double", false, true, 64},
};

/// GLSL attribute type -> components per vertex; sets *integer, *unsupported.
bool decode_glsl_type(const std::string& t, int* components, bool* integer,
                      std::string* unsupported) {
  auto vec_size = [&](size_t at) {
    return t.size() == at + 1 && t[at] >= '2' && t[at] <= '4' ? t[at] - '0' : 0;
  };
  *integer = false;
  if (t == "float") return *components = 1, true;
  if (t == "int" || t == "uint") return *components = 1, *integer = true, true;
  if (t.rfind("vec", 0) == 0 && vec_size(3)) return *components = vec_size(3), true;
  if ((t.rfind("ivec", 0) == 0 || t.rfind("uvec", 0) == 0) && vec_size(4))
    return *components = vec_size(4), *integer = true, true;
  if (t == "double" || t.rfind("dvec", 0) == 0 || t.rfind("dmat", 0) == 0 ||
      t.rfind("mat", 0) == 0) {
    *components = 0;
    *unsupported = "vertex data of GLSL type " + t;
    return true;
  }
  return false;
}

/// piglit-vbo.cpp: header line of column descriptions, then one row per vertex.
void parse_vertex_data(const std::vector<std::pair<int, std::string>>& lines, int header_line,
                       VertexData* vd, std::vector<ParseError>* errors) {
  vd->line = header_line;
  if (lines.empty()) {
    errors->push_back({header_line, "[vertex data] has no column header line"});
    return;
  }
  auto strip_comment = [](const std::string& l) { return l.substr(0, l.find('#')); };
  auto blank = [](const std::string& l) {
    for (char c : l)
      if (!is_space(c)) return false;
    return true;
  };
  // shader_runner mis-splits the section when its first line is not the header (A.3), so a
  // leading blank or comment line is an error here rather than something to skip.
  const std::string header = strip_comment(lines[0].second);
  if (blank(header)) {
    errors->push_back({lines[0].first, "[vertex data] must start with the column header line"});
    return;
  }
  std::istringstream hs(header);
  std::string col;
  while (hs >> col) {
    VertexColumn c;
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t i = 0; i <= col.size(); ++i) {
      if (i == col.size() || col[i] == '/') {
        parts.push_back(col.substr(start, i - start));
        start = i + 1;
      }
    }
    if (parts.size() < 3 || parts.size() > 4) {
      errors->push_back(
          {lines[0].first, "column headers must be name/type/glsltype[/column], got: " + col});
      return;
    }
    c.name = parts[0];
    if (!c.name.empty() && c.name.back() == ']') {
      const size_t open = c.name.find('[');
      if (open == std::string::npos) {
        errors->push_back({lines[0].first, "bad attribute array index in: " + col});
        return;
      }
      c.array_index = std::atoi(c.name.c_str() + open + 1);
      c.name.resize(open);
      if (vd->unsupported.empty()) vd->unsupported = "vertex data for an attribute array";
    }
    if (c.name.empty()) {
      errors->push_back({lines[0].first, "empty attribute name in: " + col});
      return;
    }
    if (is_digit(c.name[0]) && vd->unsupported.empty())
      vd->unsupported = "vertex data bound by explicit location (" + c.name + ")";
    c.gl_type = parts[1];
    const GlTypeInfo* gt = nullptr;
    for (const auto& g : kGlTypes)
      if (c.gl_type == g.name) gt = &g;
    if (!gt) {
      errors->push_back({lines[0].first, "unknown vertex data type: " + c.gl_type});
      return;
    }
    if ((c.gl_type == "half" || c.gl_type == "double") && vd->unsupported.empty())
      vd->unsupported = "vertex data of GL type " + c.gl_type;
    c.glsl_type = parts[2];
    bool all_digits = !c.glsl_type.empty();
    for (char ch : c.glsl_type) all_digits = all_digits && is_digit(ch);
    if (all_digits) {
      // Legacy name/type/count: the GLSL type follows the GL type.
      c.components = std::atoi(c.glsl_type.c_str());
      c.integer = gt->integer;
      if (c.components < 1 || c.components > 4) {
        errors->push_back({lines[0].first, "count must be between 1 and 4, got: " + col});
        return;
      }
    } else {
      std::string unsupported;
      if (!decode_glsl_type(c.glsl_type, &c.components, &c.integer, &unsupported)) {
        errors->push_back({lines[0].first, "unknown GLSL type in column: " + col});
        return;
      }
      if (!unsupported.empty() && vd->unsupported.empty()) vd->unsupported = unsupported;
    }
    if (parts.size() == 4) {
      c.matrix_column = std::atoi(parts[3].c_str());
      if (vd->unsupported.empty()) vd->unsupported = "vertex data matrix columns";
    }
    if (c.components == 0) c.components = 1;  // unsupported type; keep the row parse sane
    c.data.clear();
    vd->columns.push_back(std::move(c));
  }
  for (size_t li = 1; li < lines.size(); ++li) {
    const std::string row = strip_comment(lines[li].second);
    if (blank(row)) continue;
    const char* p = row.c_str();
    for (auto& c : vd->columns) {
      const GlTypeInfo* gt = nullptr;
      for (const auto& g : kGlTypes)
        if (c.gl_type == g.name) gt = &g;
      for (int k = 0; k < c.components; ++k) {
        const char* start = p;
        const char* first = start;  // where a number would begin (strtof_hex skips blanks)
        while (*first == ' ' || *first == '\t') ++first;
        float v = 0;
        if (gt->integer) {
          char* e = nullptr;
          errno = 0;
          if (gt->is_signed) {
            const long long x = std::strtoll(start, &e, 0);
            // The GL type's C cast: wrap to its width, as the VBO's typed store does.
            const uint64_t mask = gt->bits == 32 ? 0xffffffffull : (1ull << gt->bits) - 1;
            uint64_t u = static_cast<uint64_t>(x) & mask;
            int64_t sv = static_cast<int64_t>(u);
            if (u >> (gt->bits - 1)) sv -= static_cast<int64_t>(mask) + 1;
            v = static_cast<float>(sv);
          } else {
            const unsigned long long x = std::strtoull(start, &e, 0);
            const uint64_t mask = gt->bits == 32 ? 0xffffffffull : (1ull << gt->bits) - 1;
            v = static_cast<float>(x & mask);
          }
          p = e;
        } else {
          v = strtof_hex(start, &p);
        }
        if (p == start || p == first) {
          errors->push_back(
              {lines[li].first, "[vertex data] row has too few values for column " + c.name});
          return;
        }
        c.data.push_back(v);
      }
    }
    ++vd->rows;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

bool parse_str(const char* s, const char* lit, const char** rest) {
  const char* t = skip_ws(s);
  const size_t n = std::strlen(lit);
  const bool ok = std::strncmp(t, lit, n) == 0;
  if (rest) *rest = ok ? t + n : s;
  return ok;
}

bool parse_word(const char* s, std::string* out, const char** rest) {
  const char* t = skip_ws(s);
  const char* e = t;
  while (*e && !is_space(*e)) ++e;
  if (rest) *rest = e;
  if (e == t) return false;
  out->assign(t, e);
  return true;
}

float strtof_hex(const char* s, const char** end) {
  while (*s == ' ' || *s == '\t') ++s;
  char* e = nullptr;
  if (s[0] == '0' && s[1] == 'x') {
    const uint32_t bits = static_cast<uint32_t>(std::strtoul(s, &e, 16));
    float f;
    std::memcpy(&f, &bits, sizeof f);
    *end = e;
    return f;
  }
  const double d = std::strtod(s, &e);
  *end = e;
  return narrow_to_float(d);
}

int parse_floats(const char* s, float* out, int n, const char** rest) {
  // The same loop as parse_utils.c. Note strtof_hex's end points past skipped blanks even when
  // nothing parsed, so trailing blanks followed by text count as one extra 0 (as upstream).
  const char* end = s;
  int j = 0;
  for (; j < n; ++j) {
    const char* start = end;
    out[j] = strtof_hex(start, &end);
    if (end == start) break;
  }
  if (rest) *rest = end;
  return j;
}

int parse_ints(const char* s, int32_t* out, int n, const char** rest) {
  const char* end = s;
  int j = 0;
  for (; j < n; ++j) {
    const char* start = end;
    char* e = nullptr;
    const long long v = std::strtoll(start, &e, 0);
    end = e;
    if (end == start) break;
    out[j] = static_cast<int32_t>(static_cast<uint32_t>(v));  // narrowed to int, as upstream
  }
  if (rest) *rest = end;
  return j;
}

int parse_uints(const char* s, uint32_t* out, int n, const char** rest) {
  const char* end = s;
  int j = 0;
  for (; j < n; ++j) {
    const char* start = end;
    char* e = nullptr;
    const unsigned long v = std::strtoul(start, &e, 0);
    end = e;
    if (end == start) break;
    out[j] = static_cast<uint32_t>(v);
  }
  if (rest) *rest = end;
  return j;
}

int scan(std::string_view sv, std::string_view fmt, std::vector<double>* nums,
         std::vector<std::string>* words) {
  const std::string buf(sv);
  const char* p = buf.c_str();
  int count = 0;
  for (size_t i = 0; i < fmt.size(); ++i) {
    const char fc = fmt[i];
    if (is_space(fc)) {
      while (is_space(*p)) ++p;
      continue;
    }
    if (fc != '%') {
      if (*p != fc) return count;
      ++p;
      continue;
    }
    size_t width = 0;
    while (i + 1 < fmt.size() && is_digit(fmt[i + 1])) width = width * 10 + (fmt[++i] - '0');
    if (i + 1 < fmt.size() && fmt[i + 1] == 'l') ++i;  // %lf
    if (i + 1 >= fmt.size()) return count;
    const char conv = fmt[++i];
    while (is_space(*p)) ++p;
    char* e = nullptr;
    switch (conv) {
      case 'f': {
        const float v = std::strtof(p, &e);
        if (e == p) return count;
        if (nums) nums->push_back(v);
        break;
      }
      case 'd': {
        const long v = std::strtol(p, &e, 10);
        if (e == p) return count;
        if (nums) nums->push_back(static_cast<int32_t>(static_cast<uint32_t>(v)));
        break;
      }
      case 'u':
      case 'x': {
        const unsigned long v = std::strtoul(p, &e, conv == 'u' ? 10 : 16);
        if (e == p) return count;
        if (nums) nums->push_back(static_cast<uint32_t>(v));
        break;
      }
      case 's': {
        const char* q = p;
        while (*q && !is_space(*q) && (width == 0 || size_t(q - p) < width)) ++q;
        if (q == p) return count;
        if (words) words->emplace_back(p, q);
        e = const_cast<char*>(q);
        break;
      }
      default:
        return count;
    }
    p = e;
    ++count;
  }
  return count;
}

const char* compare_name(Compare c) {
  switch (c) {
    case Compare::kEqual:
      return "==";
    case Compare::kNotEqual:
      return "!=";
    case Compare::kLess:
      return "<";
    case Compare::kLessEqual:
      return "<=";
    case Compare::kGreater:
      return ">";
    case Compare::kGreaterEqual:
      return ">=";
  }
  return "?";
}

bool compare_values(double ref, double value, Compare c) {
  switch (c) {
    case Compare::kEqual:
      return value == ref;
    case Compare::kNotEqual:
      return value != ref;
    case Compare::kLess:
      return value < ref;
    case Compare::kLessEqual:
      return value <= ref;
    case Compare::kGreater:
      return value > ref;
    case Compare::kGreaterEqual:
      return value >= ref;
  }
  return false;
}

const char kPassthroughVertexShader[] =
    "#if __VERSION__ >= 130\n"
    "in vec4 piglit_vertex;\n"
    "#else\n"
    "attribute vec4 piglit_vertex;\n"
    "#endif\n"
    "void main() { gl_Position = piglit_vertex; }\n";

std::string inject_version(const std::string& text, int glsl_version, bool es) {
  if (text.find("#version ") != std::string::npos) return text;
  std::string v = "#version " + std::to_string(glsl_version);
  if (es && glsl_version != 100) v += " es";
  return v + "\n" + text;
}

std::string ShaderTest::error_string(size_t i) const {
  return path + ":" + std::to_string(errors[i].line) + ": " + errors[i].message;
}

const Requirement* ShaderTest::glsl_requirement() const {
  const Requirement* r = nullptr;
  for (const auto& q : requirements)
    if (q.kind == Requirement::Kind::kGlslVersion) r = &q;
  return r;
}

ShaderTest parse_shader_test(std::string_view text, const std::string& path) {
  ShaderTest t;
  t.path = path;

  enum class State {
    kNone,
    kRequire,
    kShader,
    kPassthrough,
    kIgnored,
    kUnsupportedText,
    kVertexData,
  };
  static const struct {
    const char* header;
    State state;
    ShaderStage stage;
  } kHeaders[] = {
      {"[require]", State::kRequire, ShaderStage::kVertex},
      {"[vertex shader]", State::kShader, ShaderStage::kVertex},
      {"[vertex shader passthrough]", State::kPassthrough, ShaderStage::kVertex},
      {"[fragment shader]", State::kShader, ShaderStage::kFragment},
      {"[vertex data]", State::kVertexData, ShaderStage::kVertex},
      // GLSL mode ignores SPIR-V text and specializations (leave_state breaks for them).
      {"[vertex shader spirv]", State::kIgnored, ShaderStage::kVertex},
      {"[vertex shader specializations]", State::kIgnored, ShaderStage::kVertex},
      {"[tessellation control shader spirv]", State::kIgnored, ShaderStage::kVertex},
      {"[tessellation control shader specializations]", State::kIgnored, ShaderStage::kVertex},
      {"[tessellation evaluation shader spirv]", State::kIgnored, ShaderStage::kVertex},
      {"[tessellation evaluation shader specializations]", State::kIgnored, ShaderStage::kVertex},
      {"[geometry shader spirv]", State::kIgnored, ShaderStage::kVertex},
      {"[geometry shader specializations]", State::kIgnored, ShaderStage::kVertex},
      {"[fragment shader spirv]", State::kIgnored, ShaderStage::kVertex},
      {"[fragment shader specializations]", State::kIgnored, ShaderStage::kVertex},
      {"[compute shader spirv]", State::kIgnored, ShaderStage::kVertex},
      {"[compute shader specializations]", State::kIgnored, ShaderStage::kVertex},
      {"[vertex program]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[tessellation control shader]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[tessellation evaluation shader]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[geometry shader]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[geometry layout]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[fragment program]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[compute shader]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[elements]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[shader include]", State::kUnsupportedText, ShaderStage::kVertex},
      {"[shader include paths]", State::kUnsupportedText, ShaderStage::kVertex},
  };

  State state = State::kNone;
  ShaderStage stage = ShaderStage::kFragment;
  size_t section_begin = 0;  // byte offset of the first line after the header
  int section_line = 0;      // header line number
  std::vector<std::pair<int, std::string>> vd_lines;
  bool vd_seen = false;

  auto leave = [&](size_t end_offset) {
    if (state == State::kShader || state == State::kPassthrough) {
      ShaderSection s;
      s.stage = stage;
      s.passthrough = state == State::kPassthrough;
      s.text = s.passthrough ? std::string(kPassthroughVertexShader)
                             : std::string(text.substr(section_begin, end_offset - section_begin));
      s.line = section_line;
      t.shaders.push_back(std::move(s));
    } else if (state == State::kVertexData) {
      VertexData vd;
      parse_vertex_data(vd_lines, section_line, &vd, &t.errors);
      t.vertex_data = std::move(vd);
      vd_lines.clear();
    }
  };

  // parse_required_config runs before anything else and FAILs without a [require] section.
  auto finish = [&] {
    if (!t.has_require) t.errors.insert(t.errors.begin(), {0, "[require] section missing"});
  };

  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    const size_t next = eol == std::string_view::npos ? text.size() : eol + 1;
    if (eol == std::string_view::npos) eol = text.size();
    ++line_no;
    std::string line(text.substr(pos, eol - pos));
    if (!line.empty() && line.back() == '\r') line.pop_back();

    if (!line.empty() && line[0] == '[') {
      leave(pos);
      section_begin = next;
      section_line = line_no;
      if (parse_str(line.c_str(), "[test]")) {
        t.has_test = true;
        t.test_line = line_no;
        // Everything after [test] is the command script (process_test_script returns here).
        size_t cpos = next;
        int cline = line_no;
        while (cpos < text.size()) {
          size_t ceol = text.find('\n', cpos);
          const size_t cnext = ceol == std::string_view::npos ? text.size() : ceol + 1;
          if (ceol == std::string_view::npos) ceol = text.size();
          ++cline;
          std::string cl(text.substr(cpos, ceol - cpos));
          if (!cl.empty() && cl.back() == '\r') cl.pop_back();
          const char* s = skip_ws(cl.c_str());
          if (*s != '\0' && *s != '#') t.commands.push_back(parse_command(s, cline));
          cpos = cnext;
        }
        finish();
        return t;
      }
      bool known = false;
      for (const auto& h : kHeaders) {
        if (!parse_str(line.c_str(), h.header)) continue;
        known = true;
        state = h.state;
        stage = h.stage;
        if (state == State::kRequire) t.has_require = true;
        if (state == State::kUnsupportedText) t.unsupported_sections.push_back({h.header, line_no});
        if (state == State::kVertexData) {
          if (vd_seen) t.vertex_data.reset();
          vd_seen = true;
        }
        break;
      }
      if (!known) {
        t.errors.push_back(
            {line_no, "unknown section in test script (perhaps missing closing ']'?): " + line});
        finish();
        return t;  // shader_runner stops with FAIL here
      }
    } else if (state == State::kRequire) {
      if (auto r = parse_requirement(line, line_no)) t.requirements.push_back(std::move(*r));
    } else if (state == State::kVertexData) {
      vd_lines.emplace_back(line_no, line);
    }
    pos = next;
  }
  leave(text.size());
  finish();
  return t;
}

ShaderTest load_shader_test(const std::string& path) {
  std::string text, why;
  if (!read_text_file(path, &text, &why)) {  // bounded (base/text_file.h)
    ShaderTest t;
    t.path = path;
    t.errors.push_back({0, "could not read file: " + why});
    return t;
  }
  return parse_shader_test(text, path);
}

}  // namespace fragcheck::conformance::piglit
