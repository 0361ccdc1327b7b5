// dEQP shader-library parser. The tokenizer and grammar follow gluShaderLibrary.cpp
// (ShaderParser) closely, because the exact decoding of shader text decides what the compiler
// sees; where dEQP only asserts (debug builds) we report a parse error instead.
#include "conformance/deqp/parser.h"

#include "base/text_file.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace fragcheck::conformance::deqp {

namespace {

// gluShaderLibrary.cpp's character classes.
bool is_whitespace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool is_eol(char c) { return c == '\r' || c == '\n'; }
bool is_numeric(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_case_name_char(char c) {
  return is_alpha(c) || is_numeric(c) || c == '_' || c == '-' || c == '.';
}

// Words the dEQP tokenizer turns into keyword tokens. A keyword is never an "identifier", so
// e.g. a value cannot be named `in` and `version 300 in` is an error, exactly as upstream.
constexpr const char* kKeywords[] = {"true",
                                     "false",
                                     "desc",
                                     "expect",
                                     "group",
                                     "case",
                                     "end",
                                     "output_color",
                                     "format",
                                     "values",
                                     "both",
                                     "vertex",
                                     "fragment",
                                     "uniform",
                                     "input",
                                     "output",
                                     "float",
                                     "vec2",
                                     "vec3",
                                     "vec4",
                                     "mat2",
                                     "mat2x3",
                                     "mat2x4",
                                     "mat3x2",
                                     "mat3",
                                     "mat3x4",
                                     "mat4x2",
                                     "mat4x3",
                                     "mat4",
                                     "int",
                                     "ivec2",
                                     "ivec3",
                                     "ivec4",
                                     "uint",
                                     "uvec2",
                                     "uvec3",
                                     "uvec4",
                                     "bool",
                                     "bvec2",
                                     "bvec3",
                                     "bvec4",
                                     "version",
                                     "tessellation_control",
                                     "tessellation_evaluation",
                                     "geometry",
                                     "require",
                                     "in",
                                     "import",
                                     "pipeline_program",
                                     "active_stages"};

enum class Tok : uint8_t {
  kInvalid,
  kEof,
  kString,
  kShaderSource,
  kInt,
  kFloat,
  kIdentifier,
  kKeyword,
  kSymbol
};

struct Token {
  Tok kind = Tok::kInvalid;
  std::string text;  // raw text (with quotes for strings and sources)
  int line = 1;
  std::string lex_error;  // kInvalid: why
};

// Internal only: unwinds the recursive-descent parser to parse_text, which turns it into a
// ParseError. Never escapes the public functions.
struct Failure {
  ParseError error;
};

class Lexer {
 public:
  explicit Lexer(const std::string& text) : s_(text) {}

  // Tokenizes from the current position, skipping whitespace and `#` comments.
  Token next() {
    for (;;) {
      while (pos_ < s_.size() && is_whitespace(s_[pos_])) step();
      if (pos_ < s_.size() && s_[pos_] == '#') {
        while (pos_ < s_.size() && !is_eol(s_[pos_])) step();
      } else {
        break;
      }
    }
    Token t;
    t.line = line_;
    if (pos_ >= s_.size() || s_[pos_] == '\0') {
      // dEQP reads the file as a C string: an embedded NUL ends it.
      t.kind = Tok::kEof;
      t.text = "<EOF>";
      return t;
    }
    const char c = s_[pos_];
    size_t end = pos_;
    if (is_alpha(c)) {
      end = pos_ + 1;
      while (end < s_.size() && is_case_name_char(s_[end])) ++end;
      t.text = s_.substr(pos_, end - pos_);
      t.kind = Tok::kIdentifier;
      for (const char* k : kKeywords)
        if (t.text == k) t.kind = Tok::kKeyword;
    } else if (is_numeric(c)) {
      end = pos_;
      while (end < s_.size() && is_numeric(s_[end])) ++end;
      t.kind = Tok::kInt;
      // As upstream, a float literal needs a '.', and an exponent is only seen after it.
      if (end < s_.size() && s_[end] == '.') {
        ++end;
        while (end < s_.size() && is_numeric(s_[end])) ++end;
        if (end < s_.size() && (s_[end] == 'e' || s_[end] == 'E')) {
          ++end;
          if (end < s_.size() && (s_[end] == '+' || s_[end] == '-')) ++end;
          if (end >= s_.size() || !is_numeric(s_[end])) {
            t.kind = Tok::kInvalid;
            t.lex_error = "malformed exponent in number '" + s_.substr(pos_, end - pos_) + "'";
            t.text = s_.substr(pos_, end - pos_);
            return t;
          }
          while (end < s_.size() && is_numeric(s_[end])) ++end;
        }
        t.kind = Tok::kFloat;
      }
      t.text = s_.substr(pos_, end - pos_);
    } else if (c == '"' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '"') {
      end = pos_ + 2;
      for (;;) {
        if (end + 1 >= s_.size()) {
          t.kind = Tok::kInvalid;
          t.lex_error = "unterminated shader source (missing closing \"\")";
          t.text = "\"\"";
          return t;
        }
        if (s_[end] == '"' && s_[end + 1] == '"') break;
        end += (s_[end] == '\\') ? 2 : 1;
      }
      end += 2;
      t.kind = Tok::kShaderSource;
      t.text = s_.substr(pos_, end - pos_);
    } else if (c == '"' || c == '\'') {
      end = pos_ + 1;
      for (;;) {
        if (end >= s_.size()) {
          t.kind = Tok::kInvalid;
          t.lex_error = std::string("unterminated string (missing closing ") + c + ")";
          t.text = std::string(1, c);
          return t;
        }
        if (s_[end] == c) break;
        end += (s_[end] == '\\') ? 2 : 1;
      }
      ++end;
      t.kind = Tok::kString;
      t.text = s_.substr(pos_, end - pos_);
    } else if (std::string("=+-,|;()[]{}>").find(c) != std::string::npos) {
      end = pos_ + 1;
      t.kind = Tok::kSymbol;
      t.text = std::string(1, c);
    } else {
      t.kind = Tok::kInvalid;
      t.text = std::string(1, c);
      t.lex_error = "invalid character '" + printable(c) + "'";
      return t;
    }
    while (pos_ < end) step();
    return t;
  }

 private:
  static std::string printable(char c) {
    if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) return std::string(1, c);
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
    return buf;
  }
  void step() {
    if (s_[pos_] == '\n') ++line_;
    ++pos_;
  }

  const std::string& s_;
  size_t pos_ = 0;
  int line_ = 1;
};

// gluShaderLibrary.cpp parseStringLiteral: the token includes its quotes.
std::string decode_string_literal(const std::string& tok) {
  std::string o;
  const char end_char = tok[0];
  size_t p = 1;
  while (p < tok.size() && tok[p] != end_char) {
    if (tok[p] == '\\' && p + 1 < tok.size()) {
      const char e = tok[p + 1];
      o += e == 'n' ? '\n' : e == 't' ? '\t' : e;
      p += 2;
    } else {
      o += tok[p++];
    }
  }
  return o;
}

// dEQP's atoi: strtol to long, truncated to int. Sign is applied by the caller as upstream.
int32_t parse_int_literal(const std::string& s) {
  const long long v = std::strtoll(s.c_str(), nullptr, 10);
  return static_cast<int32_t>(static_cast<uint32_t>(static_cast<unsigned long long>(v)));
}

std::string dir_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return "";
  return path.substr(0, slash);
}

