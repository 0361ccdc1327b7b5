// Parser for piglit `.shader_test` files (upstream: tests/shaders/shader_runner.c, parser_utils.c,
// util/piglit-vbo.cpp). It splits a file into sections the way shader_runner's
// process_test_script does, and turns each [test] line into a Command by matching the same
// prefixes and sscanf patterns in the same order as piglit_display, so that a line means here
// what it means to shader_runner. Semantics are documented in /work/shared/RUNNER-NOTES.md
// part A (cited as A.n). No dependency on ir/, frontend/ or interp/.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fragcheck::conformance::piglit {

// ---------------------------------------------------------------------------------------------
// Number parsing, exactly as shader_runner does it (A.5).

/// piglit's strtof_hex: skips spaces/tabs; "0x..." is the raw IEEE-754 bit pattern (strtoul
/// base 16 truncated to 32 bits), anything else goes through strtod and is narrowed to float.
/// `*end` receives the first unparsed character (== s when nothing was parsed).
float strtof_hex(const char* s, const char** end);
/// parse_floats / parse_ints (strtoll base 0, so 010 is octal 8, narrowed to int32) /
/// parse_uints (strtoul base 0, so -1 is 4294967295): read up to `n` numbers from the start of
/// `s` and return how many were read. `*rest` (optional) points after the last one read.
int parse_floats(const char* s, float* out, int n, const char** rest = nullptr);
int parse_ints(const char* s, int32_t* out, int n, const char** rest = nullptr);
int parse_uints(const char* s, uint32_t* out, int n, const char** rest = nullptr);

/// parser_utils.c's parse_str: after leading blanks, does `s` start with `lit`? `*rest`
/// (optional) gets the text after it, or `s` unchanged when it does not match.
bool parse_str(const char* s, const char* lit, const char** rest = nullptr);
/// parse_word_copy: the next whitespace-delimited word of `s`; false when there is none.
bool parse_word(const char* s, std::string* out, const char** rest = nullptr);

/// The subset of sscanf that shader_runner's command formats use: a space in `fmt` matches any
/// run of whitespace (including none), %f reads a float (strtof), %d an int (strtol base 10),
/// %u an unsigned (strtoul base 10), %s a whitespace-delimited word; any other character must
/// match literally. Conversions are appended to `nums` / `words` in order. Returns the number of
/// conversions done before the first mismatch, like sscanf.
int scan(std::string_view s, std::string_view fmt, std::vector<double>* nums,
         std::vector<std::string>* words = nullptr);

// ---------------------------------------------------------------------------------------------
// [require]

enum class Compare : uint8_t { kEqual, kNotEqual, kLess, kLessEqual, kGreater, kGreaterEqual };
const char* compare_name(Compare c);
/// shader_runner's compare(ref, value, cmp): true when `value cmp ref` holds.
bool compare_values(double ref, double value, Compare c);

/// One meaningful line of the [require] section (process_requirement, A.2). Lines that match
/// nothing (comments, blank lines, `ARB_foo` without GL_) are dropped, as shader_runner ignores
/// them.
struct Requirement {
  enum class Kind : uint8_t {
    kGlVersion,         // GL [CORE] [COMPAT] [ES] <op> M.m      -> version = M*10+m
    kGlslVersion,       // GLSL [ES] <op> M.mm                  -> version = M*100+mm
    kExtension,         // GL_foo, or !GL_foo (negated)
    kLimit,             // GL_MAX_FRAGMENT_UNIFORM_COMPONENTS <op> N and the other getint_limits
    kIntQuery,          // INT GL_ENUM <op> N
    kSize,              // SIZE w h
    kDepthBuffer,       // depthbuffer
    kSso,               // SSO ENABLED
    kSeparableProgram,  // SEPARABLE PROGRAM ENABLED
    kSpirv,             // SPIRV YES|ONLY
    kIgnoreMissingUniforms,
    kRlimit,     // rlimit N (address-space limit; irrelevant here)
    kMalformed,  // a line shader_runner rejects (FAIL when reached); `message` says why
  };
  Kind kind = Kind::kMalformed;
  int line = 0;
  std::string text;  // the line as written, without the newline
  bool es = false, core = false, compat = false;
  Compare op = Compare::kGreaterEqual;
  int version = 0;
  std::string name;      // extension or enum name (without the leading '!')
  bool negated = false;  // !GL_foo
  int64_t value = 0;     // limit / INT comparison value; rlimit
  int width = 0, height = 0;
  std::string message;  // kMalformed
};

