// The glslang session: parse each stage, link the pair, turn glslang's info log into
// diagnostics, check the stage interface, lower both trees to IR and run the IR passes.
#include "frontend/frontend.h"

#include <cmath>
#include <glslang/Include/PoolAlloc.h>
#include <glslang/build_info.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <new>
#include <exception>
#include <memory>
#include <mutex>
#include <sstream>

#include "frontend/lower.h"
#include "frontend/macro_budget.h"
#include "frontend/source_locate.h"
#include "base/check.h"
#include "ir/passes/passes.h"
#include "ir/validate.h"

namespace fragcheck::frontend {

namespace {

// glslang keeps process-wide built-in symbol tables; it is initialized once and kept alive
// for the process (FinalizeProcess would free types the lowered trees still point into).
std::mutex& glslang_mutex() {
  static std::mutex m;
  return m;
}

void ensure_initialized() {
  static bool done = [] { return glslang::InitializeProcess(); }();
  (void)done;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

/// glslang 12's link messages call the vertex stage "unknown stage" when they are about
/// uniforms; fragcheck links exactly a vertex and a fragment stage.
void fix_stage_names(std::string& m) {
  for (const char* bad : {"unknown stage and fragment stages", "unknown stage stage:"}) {
    size_t at = m.find(bad);
    if (at == std::string::npos) continue;
    std::string good = std::string(bad) == "unknown stage stage:" ? "vertex stage:" : "vertex and fragment stages";
    m.replace(at, std::strlen(bad), good);
  }
}

/// The GLSL name in a cross-stage link message's detail for the fragment stage:
/// `fragment stage: " mediump vec3 offset"` (the last word) or `fragment stage: scale ""`.
std::string fragment_detail_name(const std::string& message) {
  size_t at = message.find("fragment stage: ");
  if (at == std::string::npos) return "";
  std::string d = message.substr(at + 16);
  auto ident = [](char c) { return isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  std::string word, last;
  bool quoted = !d.empty() && d[0] == '"';
  size_t stop = quoted ? d.find('"', 1) : d.find_first_of(" \";");
  if (stop == std::string::npos) stop = d.size();
  for (size_t k = quoted ? 1 : 0; k <= stop; ++k) {
    if (k < stop && ident(d[k])) {
      word += d[k];
    } else if (!word.empty()) {
      last = word;
      word.clear();
    }
  }
  return last;
}

/// Parses glslang's "ERROR: name:line: 'token' : reason" lines. glslang 12 reports no column;
/// the column is recovered by finding the quoted token on the reported source line. Indented
/// lines after a link error are its details ("    vertex stage: ..."): they join its message.
void parse_info_log(const std::string& log, const std::string& name, const std::string& source,
                    Diagnostics& out) {
  std::vector<std::string> src_lines = split_lines(source);
  size_t first_new = out.size();
  size_t awaiting_details = out.size();  // diagnostics from here on end in ':' and want details
  for (const std::string& raw : split_lines(log)) {
    Severity sev;
    std::string rest;
    auto starts = [&](const char* p) { return raw.rfind(p, 0) == 0; };
    if (!raw.empty() && (raw[0] == ' ' || raw[0] == '\t') && out.size() > first_new) {
      size_t text_start = raw.find_first_not_of(" \t");
      if (text_start == std::string::npos) continue;  // a blank line inside the log
      std::string detail = raw.substr(text_start);
      while (!detail.empty() && isspace(static_cast<unsigned char>(detail.back()))) detail.pop_back();
      if (detail.empty()) continue;
      fix_stage_names(detail);
      for (size_t k = std::min(awaiting_details, out.size() - 1); k < out.size(); ++k) {
        std::string& m = out[k].message;
        m += m.back() == ':' ? " " : "; ";
        m += detail;
      }
      continue;
    }
    if (starts("ERROR: ")) {
      sev = Severity::kError;
      rest = raw.substr(7);
    } else if (starts("WARNING: ")) {
      sev = Severity::kWarning;
      rest = raw.substr(9);
    } else if (starts("INTERNAL ERROR: ") || starts("UNIMPLEMENTED: ")) {
      sev = Severity::kError;
      rest = raw.substr(raw.find(": ") + 2);
    } else {
      continue;
    }
    if (rest.find("compilation terminated") != std::string::npos) continue;
    if (rest.find("compilation errors.") != std::string::npos) continue;
    Diagnostic d;
    d.severity = sev;
    d.file = name;
    if (rest.rfind("0:", 0) == 0) rest = name + rest.substr(1);  // string 0 is the file
    // "<name>:<line>: msg": the name may itself contain ':', so find ":<digits>: ".
    size_t pos = 0;
    bool located = false;
    while ((pos = rest.find(':', pos)) != std::string::npos) {
      size_t q = pos + 1;
      while (q < rest.size() && isdigit(static_cast<unsigned char>(rest[q]))) ++q;
      if (q > pos + 1 && q + 1 < rest.size() && rest[q] == ':' && rest[q + 1] == ' ') {
        d.line = std::stoi(rest.substr(pos + 1, q - pos - 1));
        d.message = rest.substr(q + 2);
        located = true;
        break;
      }
      ++pos;
    }
    if (!located) d.message = rest;
    while (!d.message.empty() && d.message.back() == ' ') d.message.pop_back();
    fix_stage_names(d.message);
    // glslang writes "'token' : reason", and its parser's reasons start with a space
    // ("'' :  syntax error, ..."): keep one space, and drop an empty token.
    if (d.message.rfind("'' : ", 0) == 0) {
      d.message.erase(0, 5);
      while (!d.message.empty() && d.message[0] == ' ') d.message.erase(0, 1);
    } else if (size_t close = !d.message.empty() && d.message[0] == '\'' ? d.message.find("' :  ", 1) : std::string::npos;
               close != std::string::npos) {
      size_t from = close + 4;
      size_t to = d.message.find_first_not_of(' ', from);
      d.message.erase(from, to == std::string::npos ? std::string::npos : to - from);
    }
    // Recover a column from the quoted token, or else from a name in double quotes
    // ("'assign' : l-value required "tint" ...": 'assign' is no source text).
    if (d.line > 0 && size_t(d.line) <= src_lines.size()) {
      const std::string& text = src_lines[size_t(d.line) - 1];
      size_t col = std::string::npos;
      std::string token;
      if (d.message.size() > 2 && d.message[0] == '\'') {
        size_t end = d.message.find('\'', 1);
        if (end != std::string::npos) token = d.message.substr(1, end - 1);
        if (token != "assign") col = find_token(text, token);
      }
      size_t q1 = d.message.find('"');
      size_t q2 = q1 == std::string::npos ? q1 : d.message.find('"', q1 + 1);
      if (col == std::string::npos && q2 != std::string::npos && q2 > q1 + 1)
        col = find_token(text, d.message.substr(q1 + 1, q2 - q1 - 1));
      // 'assign' is glslang's name for '=': the l-value's name above is more precise.
      if (col == std::string::npos && token == "assign") col = find_assignment(text);
      if (col != std::string::npos) d.column = int(col) + 1;
    }
    // glslang reports #version problems ("version not supported", "#version: ...") with no
    // line: point them at the directive.
    if (!located && (d.message.rfind("#version", 0) == 0 || d.message.find("version not supported") != std::string::npos)) {
      TextPos v = find_version_directive(source);
      if (v.found() && d.message == "version not supported") {
        const std::string& text = src_lines[size_t(v.line) - 1];
        std::string directive = text.substr(size_t(v.column) - 1);
        while (!directive.empty() && isspace(static_cast<unsigned char>(directive.back()))) directive.pop_back();
        d.message = "'" + directive + "' : version not supported";
      }
      if (!v.found()) v = TextPos{1, 1};
      d.line = v.line;
      d.column = v.column;
    }
    if (d.message.empty() || d.message.back() != ':') awaiting_details = out.size() + 1;
    else if (awaiting_details > out.size()) awaiting_details = out.size();
    out.push_back(d);
  }
  // Cross-stage link errors ("Types must match: ... fragment stage: " vec3 v_normal"") name
  // the variable only in their details: point them at its declaration in the fragment shader.
  for (size_t k = first_new; k < out.size(); ++k) {
    Diagnostic& d = out[k];
    if (d.line > 0 || d.message.rfind("Linking", 0) != 0) continue;
    std::string var = fragment_detail_name(d.message);
    if (var.empty()) continue;
    TextPos p = find_declaration(source, var);
    if (!p.found()) continue;
    d.line = p.line;
    d.column = p.column;
  }
}

/// GLSL ES 1.00 and 3.00 §3.4: "#extension directives must occur before any non-preprocessor
/// tokens". glslang 12 does not enforce it, so fragcheck scans for it.
bool check_extension_placement(const ShaderSource& src, Diagnostics& diags) {
  const std::string& t = src.text;
  bool seen_token = false, line_start = true;
  int line = 1;
  for (size_t i = 0; i < t.size(); ++i) {
    char c = t[i];
    if (c == '\n') {
      ++line;
      line_start = true;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '/') {
      while (i < t.size() && t[i] != '\n') ++i;
      --i;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
      size_t end = t.find("*/", i + 2);
      size_t stop = end == std::string::npos ? t.size() : end + 2;
      line += int(std::count(t.begin() + long(i), t.begin() + long(stop), '\n'));
      i = stop - 1;
      continue;
    }
    if (isspace(static_cast<unsigned char>(c))) continue;
    if (c == '#' && line_start) {
      size_t eol = i;
      while (eol < t.size() && !(t[eol] == '\n' && t[eol - 1] != '\\')) ++eol;
      std::string directive = t.substr(i, eol - i);
      size_t k = 1;
      while (k < directive.size() && isspace(static_cast<unsigned char>(directive[k]))) ++k;
      std::string word = directive.substr(k, directive.find_first_of(" \t\r\n", k) - k);
      if (word == "extension" && seen_token) {
        diags.push_back(Diagnostic{Severity::kError, src.name, line, int(i - t.rfind('\n', i)),
                                   "'#extension' : must occur before any non-preprocessor tokens"});
        return false;
      }
      line += int(std::count(t.begin() + long(i), t.begin() + long(eol), '\n'));
      i = eol - 1;
      continue;
    }
    line_start = false;
    seen_token = true;
  }
  return true;
}

TBuiltInResource make_resources(const CompileOptions& opts) {
  TBuiltInResource r = *GetDefaultResources();
  r.maxDrawBuffers = opts.max_draw_buffers;
  return r;
}

/// Sequence operators whose left operand is an array, with their places and that array's
/// length: the probe of `(E, 0)` finds the length of each rewritten `E.length()` this way.
class ArrayCommas : public glslang::TIntermTraverser {
 public:
  struct Found {
    int line, column, length;
  };
  std::vector<Found> found;
  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    const glslang::TIntermSequence& seq = node->getSequence();
    if (node->getOp() == glslang::EOpComma && seq.size() == 2 && seq[0]->getAsTyped()) {
      const glslang::TType& t = seq[0]->getAsTyped()->getType();
      if (t.isSizedArray()) found.push_back({node->getLoc().line, node->getLoc().column, t.getOuterArraySize()});
    }
    return true;
  }
};

struct ParsedStage {
  std::unique_ptr<glslang::TShader> shader;
  std::string text;  // what glslang parsed: the source with its float literals made binary32
  bool ok = false;
};

ParsedStage parse_stage(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts,
                        Diagnostics& diags) {
  ParsedStage p;
  p.shader = std::make_unique<glslang::TShader>(stage == ir::Stage::kVertex ? EShLangVertex
                                                                            : EShLangFragment);
  if (src.text.size() > opts.max_source_bytes) {
    diags.push_back(Diagnostic{Severity::kError, src.name, 0, 0,
                               "shader source is too large (" + std::to_string(src.text.size()) +
                                   " bytes; the limit is " + std::to_string(opts.max_source_bytes) + ")"});
    return p;
  }
  const MacroBudgetResult budget = check_macro_budget(src.text, opts.max_expanded_tokens);
  if (!budget.ok) {
    char bound[32];
    std::snprintf(bound, sizeof bound, "%.3g", budget.macro_tokens);
    diags.push_back(Diagnostic{Severity::kError, src.name, int(budget.line), int(budget.column),
                               (budget.macro.empty() ? std::string("the text here") : "macro '" + budget.macro + "'") +
                                   " expands to up to " + bound + " tokens, past the limit of " +
                                   std::to_string(uint64_t(opts.max_expanded_tokens)) +
                                   " tokens for the whole shader (nested macros grow exponentially)"});
    return p;
  }
  // Float literals are binary32 values (GLSL ES 3.00 §4.1.4); glslang keeps them in double
  // and folds with them, so the ones binary32 cannot hold are rewritten in place first.
  std::vector<Binary32Literal> literals;
  p.text = binary32_literals(src.text, &literals);
  for (const Binary32Literal& l : literals)
    if (!l.rewritten)
      diags.push_back(Diagnostic{Severity::kWarning, src.name, l.at.line, l.at.column,
                                 "float literal " + l.text +
                                     " is beyond binary32 and so infinity (GLSL ES 3.00 4.1.4), but glslang folds "
                                     "constant expressions with its double value; write it with 5 or more characters "
                                     "(1.0e39) to have it folded as infinity"});
  TBuiltInResource res = make_resources(opts);
  bool es_default = opts.default_version == 100 || opts.default_version == 300;
  EProfile profile = es_default ? EEsProfile : ENoProfile;
  bool force = opts.default_version == 300 && src.text.find("#version") == std::string::npos;
  const EShLanguage language = stage == ir::Stage::kVertex ? EShLangVertex : EShLangFragment;
  auto parse = [&](glslang::TShader& shader, const std::string& t) {
    const char* text = t.c_str();
    int length = int(t.size());
    // No string name is given to glslang: with one, __FILE__ would need
    // GL_GOOGLE_cpp_style_line_directive, while GLSL ES defines it as the source string number.
    // Diagnostics map string 0 back to the file name.
    shader.setStringsWithLengths(&text, &length, 1);
    return shader.parse(&res, opts.default_version, profile, force, false, EShMsgDefault);
  };
  // `(a = b).length()`: glslang folds the length of a sized array and drops the expression with
  // its side effects. A first parse finds each length; the text is then rewritten to `(E, N)`,
  // which evaluates E and has the value N.
  std::vector<LengthOfExpression> lengths = find_lengths_of_expressions(p.text);
  if (!lengths.empty()) {
    // The probe is the rewrite with every N = 0: each comma's left operand is E, whose type
    // holds the length. The commas' places are the same in the final text.
    std::string probe_text = p.text;
    glslang::TShader probe(language);
    if (rewrite_lengths_of_expressions(probe_text, lengths, std::vector<int>(lengths.size(), 0)) &&
        parse(probe, probe_text) && probe.getIntermediate()->getTreeRoot()) {
      ArrayCommas commas;
      probe.getIntermediate()->getTreeRoot()->traverse(&commas);
      std::vector<int> values(lengths.size(), -1);
      for (size_t k = 0; k < lengths.size(); ++k)
        for (const ArrayCommas::Found& c : commas.found)
          if (c.line == lengths[k].comma_at.line && c.column == lengths[k].comma_at.column) values[k] = c.length;
      std::vector<LengthOfExpression> found;
      std::vector<int> known;
      for (size_t k = 0; k < lengths.size(); ++k)
        if (values[k] >= 0) {
          found.push_back(lengths[k]);
          known.push_back(values[k]);
        }
      std::string rewritten = p.text;
      if (!found.empty() && rewrite_lengths_of_expressions(rewritten, found, known)) p.text = rewritten;
    }
  }
  p.ok = parse(*p.shader, p.text);
  parse_info_log(p.shader->getInfoLog(), src.name, src.text, diags);
  bool es_source = p.ok && p.shader->getIntermediate()->getProfile() == EEsProfile;
  if (es_source && !check_extension_placement(src, diags)) p.ok = false;
  if (!p.ok && !has_errors(diags)) {
    Diagnostic d;
    d.file = src.name;
    d.message = "glslang rejected the shader";
    diags.push_back(d);
  }
  return p;
}

/// Calls of checked built-ins with literal arguments only: glslang folds them while parsing,
/// so the run-time checks never see them; their undefined cases are reported from the text.
/// False when one is an error (--ub error).
bool report_literal_calls(const ShaderSource& src, ir::UbPolicy ub, Diagnostics& diags) {
  static const std::vector<std::string> kNames = {"pow", "log", "log2", "sqrt", "inversesqrt", "asin",
                                                  "acos", "atan", "mod", "smoothstep", "clamp"};
  bool ok = true;
  for (const LiteralCall& c : find_literal_calls(src.text, kNames)) {
    const std::vector<double>& a = c.args;
    std::string what;
    if (c.name == "pow" && a.size() == 2) {
      if (a[0] < 0) what = "pow(x, y) with x < 0";
      else if (a[0] == 0 && a[1] <= 0) what = "pow(x, y) with x == 0 and y <= 0";
    } else if ((c.name == "log" || c.name == "log2") && a.size() == 1 && a[0] <= 0) {
      what = c.name + "(x) with x <= 0";
    } else if (c.name == "sqrt" && a.size() == 1 && a[0] < 0) {
      what = "sqrt(x) with x < 0";
    } else if (c.name == "inversesqrt" && a.size() == 1 && a[0] <= 0) {
      what = "inversesqrt(x) with x <= 0";
    } else if ((c.name == "asin" || c.name == "acos") && a.size() == 1 && std::fabs(a[0]) > 1) {
      what = c.name + "(x) with |x| > 1";
    } else if (c.name == "atan" && a.size() == 2 && a[0] == 0 && a[1] == 0) {
      what = "atan(y, x) with x == 0 and y == 0";
    } else if (c.name == "mod" && a.size() == 2 && a[1] == 0) {
      what = "mod(x, y) with y == 0";
    } else if (c.name == "smoothstep" && a.size() == 3 && a[0] >= a[1]) {
      what = "smoothstep(edge0, edge1, x) with edge0 >= edge1";
    } else if (c.name == "clamp" && a.size() == 3 && a[1] > a[2]) {
      what = "clamp(x, minVal, maxVal) with minVal > maxVal";
    }
    if (what.empty()) continue;
    bool error = ub == ir::UbPolicy::kError;
    diags.push_back(Diagnostic{error ? Severity::kError : Severity::kWarning, src.name, c.at.line, c.at.column,
                               "undefined: " + what + " (literal arguments, folded at compile time)"});
    ok = ok && !error;
  }
  return ok;
}

bool lower_stage(glslang::TIntermediate& inter, ir::Stage stage, const ShaderSource& src,
                 const CompileOptions& opts, ir::Module& m, Diagnostics& diags,
                 bool* link_error = nullptr) {
  m = ir::Module{};
  m.stage = stage;
  m.version = inter.getVersion();
  m.es = inter.getProfile() == EEsProfile;
  if (opts.ub != ir::UbPolicy::kOff && !report_literal_calls(src, opts.ub, diags)) return false;
  // fp64 evaluates every float register in binary64 (Executor<Fp64Policy>); the passes know it
  // so that constant folding does not round at binary32 what the run computes in binary64.
  m.binary64 = opts.precision == ir::PrecisionPolicy::kFp64 || opts.binary64;
  glslang::TPoolAllocator scratch;
  glslang::SetThreadPoolAllocator(&scratch);
  bool ok = false;
  try {
    Lowerer lowerer(m, inter, src.name, src.text, opts.max_registers, opts.max_statements);
    ok = lowerer.run(diags);
    if (!ok && link_error) *link_error = *link_error || lowerer.failed_at_link();
    ir::PassOptions po{opts.precision, opts.ub != ir::UbPolicy::kOff,
                       stage == ir::Stage::kFragment ? opts.precision_exempt : opts.precision_exempt_vertex,
                       stage == ir::Stage::kFragment ? opts.precision_exempt_interface : std::vector<std::string>{}};
    if (ok && opts.optimize) ir::run_passes(m, po);
    else if (ok) ir::run_lowering(m, po);
    // The lowering passes add registers (rounding copies, checks, shadows of variables): a
    // bounded factor of what lowering allowed, held to that bound here.
    if (ok && m.regs.size() > 4 * size_t(opts.max_registers)) {
      diags.push_back(Diagnostic{Severity::kError, src.name, 0, 0,
                                 "the shader is too large once its precision and checks are lowered (" +
                                     std::to_string(m.regs.size()) + " registers; try --ub off)"});
      ok = false;
    }
  } catch (const InternalError& e) {
    Diagnostic d;
    d.file = src.name;
    d.message = e.what();
    diags.push_back(d);
    ok = false;
  }
  glslang::SetThreadPoolAllocator(nullptr);
  return ok;
}

bool is_builtin_name(const std::string& n) { return n.rfind("gl_", 0) == 0; }


/// GLSL ES requires a uniform shared by both stages to agree in precision, struct members
/// included (glslang 12 checks only the top level).
bool same_field_precisions(const ir::Type& a, const ir::Type& b) {
  if (a.is_array()) return same_field_precisions(*a.element, *b.element);
  if (!a.is_struct()) return true;
  for (size_t k = 0; k < a.fields->size(); ++k) {
    const ir::StructField& fa = (*a.fields)[k];
    const ir::StructField& fb = (*b.fields)[k];
    if (fa.precision != fb.precision || !same_field_precisions(fa.type, fb.type)) return false;
  }
  return true;
}

void check_interface(const ir::Module& vs, const ir::Module& fs, const ShaderSource& fsrc,
                     Diagnostics& diags) {
  // Point each error at the fragment shader's declaration of the name (or its #version).
  auto link_error = [&](const std::string& msg, const std::string& name = "") {
    Diagnostic d;
    d.file = fsrc.name;
    d.message = msg;
    TextPos p = name.empty() ? find_version_directive(fsrc.text) : find_declaration(fsrc.text, name);
    if (!p.found() && name.empty()) p = TextPos{1, 1};
    d.line = p.line;
    d.column = p.column;
    diags.push_back(d);
  };
  if (vs.es != fs.es || (vs.es && vs.version != fs.version))
    link_error("vertex and fragment shaders use different GLSL versions (" + std::to_string(vs.version) +
               " and " + std::to_string(fs.version) + ")");
  for (const ir::InterfaceVar& in : fs.inputs) {
    if (in.builtin != ir::Builtin::kNone) continue;
    const ir::InterfaceVar* out = nullptr;
    for (const ir::InterfaceVar& o : vs.outputs)
      if (ir::varying_link_name(o.name) == in.name) out = &o;
    if (!out) {
      if (is_builtin_name(in.name)) continue;  // desktop gl_Color etc. default when unwritten
      if (in.static_use)
        link_error("varying '" + in.name + "' is used by the fragment shader but not declared by the vertex shader",
                   in.name);
      continue;
    }
    if (out->type != in.type)
      link_error("varying '" + in.name + "' has type " + out->type.str() + " in the vertex shader and " +
                 in.type.str() + " in the fragment shader",
                 in.name);
    if (vs.es && vs.version >= 300 && out->interpolation != in.interpolation)
      link_error("varying '" + in.name + "' has different interpolation qualifiers in the two stages", in.name);
  }
  for (const ir::InterfaceVar& u : fs.uniforms)
    for (const ir::InterfaceVar& v : vs.uniforms) {
      if (u.name != v.name) continue;
      if (u.type != v.type)
        link_error("uniform '" + u.name + "' has type " + v.type.str() + " in the vertex shader and " +
                   u.type.str() + " in the fragment shader",
                   u.name);
      else if (vs.es && (u.precision != v.precision || !same_field_precisions(u.type, v.type)))
        link_error("uniform '" + u.name + "' is declared with different precisions in the two stages", u.name);
    }
}

/// glslang reports "when more than one fragment shader output, all must have location
/// qualifiers" with no place: point it at the first output declared without a location.
void locate_output_location_error(Diagnostic& d, const std::vector<ParsedStage>& stages,
                                  const std::vector<const ShaderSource*>& sources) {
  if (d.line > 0 || d.message.find("all must have location qualifiers") == std::string::npos) return;
  for (size_t k = 0; k < stages.size(); ++k) {
    TextPos best;
    std::string best_file, best_name;
    glslang::TIntermediate* inter = stages[k].shader->getIntermediate();
    if (!inter || inter->getStage() != EShLangFragment || !inter->getTreeRoot()) continue;
    glslang::TIntermAggregate* root = inter->getTreeRoot()->getAsAggregate();
    if (!root) continue;
    for (TIntermNode* c : root->getSequence()) {
      glslang::TIntermAggregate* objects = c->getAsAggregate();
      if (!objects || objects->getOp() != glslang::EOpLinkerObjects) continue;
      for (TIntermNode* o : objects->getSequence()) {
        glslang::TIntermSymbol* s = o->getAsSymbolNode();
        if (!s || s->getQualifier().storage != glslang::EvqVaryingOut || s->getQualifier().hasLocation() ||
            s->getQualifier().builtIn != glslang::EbvNone)
          continue;
        // linker objects come in symbol-table (name) order: take the first in the source
        TextPos p = find_declaration(sources[k]->text, s->getName().c_str());
        if (!p.found() || (best.found() && std::pair(best.line, best.column) < std::pair(p.line, p.column)))
          continue;
        best = p;
        best_file = sources[k]->name;
        best_name = s->getName().c_str();
      }
    }
    if (!best.found()) continue;
    d.file = best_file;
    d.line = best.line;
    d.column = best.column;
    d.message += " ('" + best_name + "' has none)";
    return;
  }
}

/// glslang and the lowering recurse over the syntax tree, whose depth a hostile source sets
/// (`u+u+...+u`: glslang's traversals overflow an 8 MB stack near 37,000 terms). The frontend
/// therefore runs on a thread with a large stack: only touched pages are committed, and with
/// max_source_bytes = 1 MB a flat expression is at most ~500,000 levels (~110 MB of glslang
/// frames). Macros can still expand a small source into a deeper tree; see docs.
constexpr size_t kFrontendStack = size_t(256) << 20;

template <class F>
void run_with_large_stack(F&& f) {
  struct Context {
    F* f;
    std::exception_ptr error;
  } ctx{&f, nullptr};
  auto trampoline = [](void* p) -> void* {
    auto* c = static_cast<Context*>(p);
    try {
      (*c->f)();
    } catch (...) {
      c->error = std::current_exception();
    }
    return nullptr;
  };
  pthread_attr_t attr;
  pthread_t thread;
  bool started = pthread_attr_init(&attr) == 0;
  if (started) {
    started = pthread_attr_setstacksize(&attr, kFrontendStack) == 0 &&
              pthread_create(&thread, &attr, trampoline, &ctx) == 0;
    pthread_attr_destroy(&attr);
  }
  if (!started) {  // no thread (address space limits): run here, with the caller's stack
    f();
    return;
  }
  pthread_join(thread, nullptr);
  if (ctx.error) std::rethrow_exception(ctx.error);
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

/// The process's address space now, in bytes (/proc/self/statm's first field); 0 if unknown.
size_t address_space_in_use() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long pages = 0;
  const bool ok = std::fscanf(f, "%lu", &pages) == 1;
  std::fclose(f);
  return ok ? size_t(pages) * size_t(sysconf(_SC_PAGESIZE)) : 0;
}

/// While alive, the process may grow its address space by at most `budget` bytes, so that a
/// compile glslang cannot finish fails with std::bad_alloc instead of exhausting the machine.
/// Compiles are serialized (glslang_mutex), and other threads are idle while one runs. A
/// tighter limit already in place (ulimit -v) is kept.
class MemoryCeiling {
 public:
  explicit MemoryCeiling(size_t budget) {
    if (kSanitized || budget == 0 || getrlimit(RLIMIT_AS, &old_) != 0) return;
    const size_t now = address_space_in_use();
    if (now == 0) return;
    const rlim_t want = rlim_t(now + budget);
    if (old_.rlim_cur != RLIM_INFINITY && old_.rlim_cur <= want) return;
    rlimit r = old_;
    r.rlim_cur = want;
    active_ = setrlimit(RLIMIT_AS, &r) == 0;
  }
  ~MemoryCeiling() {
    if (active_) setrlimit(RLIMIT_AS, &old_);
  }
  MemoryCeiling(const MemoryCeiling&) = delete;
  MemoryCeiling& operator=(const MemoryCeiling&) = delete;

 private:
  rlimit old_{};
  bool active_ = false;
};

/// Runs `f` (which fills `r`) under the compile's memory ceiling; a compile that runs out is
/// an error naming the source and the limit.
template <class R, class F>
void under_memory_ceiling(const CompileOptions& opts, const std::string& source_name, R& r, F&& f) {
  {
    MemoryCeiling ceiling(opts.max_compile_memory);
    try {
      f();
      return;
    } catch (const std::bad_alloc&) {
      // Unwinding freed glslang's pools; the message is built below, with the ceiling gone.
    }
  }
  r = R{};
  if constexpr (requires { r.status; }) r.status = R::Status::kCompileError;
  r.diagnostics.push_back(Diagnostic{Severity::kError, source_name, 0, 0,
                                     "compiling needed more than " + std::to_string(opts.max_compile_memory >> 20) +
                                         " MiB of memory, the limit for one compile (CompileOptions::max_compile_memory)"});
}

std::string names_of(const std::vector<ShaderSource>& a, const std::vector<ShaderSource>& b) {
  std::string s;
  for (const auto* list : {&a, &b})
    for (const ShaderSource& src : *list) s += (s.empty() ? "" : ", ") + src.name;
  return s;
}

StageResult compile_stage_here(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts);
FunctionsResult lower_functions_here(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts);
BuildResult build_program_here(const std::vector<ShaderSource>& vertex,
                               const std::vector<ShaderSource>& fragment, const CompileOptions& opts);

/// Vertex outputs the fragment stage never reads are ordinary variables: dead-code elimination
/// then removes what computes them (DCE across the stage boundary).
void prune_unused_varyings(ir::Module& vs, const ir::Module& fs, const CompileOptions& opts) {
  std::vector<ir::InterfaceVar> kept;
  bool pruned = false;
  for (ir::InterfaceVar& o : vs.outputs) {
    bool consumed = o.builtin != ir::Builtin::kNone;
    for (const ir::InterfaceVar& in : fs.inputs)
      if (in.builtin == ir::Builtin::kNone && in.used && in.name == ir::varying_link_name(o.name))
        consumed = true;
    if (consumed) {
      kept.push_back(o);
      continue;
    }
    for (uint32_t k = 0; o.first != ir::kNoReg && k < o.type.slot_count(); ++k)
      vs.regs[o.first + k].cls = ir::RegClass::kVariable;
    pruned = true;
  }
  if (!pruned) return;
  vs.outputs = std::move(kept);
  if (opts.optimize) {
    ir::eliminate_dead_code(vs);
    ir::check_valid(vs, "varying pruning");
  }
}

}  // namespace

StageResult compile_stage(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts) {
  std::lock_guard<std::mutex> lock(glslang_mutex());
  StageResult r;
  run_with_large_stack([&] { under_memory_ceiling(opts, src.name, r, [&] { r = compile_stage_here(src, stage, opts); }); });
  return r;
}

FunctionsResult lower_functions(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts) {
  std::lock_guard<std::mutex> lock(glslang_mutex());
  FunctionsResult r;
  run_with_large_stack([&] { under_memory_ceiling(opts, src.name, r, [&] { r = lower_functions_here(src, stage, opts); }); });
  return r;
}

BuildResult build_program(const ShaderSource& vertex, const ShaderSource& fragment,
                          const CompileOptions& opts) {
  return build_program(std::vector<ShaderSource>{vertex}, std::vector<ShaderSource>{fragment}, opts);
}

BuildResult build_program(const std::vector<ShaderSource>& vertex,
                          const std::vector<ShaderSource>& fragment, const CompileOptions& opts) {
  std::lock_guard<std::mutex> lock(glslang_mutex());
  BuildResult r;
  run_with_large_stack([&] {
    under_memory_ceiling(opts, names_of(vertex, fragment), r, [&] { r = build_program_here(vertex, fragment, opts); });
  });
  return r;
}

namespace {

StageResult compile_stage_here(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts) {
  ensure_initialized();
  StageResult r;
  ParsedStage p = parse_stage(src, stage, opts, r.diagnostics);
  if (!p.ok) return r;
  r.ok = lower_stage(*p.shader->getIntermediate(), stage, src, opts, r.module, r.diagnostics);
  // glslang checks this rule only when linking, which a single stage never does.
  if (r.ok && stage == ir::Stage::kFragment && r.module.es && r.module.version >= 300) {
    const ir::InterfaceVar* unplaced = nullptr;
    TextPos at;
    int user_outputs = 0;
    for (const ir::InterfaceVar& o : r.module.outputs) {
      if (o.builtin != ir::Builtin::kNone) continue;
      ++user_outputs;
      if (o.location >= 0) continue;
      TextPos p = find_declaration(src.text, o.name);
      if (!unplaced || (p.found() && (!at.found() || std::pair(p.line, p.column) < std::pair(at.line, at.column)))) {
        unplaced = &o;
        at = p;
      }
    }
    if (user_outputs > 1 && unplaced) {
      r.diagnostics.push_back(Diagnostic{Severity::kError, src.name, at.line, at.column,
                                         "when more than one fragment shader output, all must have location "
                                         "qualifiers ('" + unplaced->name + "' has none)"});
      r.ok = false;
    }
  }
  return r;
}

FunctionsResult lower_functions_here(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts) {
  ensure_initialized();
  FunctionsResult r;
  ParsedStage p = parse_stage(src, stage, opts, r.diagnostics);
  if (!p.ok) return r;
  r.ok = true;
  glslang::TIntermediate& inter = *p.shader->getIntermediate();
  TIntermNode* root = inter.getTreeRoot();
  glslang::TIntermAggregate* seq = root ? root->getAsAggregate() : nullptr;
  if (!seq) return r;
  for (TIntermNode* c : seq->getSequence()) {
    glslang::TIntermAggregate* a = c->getAsAggregate();
    if (!a || a->getOp() != glslang::EOpFunction || a->getName() == "main(") continue;
    ir::FunctionModule f;
    f.mangled = a->getName().c_str();
    f.name = f.mangled.substr(0, f.mangled.find('('));
    f.line = a->getLoc().line;
    ir::Module& m = f.module;
    m.stage = stage;
    m.version = inter.getVersion();
    m.es = inter.getProfile() == EEsProfile;
    m.binary64 = opts.precision == ir::PrecisionPolicy::kFp64 || opts.binary64;
    glslang::TPoolAllocator scratch;
    glslang::SetThreadPoolAllocator(&scratch);
    try {
      Lowerer lowerer(m, inter, src.name, src.text, opts.max_registers, opts.max_statements);
      if (lowerer.run_function(f.mangled, f, r.diagnostics)) {
        ir::PassOptions po{opts.precision, opts.ub != ir::UbPolicy::kOff,
                       stage == ir::Stage::kFragment ? opts.precision_exempt : opts.precision_exempt_vertex,
                       stage == ir::Stage::kFragment ? opts.precision_exempt_interface : std::vector<std::string>{}};
        if (opts.optimize) ir::run_passes(m, po);
        else ir::run_lowering(m, po);
        // Inputs after the parameters' are the stage's: a function reading one (a varying,
        // gl_FragCoord) depends on more than its arguments and the uniforms.
        size_t params = 0;
        for (const ir::FunctionParam& fp : f.params)
          params += fp.qualifier != ir::FunctionParam::Qualifier::kOut && fp.type.slot_count() > 0;
        for (size_t k = params; k < m.inputs.size(); ++k)
          if (m.inputs[k].used && f.cannot_generate.empty())
            f.cannot_generate = "cannot generate: reads the stage input '" + m.inputs[k].name + "'";
        m.inputs.resize(std::min(params, m.inputs.size()));
      } else {
        r.ok = false;
      }
    } catch (const InternalError& e) {
      r.diagnostics.push_back(Diagnostic{Severity::kError, src.name, f.line, 0, e.what()});
      f.cannot_generate = e.what();
      r.ok = false;
    }
    glslang::SetThreadPoolAllocator(nullptr);
    r.functions.push_back(std::move(f));
  }
  return r;
}

BuildResult build_program_here(const std::vector<ShaderSource>& vertex,
                               const std::vector<ShaderSource>& fragment, const CompileOptions& opts) {
  ensure_initialized();
  BuildResult r;
  if (vertex.empty() || fragment.empty()) {
    r.status = BuildResult::Status::kLinkError;
    r.diagnostics.push_back(Diagnostic{Severity::kError, "", 0, 0,
                                       "a program needs a vertex and a fragment shader"});
    return r;
  }
  std::vector<ParsedStage> stages;
  bool parsed = true;
  for (const ShaderSource& s : vertex) {
    stages.push_back(parse_stage(s, ir::Stage::kVertex, opts, r.diagnostics));
    parsed = parsed && stages.back().ok;
  }
  for (const ShaderSource& s : fragment) {
    stages.push_back(parse_stage(s, ir::Stage::kFragment, opts, r.diagnostics));
    parsed = parsed && stages.back().ok;
  }
  if (!parsed) {
    r.status = BuildResult::Status::kCompileError;
    return r;
  }
  const ShaderSource& vmain = vertex.front();
  const ShaderSource& fmain = fragment.front();
  // The program owns the merged trees when a stage has several units: keep it alive while
  // lowering.
  glslang::TProgram program;
  for (ParsedStage& p : stages) program.addShader(p.shader.get());
  bool linked = program.link(EShMsgDefault);
  Diagnostics link_diags;
  parse_info_log(program.getInfoLog(), fmain.name, fmain.text, link_diags);
  {
    std::vector<const ShaderSource*> sources;
    for (const ShaderSource& s : vertex) sources.push_back(&s);
    for (const ShaderSource& s : fragment) sources.push_back(&s);
    for (Diagnostic& d : link_diags) locate_output_location_error(d, stages, sources);
  }
  // glslang reports a called function without a body even when the call sits in code that
  // constant folding removes (if (false) f();). fragcheck lowers first and reports the call
  // only if it survives; the program is linked again without that check's verdict.
  // Recursion is lowered first too, for the place of the recursive call (glslang gives none),
  // but its verdict stands: GLSL ES forbids even static recursion in code that never runs.
  // Cross-stage mismatches ("Types must match", "Precision qualifiers must match") wait for
  // check_interface, which says what differs in words; glslang's stand where it says nothing.
  bool only_deferred = !linked;
  Diagnostics recursion, cross_stage;
  for (const Diagnostic& d : link_diags) {
    if (d.severity != Severity::kError || d.message.find("No function definition (body) found") != std::string::npos)
      continue;
    if (d.message.find("Recursion detected") != std::string::npos) {
      recursion.push_back(d);
      continue;
    }
    if (d.message.find("must match") != std::string::npos && !fragment_detail_name(d.message).empty()) {
      cross_stage.push_back(d);
      continue;
    }
    only_deferred = false;
  }
  if (only_deferred && program.getIntermediate(EShLangVertex) && program.getIntermediate(EShLangFragment))
    linked = true;
  if (!linked) {
    if (!has_errors(link_diags))
      link_diags.push_back(Diagnostic{Severity::kError, fmain.name, 0, 0, "link failed"});
    r.diagnostics.insert(r.diagnostics.end(), link_diags.begin(), link_diags.end());
    r.status = BuildResult::Status::kLinkError;
    return r;
  }
  glslang::TIntermediate* vi = program.getIntermediate(EShLangVertex);
  glslang::TIntermediate* fi = program.getIntermediate(EShLangFragment);
  if (!vi || !fi) {
    r.status = BuildResult::Status::kLinkError;
    r.diagnostics.push_back(Diagnostic{Severity::kError, fmain.name, 0, 0, "link produced no stage tree"});
    return r;
  }
  bool link_error = false;
  bool ok = lower_stage(*vi, ir::Stage::kVertex, vmain, opts, r.vertex, r.diagnostics, &link_error);
  ok = lower_stage(*fi, ir::Stage::kFragment, fmain, opts, r.fragment, r.diagnostics, &link_error) && ok;
  if (!ok) {
    r.status = link_error || !recursion.empty() ? BuildResult::Status::kLinkError : BuildResult::Status::kCompileError;
    return r;
  }
  if (!recursion.empty()) {  // only in code lowering left out
    for (Diagnostic& d : recursion) {
      size_t at = d.message.find("Recursion detected: ");
      std::string fn = at == std::string::npos ? "" : d.message.substr(at + 20);
      fn = fn.substr(0, fn.find('('));
      TextPos p = fn.empty() ? TextPos{} : find_declaration(fmain.text, fn);
      if (d.line == 0 && p.found()) {
        d.line = p.line;
        d.column = p.column;
      }
    }
    r.diagnostics.insert(r.diagnostics.end(), recursion.begin(), recursion.end());
    r.status = BuildResult::Status::kLinkError;
    return r;
  }
  size_t before = r.diagnostics.size();
  check_interface(r.vertex, r.fragment, fmain, r.diagnostics);
  Diagnostics own(r.diagnostics.begin() + long(before), r.diagnostics.end());
  for (const Diagnostic& d : cross_stage) {
    std::string quoted = "'" + fragment_detail_name(d.message) + "'";
    bool covered = false;
    for (const Diagnostic& o : own) covered = covered || o.message.find(quoted) != std::string::npos;
    if (!covered) r.diagnostics.push_back(d);
  }
  if (has_errors(Diagnostics(r.diagnostics.begin() + long(before), r.diagnostics.end())))
    r.status = BuildResult::Status::kLinkError;
  else
    prune_unused_varyings(r.vertex, r.fragment, opts);
  return r;
}

}  // namespace

std::string glslang_version() {
  return std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH) + GLSLANG_VERSION_FLAVOR;
}

}  // namespace fragcheck::frontend