std::string join_path(const std::string& dir, const std::string& name) {
  if (dir.empty() || (!name.empty() && name[0] == '/')) return name;
  return dir + "/" + name;
}

constexpr int kMaxImportDepth = 16;

class Parser {
 public:
  Parser(const std::string& text, std::string file, const FileLoader& loader,
         std::vector<std::string>& import_stack)
      : lexer_(text), file_(std::move(file)), loader_(loader), import_stack_(import_stack) {}

  std::vector<Node> parse() {
    advance();
    std::vector<Node> nodes;
    for (;;) {
      if (is_kw("case")) {
        parse_case(nodes);
      } else if (is_kw("group")) {
        parse_group(nodes);
      } else if (is_kw("import")) {
        parse_import(nodes);
      } else if (tok_.kind == Tok::kEof) {
        break;
      } else {
        error("invalid token encountered at main level: '" + tok_.text + "'");
      }
    }
    return nodes;
  }

 private:
  [[noreturn]] void error(const std::string& message) { error_at(tok_.line, message); }
  [[noreturn]] void error_at(int line, const std::string& message) {
    throw Failure{ParseError{file_, line, message}};
  }

  void advance() {
    tok_ = lexer_.next();
    if (tok_.kind == Tok::kInvalid) error(tok_.lex_error);
  }