// ---------------------------------------------------------------------------------------------
// Shaders and other sections

enum class ShaderStage : uint8_t { kVertex, kFragment };

/// A [vertex shader], [vertex shader passthrough] or [fragment shader] section. The text runs
/// from the line after the header up to (not including) the next line that starts with '['.
struct ShaderSection {
  ShaderStage stage = ShaderStage::kFragment;
  bool passthrough = false;  // text is kPassthroughVertexShader, the section body is ignored
  std::string text;
  int line = 0;  // line of the header; the text starts at line + 1
};

/// Section kinds shader_runner knows but this runner does not execute (geometry/tessellation/
/// compute shaders, ARB programs, SPIR-V, specializations, [elements], includes, ...).
struct UnsupportedSection {
  std::string header;  // e.g. "[geometry shader]"
  int line = 0;
};

/// The text shader_runner compiles for [vertex shader passthrough] (SR passthrough source).
extern const char kPassthroughVertexShader[];

/// compile_glsl's #version rule: when `text` contains no "#version " substring anywhere
/// (comments included), prepend "#version N\n", with " es" appended for GLSL ES unless
/// N == 100. Otherwise return `text` unchanged.
std::string inject_version(const std::string& text, int glsl_version, bool es);

// ---------------------------------------------------------------------------------------------
// [vertex data] (piglit-vbo.cpp, A.3)

/// One column of the header line, `name[index]/GLTYPE/GLSLTYPE[/matrixcolumn]` or the legacy
/// `name/GLTYPE/count`.
struct VertexColumn {
  std::string name;
  int array_index = -1;     // name[index]; -1 when absent
  std::string gl_type;      // byte ubyte short ushort int uint half float double
  std::string glsl_type;    // float vec3 ivec2 mat4 ... or the legacy count ("2")
  int components = 0;       // numbers per vertex in this column
  bool integer = false;     // integer GLSL type (glVertexAttribIPointer)
  int matrix_column = -1;   // /matrixcolumn suffix; -1 when absent
  std::vector<float> data;  // rows * components, integers converted to float
};

struct VertexData {
  int line = 0;  // header line of the section
  std::vector<VertexColumn> columns;
  size_t rows = 0;
  /// Non-empty when the data uses a feature this runner does not implement (-> skip).
  std::string unsupported;
};

// ---------------------------------------------------------------------------------------------
// [test] commands

/// `uniform TYPE NAME v...` (set_uniform, A.5). TYPE is matched by prefix in shader_runner's
/// order; values are converted the way the matching glUniform* call would receive them.
struct UniformCommand {
  enum class Base : uint8_t { kFloat, kInt, kUint };
  std::string type;  // as written ("vec4", "mat2x3", "int", ...)
  std::string name;  // as written ("x", "arr[2]", "s.f")
  Base base = Base::kFloat;
  int columns = 1;  // matrices: column count; otherwise 1
  int rows = 1;     // vector size / matrix rows; 1 for scalars
  /// columns*rows numbers, column-major for matrices. Floats are binary32 values, ints int32,
  /// uints uint32, all held exactly in a double.
  std::vector<double> values;
  int count() const { return columns * rows; }
};

