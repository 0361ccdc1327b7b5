// The glslang session: parse each stage, link the pair, turn glslang's info log into
// diagnostics, check the stage interface, lower both trees to IR and run the IR passes.
#include "frontend/frontend.h"

#include <glslang/Include/PoolAlloc.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <memory>
#include <mutex>
#include <sstream>

#include "frontend/lower.h"
#include "ir/check.h"
#include "ir/passes/passes.h"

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

/// Parses glslang's "ERROR: name:line: 'token' : reason" lines. glslang 12 reports no column;
/// the column is recovered by finding the quoted token on the reported source line.
void parse_info_log(const std::string& log, const std::string& name, const std::string& source,
                    Diagnostics& out) {
  std::vector<std::string> src_lines = split_lines(source);
  for (const std::string& raw : split_lines(log)) {
    Severity sev;
    std::string rest;
    auto starts = [&](const char* p) { return raw.rfind(p, 0) == 0; };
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
    // Recover a column from the quoted token.
    if (d.line > 0 && size_t(d.line) <= src_lines.size() && d.message.size() > 2 && d.message[0] == '\'') {
      size_t end = d.message.find('\'', 1);
      if (end != std::string::npos && end > 1) {
        std::string token = d.message.substr(1, end - 1);
        size_t col = src_lines[d.line - 1].find(token);
        if (col != std::string::npos) d.column = int(col) + 1;
      }
    }
    if (d.line == 0 && d.message.rfind("Linking", 0) != 0 && d.message.find("#version") == std::string::npos) {
      // unlocated messages other than link/version headers keep the file only
    }
    out.push_back(d);
  }
}

TBuiltInResource make_resources(const CompileOptions& opts) {
  TBuiltInResource r = *GetDefaultResources();
  r.maxDrawBuffers = opts.max_draw_buffers;
  return r;
}

struct ParsedStage {
  std::unique_ptr<glslang::TShader> shader;
  bool ok = false;
};

ParsedStage parse_stage(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts,
                        Diagnostics& diags) {
  ParsedStage p;
  p.shader = std::make_unique<glslang::TShader>(stage == ir::Stage::kVertex ? EShLangVertex
                                                                            : EShLangFragment);
  const char* text = src.text.c_str();
  int length = int(src.text.size());
  const char* name = src.name.c_str();
  p.shader->setStringsWithLengthsAndNames(&text, &length, &name, 1);
  TBuiltInResource res = make_resources(opts);
  bool es_default = opts.default_version == 100 || opts.default_version == 300;
  EProfile profile = es_default ? EEsProfile : ENoProfile;
  bool force = opts.default_version == 300 && src.text.find("#version") == std::string::npos;
  p.ok = p.shader->parse(&res, opts.default_version, profile, force, false, EShMsgDefault);
  parse_info_log(p.shader->getInfoLog(), src.name, src.text, diags);
  if (!p.ok && !has_errors(diags)) {
    Diagnostic d;
    d.file = src.name;
    d.message = "glslang rejected the shader";
    diags.push_back(d);
  }
  return p;
}