  bool is_kw(const char* k) const { return tok_.kind == Tok::kKeyword && tok_.text == k; }
  bool is_sym(char c) const {
    return tok_.kind == Tok::kSymbol && tok_.text.size() == 1 && tok_.text[0] == c;
  }

  static const char* kind_name(Tok k) {
    switch (k) {
      case Tok::kString:
        return "<string>";
      case Tok::kShaderSource:
        return "source";
      case Tok::kInt:
        return "<int>";
      case Tok::kFloat:
        return "<float>";
      case Tok::kIdentifier:
        return "<identifier>";
      case Tok::kEof:
        return "<eof>";
      default:
        return "<unknown>";
    }
  }

  void expect_kind(Tok k) {
    if (tok_.kind != k)
      error("unexpected token '" + tok_.text + "', expecting '" + kind_name(k) + "'");
  }
  void expect_sym(char c) {
    if (!is_sym(c)) error("unexpected token '" + tok_.text + "', expecting '" + c + "'");
  }
  void expect_kw(const char* k) {
    if (!is_kw(k)) error("unexpected token '" + tok_.text + "', expecting '" + k + "'");
  }

  // Shader-source token body without its `""` delimiters.
  std::string take_shader_source() {
    expect_kind(Tok::kShaderSource);
    std::string body = tok_.text.substr(2, tok_.text.size() - 4);
    advance();
    return decode_shader_source(body);
  }

  std::optional<DataType> type_token() const {
    if (tok_.kind != Tok::kKeyword) return std::nullopt;
    return data_type_from_name(tok_.text);
  }

  void parse_value_element(DataType type, Value& value) {
    const int n = scalar_count(type);
    const ScalarKind sk = scalar_kind(type);
    if (n > 1) {
      // Upstream only asserts the constructor name; a mismatch is almost surely a typo.
      if (type_token() != type)
        error("unexpected token '" + tok_.text + "', expecting '" + data_type_name(type) + "'");
      advance();
      expect_sym('(');
      advance();
    }
    for (int i = 0; i < n; ++i) {
      if (sk == ScalarKind::kFloat) {
        double sign = 1.0;
        if (is_sym('-')) {
          sign = -1.0;
          advance();
        }
        expect_kind(Tok::kFloat);
        // Upstream: (float)atof(str), then the sign multiply (exact in binary32).
        const float f = static_cast<float>(std::atof(tok_.text.c_str()));
        value.elements.push_back(static_cast<double>(static_cast<float>(sign * f)));
        advance();
      } else if (sk == ScalarKind::kInt || sk == ScalarKind::kUint) {
        bool negative = false;
        if (is_sym('-')) {
          negative = true;
          advance();
        }
        expect_kind(Tok::kInt);
        uint32_t bits = static_cast<uint32_t>(parse_int_literal(tok_.text));
        if (negative) bits = 0u - bits;  // two's-complement multiply by -1, without UB
        value.elements.push_back(sk == ScalarKind::kInt
                                     ? static_cast<double>(static_cast<int32_t>(bits))
                                     : static_cast<double>(bits));
        advance();
      } else {
        if (!is_kw("true") && !is_kw("false"))
          error("unexpected token, expecting bool: " + tok_.text);
        value.elements.push_back(is_kw("true") ? 1.0 : 0.0);
        advance();
      }
      if (i != n - 1) {
        expect_sym(',');
        advance();
      }
    }
    if (n > 1) {
      expect_sym(')');
      advance();
    }
  }