/// Every probe form (A.7).
struct ProbeCommand {
  enum class Region : uint8_t { kPixel, kRect, kAll };
  Region region = Region::kPixel;
  bool relative = false;  // coordinates are fractions of the read framebuffer size
  bool rgba = true;       // false: rgb (3 channels compared)
  bool warn = false;      // `probe warn all rgba`: WARN instead of FAIL
  /// kPixel: x, y (floats, truncated when used). kRect: x, y, w, h (integers, or fractions
  /// when relative). kAll: unused.
  std::array<float, 4> coords{};
  std::array<float, 4> expected{};
  int channels() const { return rgba ? 4 : 3; }
};

struct Command {
  enum class Kind : uint8_t {
    kClearColor,  // f[0..3]
    kClearDepth,  // f[0]
    kClear,
    kDrawRect,             // rect_mode, f[0..3] (+ f[4..7] texcoords for kTex)
    kDrawArrays,           // word = mode ("GL_TRIANGLE_FAN"), ints[0] = first, ints[1] = count
    kOrtho,                // has_args: f[0..3] = l r b t; otherwise ortho(0, W, 0, H)
    kUniform,              // uniform
    kTextureRgbw,          // ints: unit, w, h; word = internal format ("" = GL_RGBA)
    kTextureCheckerboard,  // ints: unit, level, w, h; color1, color2
    kTexParameter,         // word = target, word2 = param, word3 = value (first word only)
    kProbe,                // probe
    kTolerance,            // f[0..float_count-1]
    kLinkError,
    kLinkSuccess,
    kEnable,  // word = capability
    kDisable,
    kDepthFunc,    // word = function
    kNoop,         // a command with no effect here (`shade model smooth`, the default)
    kUnsupported,  // a shader_runner command this runner does not implement -> SKIP
    kUnknown,      // not a shader_runner command -> FAIL, as shader_runner does
    kMalformed,    // a command shader_runner would reject -> FAIL
  };
  enum class RectMode : uint8_t { kNdc, kOrtho, kTex };

  Kind kind = Kind::kUnknown;
  int line = 0;
  std::string text;     // the line, leading whitespace stripped
  std::string message;  // kUnsupported / kUnknown / kMalformed: why
  /// A quirk worth reporting on an otherwise valid command, e.g. fewer numbers than needed:
  /// shader_runner then uses uninitialised stack values; here they are 0.
  std::string note;
  RectMode rect_mode = RectMode::kNdc;
  bool has_args = false;
  std::array<float, 8> f{};
  int float_count = 0;
  std::array<int32_t, 4> ints{};
  std::string word, word2, word3;
  std::array<float, 4> color1{}, color2{};
  UniformCommand uniform;
  ProbeCommand probe;
};

const char* command_kind_name(Command::Kind k);

/// Parse one [test] line (leading whitespace already stripped or not). Empty and '#' lines
/// must be filtered by the caller. Never throws.
Command parse_command(std::string_view line, int line_no);

// ---------------------------------------------------------------------------------------------
// The whole file

struct ParseError {
  int line = 0;
  std::string message;
};

struct ShaderTest {
  std::string path;
  /// Structural errors that make shader_runner FAIL (unknown section, missing [require],
  /// a [vertex data] parse error, ...). Command-level problems are Command kinds instead,
  /// because shader_runner reaches them in script order.
  std::vector<ParseError> errors;
  bool has_require = false;
  std::vector<Requirement> requirements;
  std::vector<ShaderSection> shaders;
  std::vector<UnsupportedSection> unsupported_sections;
  std::optional<VertexData> vertex_data;
  bool has_test = false;
  int test_line = 0;
  std::vector<Command> commands;

  /// "path:line: message" for errors[i].
  std::string error_string(size_t i) const;
  /// The GLSL requirement (`GLSL [ES] >= x.yy`), if any: the last one, as shader_runner keeps
  /// overwriting glsl_req_version.
  const Requirement* glsl_requirement() const;
};

/// Parse file text. Never throws; problems end up in `errors` or in command kinds.
ShaderTest parse_shader_test(std::string_view text, const std::string& path);
/// Read and parse a file; an unreadable file yields a ShaderTest with one error.
ShaderTest load_shader_test(const std::string& path);

}  // namespace fragcheck::conformance::piglit