bool lower_stage(glslang::TIntermediate& inter, ir::Stage stage, const ShaderSource& src,
                 const CompileOptions& opts, ir::Module& m, Diagnostics& diags) {
  m = ir::Module{};
  m.stage = stage;
  m.version = inter.getVersion();
  m.es = inter.getProfile() == EEsProfile;
  glslang::TPoolAllocator scratch;
  glslang::SetThreadPoolAllocator(&scratch);
  bool ok = false;
  try {
    Lowerer lowerer(m, inter, src.name, opts.max_registers);
    ok = lowerer.run(diags);
    if (ok && opts.optimize) ir::run_passes(m);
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

/// Names under which a vertex output reaches the fragment stage.
std::string varying_key(const std::string& name, ir::Stage stage) {
  if (stage == ir::Stage::kVertex) {
    if (name == "gl_FrontColor") return "gl_Color";
    if (name == "gl_FrontSecondaryColor") return "gl_SecondaryColor";
  }
  return name;
}

void check_interface(const ir::Module& vs, const ir::Module& fs, const ShaderSource& fsrc,
                     Diagnostics& diags) {
  auto link_error = [&](const std::string& msg) {
    Diagnostic d;
    d.file = fsrc.name;
    d.message = msg;
    diags.push_back(d);
  };
  if (vs.es != fs.es || (vs.es && vs.version != fs.version))
    link_error("vertex and fragment shaders use different GLSL versions (" + std::to_string(vs.version) +
               " and " + std::to_string(fs.version) + ")");
  for (const ir::InterfaceVar& in : fs.inputs) {
    if (in.builtin != ir::Builtin::kNone) continue;
    const ir::InterfaceVar* out = nullptr;
    for (const ir::InterfaceVar& o : vs.outputs)
      if (varying_key(o.name, ir::Stage::kVertex) == in.name) out = &o;
    if (!out) {
      if (is_builtin_name(in.name)) continue;  // desktop gl_Color etc. default when unwritten
      if (in.static_use)
        link_error("varying '" + in.name + "' is used by the fragment shader but not declared by the vertex shader");
      continue;
    }
    if (out->type != in.type)
      link_error("varying '" + in.name + "' has type " + out->type.str() + " in the vertex shader and " +
                 in.type.str() + " in the fragment shader");
    if (vs.es && vs.version >= 300 && out->interpolation != in.interpolation)
      link_error("varying '" + in.name + "' has different interpolation qualifiers in the two stages");
  }
  for (const ir::InterfaceVar& u : fs.uniforms)
    for (const ir::InterfaceVar& v : vs.uniforms)
      if (u.name == v.name && u.type != v.type)
        link_error("uniform '" + u.name + "' has type " + v.type.str() + " in the vertex shader and " +
                   u.type.str() + " in the fragment shader");
}

}  // namespace

StageResult compile_stage(const ShaderSource& src, ir::Stage stage, const CompileOptions& opts) {
  std::lock_guard<std::mutex> lock(glslang_mutex());
  ensure_initialized();
  StageResult r;
  ParsedStage p = parse_stage(src, stage, opts, r.diagnostics);
  if (!p.ok) return r;
  r.ok = lower_stage(*p.shader->getIntermediate(), stage, src, opts, r.module, r.diagnostics);
  return r;
}

BuildResult build_program(const ShaderSource& vertex, const ShaderSource& fragment,
                          const CompileOptions& opts) {
  std::lock_guard<std::mutex> lock(glslang_mutex());
  ensure_initialized();
  BuildResult r;
  ParsedStage vs = parse_stage(vertex, ir::Stage::kVertex, opts, r.diagnostics);
  ParsedStage fs = parse_stage(fragment, ir::Stage::kFragment, opts, r.diagnostics);
  if (!vs.ok || !fs.ok) {
    r.status = BuildResult::Status::kCompileError;
    return r;
  }
  {
    glslang::TProgram program;
    program.addShader(vs.shader.get());
    program.addShader(fs.shader.get());
    bool linked = program.link(EShMsgDefault);
    Diagnostics link_diags;
    parse_info_log(program.getInfoLog(), fragment.name, fragment.text, link_diags);
    if (!linked) {
      if (!has_errors(link_diags)) {
        Diagnostic d;
        d.file = fragment.name;
        d.message = "link failed";
        link_diags.push_back(d);
      }
      r.diagnostics.insert(r.diagnostics.end(), link_diags.begin(), link_diags.end());
      r.status = BuildResult::Status::kLinkError;
      return r;
    }
  }
  bool ok = lower_stage(*vs.shader->getIntermediate(), ir::Stage::kVertex, vertex, opts, r.vertex, r.diagnostics);
  ok = lower_stage(*fs.shader->getIntermediate(), ir::Stage::kFragment, fragment, opts, r.fragment,
                   r.diagnostics) && ok;
  if (!ok) {
    r.status = BuildResult::Status::kCompileError;
    return r;
  }
  size_t before = r.diagnostics.size();
  check_interface(r.vertex, r.fragment, fragment, r.diagnostics);
  if (has_errors(Diagnostics(r.diagnostics.begin() + long(before), r.diagnostics.end())))
    r.status = BuildResult::Status::kLinkError;
  return r;
}

}  // namespace fragcheck::frontend