  void parse_value(ValueBlock& block) {
    Value value;
    value.line = tok_.line;
    std::vector<Value>* dst = nullptr;
    if (is_kw("uniform")) {
      dst = &block.uniforms;
      value.storage = Storage::kUniform;
    } else if (is_kw("input")) {
      dst = &block.inputs;
      value.storage = Storage::kInput;
    } else if (is_kw("output")) {
      dst = &block.outputs;
      value.storage = Storage::kOutput;
    } else {
      error("unexpected token encountered when parsing value classifier");
    }
    advance();
    const std::optional<DataType> type = type_token();
    if (!type) error("unexpected token when parsing value data type: " + tok_.text);
    value.type = *type;
    advance();
    if (tok_.kind == Tok::kIdentifier)
      value.name = tok_.text;
    else if (tok_.kind == Tok::kString)
      value.name = decode_string_literal(tok_.text);
    else
      error("unexpected token when parsing value name: " + tok_.text);
    advance();
    expect_sym('=');
    advance();
    if (is_sym('[')) {
      advance();
      for (;;) {
        parse_value_element(value.type, value);
        if (is_sym(']')) break;
        if (is_sym('|')) {
          advance();
          continue;
        }
        error("unexpected token in value element array: " + tok_.text);
      }
      advance();
    } else {
      parse_value_element(value.type, value);
    }
    expect_sym(';');
    advance();
    dst->push_back(std::move(value));
  }

  void parse_value_block(ValueBlock& block) {
    expect_kw("values");
    advance();
    expect_sym('{');
    advance();
    for (;;) {
      if (is_kw("uniform") || is_kw("input") || is_kw("output"))
        parse_value(block);
      else if (is_sym('}'))
        break;
      else
        error("unexpected token when parsing a value block: " + tok_.text);
    }
    advance();
  }

  uint32_t stage_literal_flag() {
    if (is_kw("vertex")) return stage_bit(Stage::kVertex);
    if (is_kw("fragment")) return stage_bit(Stage::kFragment);
    if (is_kw("geometry")) return stage_bit(Stage::kGeometry);
    if (is_kw("tessellation_control")) return stage_bit(Stage::kTessControl);
    if (is_kw("tessellation_evaluation")) return stage_bit(Stage::kTessEval);
    error("invalid shader stage name, got " + tok_.text);
  }

  uint32_t parse_stage_list() {
    expect_sym('{');
    advance();
    uint32_t mask = stage_literal_flag();
    advance();
    for (;;) {
      if (is_sym('}')) break;
      if (!is_sym(',')) error("invalid shader stage set token: " + tok_.text);
      advance();
      const uint32_t flag = stage_literal_flag();
      if (flag & mask) error("stage already set in the shader stage set: " + tok_.text);
      mask |= flag;
      advance();
    }
    advance();
    return mask;
  }

  void parse_requirement(std::vector<RequiredCapability>& caps,
                         std::vector<RequiredExtension>& exts) {
    advance();  // 'require'
    expect_kind(Tok::kIdentifier);
    if (tok_.text == "extension") {
      RequiredExtension ext;
      advance();
      expect_sym('{');
      advance();
      expect_kind(Tok::kString);
      ext.alternatives.push_back(decode_string_literal(tok_.text));
      advance();
      for (;;) {
        if (is_sym('}')) break;
        if (!is_sym('|')) error("invalid extension list token: " + tok_.text);
        advance();
        expect_kind(Tok::kString);
        ext.alternatives.push_back(decode_string_literal(tok_.text));
        advance();
      }
      advance();
      if (is_kw("in")) {
        advance();
        ext.stages = parse_stage_list();
      }
      exts.push_back(std::move(ext));
    } else if (tok_.text == "limit") {
      // Upstream knows only a few enum names and rejects the rest; we keep any name and let
      // the runner's limits table decide (an unknown one is skipped there).
      RequiredCapability cap;
      cap.kind = CapabilityKind::kLimit;
      advance();
      expect_kind(Tok::kString);
      cap.limit_name = decode_string_literal(tok_.text);
      advance();
      expect_sym('>');
      advance();
      expect_kind(Tok::kInt);
      cap.limit_value = parse_int_literal(tok_.text);
      advance();
      caps.push_back(std::move(cap));
    } else if (tok_.text == "full_glsl_es_100_support") {
      advance();
      caps.push_back({CapabilityKind::kFullGlslEs100Support, "", 0});
    } else if (tok_.text == "only_glsl_es_100_support") {
      advance();
      caps.push_back({CapabilityKind::kOnlyGlslEs100Support, "", 0});
    } else if (tok_.text == "exactly_one_draw_buffer") {
      advance();
      caps.push_back({CapabilityKind::kExactlyOneDrawBuffer, "", 0});
    } else {
      error("invalid requirement value: " + tok_.text);
    }
  }

  Expect parse_expect() {
    expect_kind(Tok::kIdentifier);
    static const std::pair<const char*, Expect> kNames[] = {
        {"pass", Expect::kPass},
        {"compile_fail", Expect::kCompileFail},
        {"link_fail", Expect::kLinkFail},
        {"compile_or_link_fail", Expect::kCompileOrLinkFail},
        {"validation_fail", Expect::kValidationFail},
        {"build_successful", Expect::kBuildSuccessful},
    };
    for (const auto& [name, e] : kNames) {
      if (tok_.text == name) {
        advance();
        return e;
      }
    }
    error("invalid expected result value: " + tok_.text);
  }

  GlslVersion parse_version() {
    expect_kind(Tok::kInt);
    const int number = parse_int_literal(tok_.text);
    advance();
    std::string postfix;
    if (tok_.kind == Tok::kIdentifier) {
      postfix = tok_.text;
      advance();
    }
    if (postfix == "es" && (number == 100 || number == 300 || number == 310 || number == 320))
      return {number, true};
    // Upstream accepts any postfix on desktop versions.
    for (int v : {130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460})
      if (number == v) return {number, false};
    error("Unknown GLSL version");
  }

  static bool is_stage_kw(const Token& t) {
    if (t.kind != Tok::kKeyword) return false;
    for (const char* k :
         {"vertex", "fragment", "geometry", "tessellation_control", "tessellation_evaluation"})
      if (t.text == k) return true;
    return false;
  }
  static Stage stage_of(const std::string& k) {
    if (k == "vertex") return Stage::kVertex;
    if (k == "fragment") return Stage::kFragment;
    if (k == "geometry") return Stage::kGeometry;
    if (k == "tessellation_control") return Stage::kTessControl;
    return Stage::kTessEval;
  }

  ProgramSpec parse_pipeline_program() {
    ProgramSpec program;
    advance();  // 'pipeline_program'
    for (;;) {
      if (is_kw("end")) break;
      if (is_kw("active_stages")) {
        advance();
        program.active_stages = parse_stage_list();
      } else if (is_kw("require")) {
        std::vector<RequiredCapability> dummy;
        const size_t before = program.extensions.size();
        parse_requirement(dummy, program.extensions);
        if (program.extensions.size() == before)
          error("only extension requirements are allowed inside pipeline program");
      } else if (is_stage_kw(tok_)) {
        const Stage stage = stage_of(tok_.text);
        advance();
        program.sources[static_cast<int>(stage)].push_back(take_shader_source());
      } else {
        error("invalid pipeline program value: " + tok_.text);
      }
    }
    advance();  // 'end'
    if (program.active_stages == 0) error("program pipeline object must have active stages");
    return program;
  }

  void parse_case(std::vector<Node>& out) {
    const int case_line = tok_.line;
    advance();  // 'case'
    // As upstream, any token is accepted as the name.
    if (tok_.kind == Tok::kEof) error("unexpected end of file, expecting a case name");
    Node node;
    node.kind = Node::Kind::kCase;
    CaseSpec& spec = node.spec;
    spec.name = tok_.text;
    spec.file = file_;
    spec.line = case_line;
    node.name = spec.name;
    node.line = case_line;
    advance();
    bool values_seen = false;
    for (;;) {
      if (is_kw("end")) break;
      if (is_kw("desc")) {
        advance();
        expect_kind(Tok::kString);
        spec.desc = decode_string_literal(tok_.text);
        advance();
      } else if (is_kw("expect")) {
        advance();
        spec.expect = parse_expect();
      } else if (is_kw("output_color")) {
        spec.output_color = true;
        advance();
        spec.output_format = type_token();
        advance();
      } else if (is_kw("values")) {
        if (values_seen) error("multiple value blocks");
        parse_value_block(spec.values);
        values_seen = true;
      } else if (is_kw("both") || is_stage_kw(tok_)) {
        const bool both = is_kw("both");
        const std::string kw = tok_.text;
        advance();
        std::string source = take_shader_source();
        if (both) {
          if (!spec.both_source.empty()) error("multiple 'both' blocks");
          spec.both_source = std::move(source);
        } else {
          spec.program.sources[static_cast<int>(stage_of(kw))].push_back(std::move(source));
        }
      } else if (is_kw("version")) {
        advance();
        spec.version = parse_version();
      } else if (is_kw("require")) {
        parse_requirement(spec.capabilities, spec.extensions);
      } else if (is_kw("pipeline_program")) {
        spec.pipeline.push_back(parse_pipeline_program());
      } else {
        error("unexpected token while parsing shader case: " + tok_.text);
      }
    }
    advance();  // 'end'

    bool any_stage_source = false;
    for (const auto& s : spec.program.sources) any_stage_source |= !s.empty();
    // Whole-case checks point at the `case` line rather than at the token after `end`.
    if (!spec.both_source.empty()) {
      if (any_stage_source || !spec.pipeline.empty())
        error_at(case_line, "'both' cannot be mixed with other shader stages");
    } else if (!spec.pipeline.empty()) {
      if (any_stage_source)
        error_at(case_line, "pipeline programs cannot be mixed with complete programs");
      if (!spec.extensions.empty())
        error_at(case_line, "global extension requirements cannot be mixed with pipeline programs");
    }
    out.push_back(std::move(node));
  }

  void parse_group(std::vector<Node>& out) {
    Node node;
    node.kind = Node::Kind::kGroup;
    node.line = tok_.line;
    advance();  // 'group'
    if (tok_.kind == Tok::kEof) error("unexpected end of file, expecting a group name");
    node.name = tok_.text;  // any token, so that e.g. `group uniform "..."` works
    advance();
    expect_kind(Tok::kString);
    node.desc = decode_string_literal(tok_.text);
    advance();
    for (;;) {
      if (is_kw("end")) break;
      if (is_kw("group"))
        parse_group(node.children);
      else if (is_kw("case"))
        parse_case(node.children);
      else if (is_kw("import"))
        parse_import(node.children);
      else
        error("unexpected token while parsing shader group: " + tok_.text);
    }
    advance();  // 'end'
    out.push_back(std::move(node));
  }

  void parse_import(std::vector<Node>& out) {
    advance();  // 'import'
    expect_kind(Tok::kString);
    const std::string path = join_path(dir_name(file_), decode_string_literal(tok_.text));
    // Report problems at the import line, not inside the imported file.
    if (static_cast<int>(import_stack_.size()) >= kMaxImportDepth)
      error("imports nested deeper than " + std::to_string(kMaxImportDepth) + " (cycle?)");
    for (const auto& p : import_stack_)
      if (p == path) error("import cycle: '" + path + "' imports itself");
    const std::optional<std::string> text = loader_ ? loader_(path) : std::nullopt;
    if (!text) error("cannot read imported file '" + path + "'");
    advance();
    import_stack_.push_back(path);
    Parser sub(*text, path, loader_, import_stack_);
    std::vector<Node> nodes = sub.parse();  // its Failure names the imported file
    import_stack_.pop_back();
    for (auto& n : nodes) out.push_back(std::move(n));
  }

  Lexer lexer_;
  std::string file_;
  const FileLoader& loader_;
  std::vector<std::string>& import_stack_;
  Token tok_;
};

}  // namespace

std::string remove_extra_indentation(const std::string& source) {
  // Indentation of the first line; upstream counts '\r'/'\n' here too (isWhitespace), so a
  // leading blank line adds one to the width removed from later lines.
  int indent = 0;
  for (size_t i = 0; i < source.size() && is_whitespace(source[i]); ++i)
    indent += source[i] == '\t' ? 4 : 1;
  std::string out;
  out.reserve(source.size());
  bool at_line_start = true;
  int omitted = 0;
  for (size_t pos = 0; pos < source.size(); ++pos) {
    const char c = source[pos];
    if (at_line_start && omitted < indent && (c == ' ' || c == '\t')) {
      omitted += c == '\t' ? 4 : 1;
    } else if (is_eol(c)) {
      if (c == '\r' && pos + 1 < source.size() && source[pos + 1] == '\n') {
        ++pos;
        out += '\n';
      } else {
        out += c;
      }
      at_line_start = true;
      omitted = 0;
    } else {
      out += c;
      at_line_start = false;
    }
  }
  return out;
}

std::string decode_shader_source(const std::string& body) {
  size_t p = 0;
  while (p < body.size() && body[p] == ' ') ++p;
  if (p < body.size() && body[p] == '\r') ++p;
  if (p < body.size() && body[p] == '\n') ++p;
  std::string o;
  o.reserve(body.size());
  while (p < body.size()) {
    if (body[p] == '\\' && p + 1 < body.size()) {
      const char e = body[p + 1];
      o += e == 'n' ? '\n' : e == 't' ? '\t' : e;
      p += 2;
    } else {
      o += body[p++];
    }
  }
  return remove_extra_indentation(o);
}

std::optional<std::string> read_text_file(const std::string& path) {
  std::string text;
  if (!fragcheck::read_text_file(path, &text)) return std::nullopt;  // bounded (base/text_file.h)
  return text;
}

ParseResult parse_text(const std::string& text, const std::string& file, const FileLoader& loader) {
  ParseResult result;
  try {
    std::vector<std::string> import_stack{file};
    Parser parser(text, file, loader, import_stack);
    result.nodes = parser.parse();
  } catch (const Failure& f) {
    result.nodes.clear();
    result.error = f.error;
  } catch (const std::exception& e) {
    result.nodes.clear();
    result.error = ParseError{file, 0, std::string("internal error while parsing: ") + e.what()};
  }
  return result;
}

ParseResult parse_file(const std::string& path, const FileLoader& loader) {
  const std::optional<std::string> text = loader ? loader(path) : read_text_file(path);
  if (!text) {
    ParseResult r;
    r.error = ParseError{path, 0, "cannot read file"};
    return r;
  }
  return parse_text(*text, path, loader);
}

}  // namespace fragcheck::conformance::deqp
