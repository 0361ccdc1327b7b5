// piglit shader_runner on top of fragcheck's frontend and renderer: one .shader_test file is
// one case. Semantics follow RUNNER-NOTES.md part A (cited A.n); the parse is in
// piglit_parser.cpp and the [require] logic in piglit_require.cpp.
//
// Mapping of shader_runner's verdicts:
// - PASS -> kPass; WARN (`probe warn`) -> kPass with the warning in `reason`.
// - FAIL -> kFail, SKIP -> kSkip. As in shader_runner, a failing line does not stop the
//   script and the last non-PASS line decides (A.8); a SKIP, and the errors shader_runner
//   reports with piglit_report_result (unknown command, missing uniform, ...), stop at once.
// - Features shader_runner has but this runner does not emulate (a known command, section
//   or GL state) skip with the feature as the reason: a skip is better than a verdict that
//   may be wrong. A line that is not a piglit command at all still fails, as upstream.
//
// Approximations (the first two are also noted in the result):
// - The desktop checkerboard texture uses CLAMP_TO_BORDER with a red border upstream;
//   texture::Texture has no border mode, so CLAMP_TO_EDGE stands in (they differ only for
//   coordinates outside [0,1), e.g. s == 1.0 exactly with NEAREST).
// - A file without [vertex shader] on desktop uses the fixed-function vertex stage; it is
//   emulated by a generated shader (gl_ModelViewProjectionMatrix * gl_Vertex, plus the
//   colour/texcoord copies the fragment shader reads).
// - The FBO starts undefined upstream; here it starts as zeros.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <utility>

#include "base/check.h"
#include "base/diagnostic.h"
#include "base/stopwatch.h"
#include "conformance/piglit/runner.h"
#include "conformance/piglit/parser.h"
#include "conformance/piglit/require.h"
#include "conformance/piglit/util.h"
#include "frontend/frontend.h"
#include "interp/framebuffer.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "texture/texture.h"
#include "interp/uniforms.h"

namespace fragcheck::conformance {

namespace {

using namespace piglit;

static_assert(kEmulatedTextureUnits <= texture::kMaxTextureUnits,
              "the emulated GL reports more texture units than the renderer has");

std::string fmt_float(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

template <typename T>
std::string fmt_tuple(const T* v, int n) {
  std::string s = "(";
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + fmt_float(static_cast<double>(v[i]));
  return s + ")";
}

enum class LineStatus : uint8_t { kPass, kFail, kWarn, kSkip };

/// The result of one [test] line. `fatal` marks shader_runner's piglit_report_result calls,
/// which end the test at once.
struct LineResult {
  LineStatus status = LineStatus::kPass;
  std::string message;
  bool fatal = false;
};

LineResult pass() { return {}; }
LineResult fail(std::string m, bool fatal = false) {
  return {LineStatus::kFail, std::move(m), fatal};
}
LineResult skip(std::string m) { return {LineStatus::kSkip, std::move(m), true}; }

/// The default ("current") value of a vertex input without an array: GL's initial current
/// attribute values (gl_Color is white, gl_Normal is +z, everything else (0,0,0,1)).
std::array<float, 4> current_attribute(const std::string& name) {
  if (name == "gl_Color") return {1, 1, 1, 1};
  if (name == "gl_Normal") return {0, 0, 1, 1};
  return {0, 0, 0, 1};
}

class Runner {
 public:
  Runner(const ShaderTest& test, const TestConfig& config, const RunOptions& opts)
      : t_(test), cfg_(config), opts_(opts) {}

  /// Everything after [require]: build, then the script. Fills `out` (outcome, reason).
  void run(CaseResult* out);

 private:
  LineResult build();
  LineResult setup_vertex_data();
  void plan_attributes();
  LineResult execute(const Command& c);
  LineResult draw(interp::Topology topo, uint32_t first, uint32_t count,
                  std::vector<interp::VertexAttrib> attribs, size_t vertices);
  LineResult draw_rect(const Command& c);
  LineResult draw_arrays(const Command& c);
  LineResult set_uniform(const Command& c);
  LineResult texture_rgbw(const Command& c);
  LineResult texture_checkerboard(const Command& c);
  LineResult tex_parameter(const Command& c);
  LineResult probe(const Command& c);
  LineResult probe_pixel(int x, int y, const float* expected, int n);
  LineResult probe_rect(int x, int y, int w, int h, const float* expected, int n);
  void set_builtin_matrices();
  bool program_in_use() const { return link_ok_; }
  std::string not_linked() const;

  const ShaderTest& t_;
  TestConfig cfg_;
  RunOptions opts_;
  std::vector<std::string> notes_;
  std::vector<std::string> warnings_;  // undefined operations the draws found (--ub warn)
  /// Each shader section's name and the file line before its first: diagnostics in the
  /// section's lines become the .shader_test file's.
  std::vector<std::pair<std::string, int>> section_lines_;
  void to_file_lines(Diagnostic& d) const {
    for (const auto& [name, offset] : section_lines_)
      if (d.file == name && d.line > 0) {
        d.line += offset;
        d.file = t_.path;
        return;
      }
  }

  std::optional<interp::Program> program_;
  std::optional<interp::UniformStore> uniforms_;
  bool link_ok_ = false;
  std::string link_log_;
  bool link_error_expected_ = false;

  interp::Framebuffer fb_;
  std::array<float, 4> clear_color_{0, 0, 0, 0};
  float clear_depth_ = 1.0f;
  bool clear_color_bit_ = false, clear_depth_bit_ = false;
  std::array<float, 4> tolerance_{0.01f, 0.01f, 0.01f, 0.01f};
  bool depth_test_ = false;
  Mat4 projection_ = identity4(), modelview_ = identity4();
  std::array<std::unique_ptr<texture::Texture>, kEmulatedTextureUnits> textures_;
  int active_unit_ = 0;

  // Where draw rect's positions and texcoords go (A.3), decided once after the link.
  std::string position_attr_, texcoord_attr_;
  std::string position_problem_;  // non-empty: draw rect cannot be emulated (skip)
  std::string position_note_;     // reported once, by the first draw rect
  size_t vbo_rows_ = 0;
  bool vbo_present_ = false;
};

std::string Runner::not_linked() const {
  if (!program_ && link_log_.empty()) return "no program: the file has no GLSL shaders";
  return "program must be in use, but it failed to link" +
         (link_log_.empty() ? std::string() : ":\n" + link_log_);
}

/// The fixed-function vertex stage for a desktop file without [vertex shader]: transform by
/// the built-in matrices and pass on what the fragment shader reads.
std::string fixed_function_vertex_shader(const std::string& fs) {
  std::string version;
  // Reuse the fragment shader's own #version directive so that both stages agree.
  for (size_t pos = 0; pos < fs.size();) {
    size_t eol = fs.find('\n', pos);
    if (eol == std::string::npos) eol = fs.size();
    std::string line = fs.substr(pos, eol - pos);
    size_t k = line.find_first_not_of(" \t");
    if (k != std::string::npos && line[k] == '#') {
      size_t v = line.find_first_not_of(" \t", k + 1);
      if (v != std::string::npos && line.compare(v, 7, "version") == 0) {
        version = line + "\n";
        break;
      }
    }
    pos = eol + 1;
  }
  std::string s =
      version + "void main()\n{\n  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n";
  if (fs.find("gl_Color") != std::string::npos) s += "  gl_FrontColor = gl_Color;\n";
  if (fs.find("gl_SecondaryColor") != std::string::npos)
    s += "  gl_FrontSecondaryColor = gl_SecondaryColor;\n";
  if (fs.find("gl_TexCoord") != std::string::npos)
    s += "  gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;\n";
  return s + "}\n";
}

LineResult Runner::build() {
  std::vector<const ShaderSection*> vss, fss;
  for (const auto& s : t_.shaders) (s.stage == ShaderStage::kVertex ? vss : fss).push_back(&s);
  if (vss.empty() && fss.empty()) return pass();  // no program at all (link_and_use_shaders)
  // compile_glsl checks this before compiling anything.
  if (cfg_.glsl_version == 0) return fail("GLSL version requirement missing", true);
  if (fss.empty())
    return skip("no [fragment shader]: fixed-function fragment processing is not emulated");

  frontend::CompileOptions options;
  // Only used when a "#version " substring sits in a comment while the directive is absent.
  options.default_version = cfg_.es ? 100 : 110;
  options.max_draw_buffers = kEmulatedDrawBuffers;
  options.precision = opts_.precision;
  options.ub = opts_.ub;

  struct Src {
    frontend::ShaderSource source;
    int first_line = 0;  // file line of the section text's first line; 0 = generated text
    bool injected = false;
  };
  int unit = 0;
  auto make_src = [&](const ShaderSection& s, const char* what) {
    Src src;
    src.source.text = inject_version(s.text, cfg_.glsl_version, cfg_.glsl_es);
    src.injected = src.source.text.size() != s.text.size();
    // Each unit gets its own name so diagnostics map back to its section's lines.
    src.source.name = t_.path + " " + what + (unit++ ? " #" + std::to_string(unit) : "");
    src.first_line = s.passthrough ? 0 : s.line + 1;
    return src;
  };
  std::vector<Src> vsrcs, fsrcs;
  for (const ShaderSection* f : fss) fsrcs.push_back(make_src(*f, "[fragment shader]"));
  for (const ShaderSection* v : vss)
    vsrcs.push_back(make_src(*v, v->passthrough ? "[vertex shader passthrough]" : "[vertex shader]"));
  if (vss.empty()) {
    if (cfg_.es) {
      // GLES has no fixed-function vertex stage: the program does not link.
      link_ok_ = false;
      link_log_ = "no vertex shader (GLES programs need one)";
      return pass();
    }
    std::string all_fs;
    for (const ShaderSection* f : fss) all_fs += f->text + "\n";
    Src gen;
    gen.source.text = fixed_function_vertex_shader(all_fs);
    if (gen.source.text.find("#version") == std::string::npos)
      gen.source.text = inject_version(gen.source.text, cfg_.glsl_version, cfg_.glsl_es);
    gen.source.name = t_.path + " (fixed-function vertex stage)";
    vsrcs.push_back(gen);
    notes_.push_back(
        "no [vertex shader]: fixed-function vertex processing emulated by a generated shader");
  }
  // The unit that defines main() goes first: the frontend names the stage after it.
  auto main_first = [](std::vector<Src>& v) {
    std::stable_partition(v.begin(), v.end(), [](const Src& s) {
      return s.source.text.find("main") != std::string::npos;
    });
  };
  main_first(vsrcs);
  main_first(fsrcs);
  std::vector<frontend::ShaderSource> vlist, flist;
  for (const Src& s : vsrcs) vlist.push_back(s.source);
  for (const Src& s : fsrcs) flist.push_back(s.source);

  frontend::BuildResult br = frontend::build_program(vlist, flist, options);
  // Point diagnostics at lines of the .shader_test file (the draws' findings too, later).
  for (const std::vector<Src>* list : {&vsrcs, &fsrcs})
    for (const Src& s : *list)
      if (s.first_line != 0) section_lines_.push_back({s.source.name, s.first_line - 1 - (s.injected ? 1 : 0)});
  for (auto& d : br.diagnostics) {
    to_file_lines(d);
    if (d.message.rfind("undefined: ", 0) == 0) warnings_.push_back(d.str());
  }
  const std::string log = format_diagnostics(br.diagnostics);
  switch (br.status) {
    case frontend::BuildResult::Status::kCompileError:
      return fail("compile error:\n" + log, true);
    case frontend::BuildResult::Status::kLinkError:
      link_ok_ = false;
      link_log_ = log;
      return pass();
    case frontend::BuildResult::Status::kOk:
      break;
  }
  program_.emplace(std::move(br.vertex), std::move(br.fragment));
  uniforms_.emplace(*program_);
  link_ok_ = true;
  plan_attributes();
  return pass();
}

void Runner::plan_attributes() {
  const auto& ins = program_->vertex().inputs;
  auto find = [&](const std::string& n) -> const ir::InterfaceVar* {
    for (const auto& v : ins)
      if (v.name == n) return &v;
    return nullptr;
  };
  const ir::InterfaceVar* pv = find("piglit_vertex");
  // A.3: ES (and core) always use generic attributes 0/1; compat does only when the program
  // has an active piglit_vertex, otherwise the fixed-function arrays (gl_Vertex, texcoord 0).
  if (cfg_.es || (pv && pv->used)) {
    position_attr_ = "piglit_vertex";
    texcoord_attr_ = "piglit_texcoord";
    if (!pv) {
      // piglit_vertex is not declared, so the linker puts the program's own attribute at the
      // free location 0 and it receives the positions. That is well defined only for one.
      std::vector<std::string> user;
      for (const auto& v : ins)
        if (v.builtin == ir::Builtin::kNone && v.name.rfind("gl_", 0) != 0) user.push_back(v.name);
      if (user.size() == 1) {
        position_attr_ = user[0];
        position_note_ = "draw rect positions go to '" + user[0] + "' (attribute location 0)";
      } else if (user.size() > 1) {
        position_problem_ =
            "GLES draw rect with several attributes and no piglit_vertex "
            "(their locations are implementation-chosen)";
      }
    }
  } else {
    position_attr_ = "gl_Vertex";
    texcoord_attr_ = "gl_MultiTexCoord0";
  }
}

LineResult Runner::setup_vertex_data() {
  if (!t_.vertex_data || !link_ok_) return pass();
  const auto& ins = program_->vertex().inputs;
  for (const auto& c : t_.vertex_data->columns) {
    bool found = false;
    for (const auto& v : ins) found = found || (v.name == c.name && v.name.rfind("gl_", 0) != 0);
    if (!found) return fail("[vertex data]: no active vertex attribute '" + c.name + "'", true);
  }
  vbo_rows_ = t_.vertex_data->rows;
  vbo_present_ = true;
  return pass();
}

void Runner::set_builtin_matrices() {
  if (!uniforms_) return;
  auto set = [&](const std::string& name, const Mat4& m) {
    const ir::Type* ty = uniforms_->leaf_type(name);
    if (!ty || !ty->is_matrix()) return;
    std::vector<double> v;
    for (int c = 0; c < ty->cols; ++c)
      for (int r = 0; r < ty->rows; ++r) v.push_back(c < 4 && r < 4 ? m[c * 4 + r] : 0.0);
    uniforms_->set(name, v);
  };
  const Mat4 mvp = multiply(projection_, modelview_);
  const struct {
    const char* base;
    const Mat4& m;
  } mats[] = {{"gl_ModelViewMatrix", modelview_},
              {"gl_ProjectionMatrix", projection_},
              {"gl_ModelViewProjectionMatrix", mvp}};
  for (const auto& [base, m] : mats) {
    const Mat4 inv = inverse(m);
    set(base, m);
    set(std::string(base) + "Inverse", inv);
    set(std::string(base) + "Transpose", transpose(m));
    set(std::string(base) + "InverseTranspose", transpose(inv));
  }
  // The upper-left 3x3 of the modelview's inverse transpose.
  set("gl_NormalMatrix", transpose(inverse(modelview_)));
  for (int i = 0; i < 8; ++i) {
    const std::string n = "gl_TextureMatrix[" + std::to_string(i) + "]";
    if (!uniforms_->leaf_type(n)) break;
    set(n, identity4());
  }
}

LineResult Runner::draw(interp::Topology topo, uint32_t first, uint32_t count,
                        std::vector<interp::VertexAttrib> attribs, size_t vertices) {
  // Inputs without an array read the current attribute value.
  for (const auto& in : program_->vertex().inputs) {
    if (in.builtin != ir::Builtin::kNone) continue;
    bool fed = false;
    for (const auto& a : attribs) fed = fed || a.name == in.name;
    if (fed) continue;
    const auto cur = current_attribute(in.name);
    interp::VertexAttrib a;
    a.name = in.name;
    const int cols = in.type.is_matrix() ? in.type.cols : 1;
    const int rows = in.type.is_matrix() || in.type.is_vector() ? in.type.rows : 1;
    a.components = cols * rows;
    for (size_t v = 0; v < vertices; ++v)
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r) a.data.push_back(cur[static_cast<size_t>(r)]);
    attribs.push_back(std::move(a));
  }
  set_builtin_matrices();
  interp::DrawCall call;
  call.topology = topo;
  call.first = first;
  call.count = count;
  call.attribs = std::move(attribs);
  call.uniforms = &*uniforms_;
  for (int u = 0; u < kEmulatedTextureUnits; ++u) {
    const texture::Texture* tex = textures_[u].get();
    // Every texture here has level 0 only, so a mipmap min filter makes it incomplete
    // (unless it is 1x1), and an incomplete texture samples (0,0,0,1), which is what the
    // renderer returns for an empty unit.
    if (tex) {
      const auto f = tex->sampler.min_filter;
      if (f != texture::Filter::kNearest && f != texture::Filter::kLinear &&
          (tex->levels[0].width > 1 || tex->levels[0].height > 1))
        tex = nullptr;
    }
    call.textures[u] = tex;
  }
  interp::RenderState state;
  state.api = !cfg_.es ? interp::Api::kDesktopGl
                       : cfg_.glsl_version >= 300 ? interp::Api::kGles3 : interp::Api::kGles2;
  // Without `depthbuffer` the FBO has no depth attachment, so the depth test does nothing.
  state.depth_test = depth_test_ && cfg_.depth_buffer;
  state.threads = opts_.threads;
  state.kernels = opts_.kernels;
  state.findings_fail = opts_.ub == ir::UbPolicy::kError;
  interp::DrawResult r = interp::draw(*program_, call, state, fb_);
  for (Diagnostic& d : r.diagnostics) to_file_lines(d);
  if (!r.ok) return fail("draw failed:\n" + format_diagnostics(r.diagnostics));
  for (const Diagnostic& d : r.diagnostics) {
    if (std::find(warnings_.begin(), warnings_.end(), d.str()) == warnings_.end()) warnings_.push_back(d.str());
  }
  return pass();
}

LineResult Runner::draw_rect(const Command& c) {
  if (!program_in_use()) return fail(not_linked());
  if (!position_problem_.empty()) return skip(position_problem_);
  if (!position_note_.empty()) notes_.push_back(std::exchange(position_note_, {}));
  const auto& f = c.f;
  float x = f[0], y = f[1], w = f[2], h = f[3];
  if (c.rect_mode == Command::RectMode::kOrtho) {
    // -1.0 + 2.0 * (c / piglit_width): a float quotient, then double arithmetic, then the
    // float parameter of piglit_draw_rect.
    const float W = static_cast<float>(cfg_.width), H = static_cast<float>(cfg_.height);
    x = static_cast<float>(-1.0 + 2.0 * static_cast<double>(f[0] / W));
    y = static_cast<float>(-1.0 + 2.0 * static_cast<double>(f[1] / H));
    w = static_cast<float>(2.0 * static_cast<double>(f[2] / W));
    h = static_cast<float>(2.0 * static_cast<double>(f[3] / H));
  }
  // piglit_draw_rect_custom: a 4-vertex strip (x,y) (x+w,y) (x,y+h) (x+w,y+h), z 0, w 1.
  interp::VertexAttrib pos;
  pos.name = position_attr_;
  pos.components = 4;
  pos.data = {x, y, 0, 1, x + w, y, 0, 1, x, y + h, 0, 1, x + w, y + h, 0, 1};
  std::vector<interp::VertexAttrib> attribs;
  const auto& ins = program_->vertex().inputs;
  auto has_input = [&](const std::string& n) {
    for (const auto& v : ins)
      if (v.name == n) return true;
    return false;
  };
  if (!position_attr_.empty() && has_input(position_attr_)) attribs.push_back(std::move(pos));
  if (c.rect_mode == Command::RectMode::kTex && has_input(texcoord_attr_)) {
    const float tx = f[4], ty = f[5], tw = f[6], th = f[7];
    interp::VertexAttrib tex;
    tex.name = texcoord_attr_;
    tex.components = 2;
    tex.data = {tx, ty, tx + tw, ty, tx, ty + th, tx + tw, ty + th};
    attribs.push_back(std::move(tex));
  }
  return draw(interp::Topology::kTriangleStrip, 0, 4, std::move(attribs), 4);
}

LineResult Runner::draw_arrays(const Command& c) {
  static const char* const kUnsupportedModes[] = {
      "GL_POINTS",
      "GL_LINES",
      "GL_LINE_STRIP",
      "GL_LINE_LOOP",
      "GL_QUADS",
      "GL_QUAD_STRIP",
      "GL_POLYGON",
      "GL_LINES_ADJACENCY",
      "GL_LINE_STRIP_ADJACENCY",
      "GL_TRIANGLES_ADJACENCY",
      "GL_TRIANGLE_STRIP_ADJACENCY",
      "GL_PATCHES",
  };
  interp::Topology topo;
  if (c.word == "GL_TRIANGLES") {
    topo = interp::Topology::kTriangles;
  } else if (c.word == "GL_TRIANGLE_STRIP") {
    topo = interp::Topology::kTriangleStrip;
  } else if (c.word == "GL_TRIANGLE_FAN") {
    topo = interp::Topology::kTriangleFan;
  } else {
    for (const char* m : kUnsupportedModes)
      if (c.word == m)
        return skip("primitive mode " + c.word + " is not supported by the renderer");
    return fail("unknown drawing mode " + c.word, true);
  }
  if (!program_in_use()) return fail(not_linked());
  // draw_arrays_common's range checks.
  const int32_t first = c.ints[0], count = c.ints[1];
  if (first < 0 || static_cast<size_t>(first) >= vbo_rows_)
    return fail("draw arrays 'first' must be in [0, " + std::to_string(vbo_rows_) + ")", true);
  if (count <= 0 || static_cast<size_t>(count) > vbo_rows_ - static_cast<size_t>(first))
    return fail("draw arrays 'count' must be in [1, " + std::to_string(vbo_rows_ - first) + "]",
                true);
  std::vector<interp::VertexAttrib> attribs;
  for (const auto& col : t_.vertex_data->columns) {
    interp::VertexAttrib a;
    a.name = col.name;
    a.components = col.components;
    a.data = col.data;
    attribs.push_back(std::move(a));
  }
  return draw(topo, static_cast<uint32_t>(first), static_cast<uint32_t>(count), std::move(attribs),
              vbo_rows_);
}

LineResult Runner::set_uniform(const Command& c) {
  const UniformCommand& u = c.uniform;
  // glGetUniformLocation fails without a linked program, and for gl_* names.
  const ir::Type* leaf =
      link_ok_ && u.name.rfind("gl_", 0) != 0 ? uniforms_->leaf_type(u.name) : nullptr;
  if (leaf && leaf->is_struct()) leaf = nullptr;  // a struct has no location of its own
  if (!leaf) {
    // With ignore_missing_uniforms only program_must_be_in_use's verdict remains.
    if (cfg_.ignore_missing_uniforms) return link_ok_ ? pass() : fail(not_linked());
    return fail("cannot get location of uniform \"" + u.name + "\"" +
                    (link_ok_ ? std::string() : " (" + not_linked() + ")"),
                true);
  }
  // glUniform* type rules: float/int/uint commands match float/int/uint leaves of the same
  // shape; bool leaves take any of the three; samplers take int scalars; matrices match
  // exactly. Anything else is GL_INVALID_OPERATION and leaves the uniform unchanged.
  using B = UniformCommand::Base;
  bool ok = false;
  if (leaf->is_sampler()) {
    ok = u.base == B::kInt && u.columns == 1 && u.rows == 1;
  } else if (leaf->is_matrix()) {
    ok = u.base == B::kFloat && u.columns == leaf->cols && u.rows == leaf->rows;
  } else if (leaf->is_scalar() || leaf->is_vector()) {
    const int n = leaf->is_scalar() ? 1 : leaf->rows;
    const bool shape = u.columns == 1 && u.rows == n;
    switch (leaf->scalar) {
      case ir::ScalarType::kFloat:
        ok = shape && u.base == B::kFloat;
        break;
      case ir::ScalarType::kInt:
        ok = shape && u.base == B::kInt;
        break;
      case ir::ScalarType::kUint:
        ok = shape && u.base == B::kUint;
        break;
      case ir::ScalarType::kBool:
        ok = shape;
        break;
    }
  }
  if (!ok) {
    notes_.push_back("line " + std::to_string(c.line) + ": uniform " + u.type + " on '" + u.name +
                     "' of type " + leaf->str() + " is GL_INVALID_OPERATION; value not set");
    return pass();
  }
  const auto st = uniforms_->set(u.name, u.values);
  if (st != interp::UniformStore::SetStatus::kOk)
    return fail("could not set uniform \"" + u.name + "\" (status " +
                std::to_string(static_cast<int>(st)) + ")");
  return pass();
}

LineResult Runner::texture_rgbw(const Command& c) {
  const int unit = c.ints[0], w = c.ints[1], h = c.ints[2];
  if (unit < 0 || unit >= kEmulatedTextureUnits)
    return fail("invalid texture index " + std::to_string(unit), true);
  if (w <= 0 || h <= 0 || w > texture::kMaxTextureSize || h > texture::kMaxTextureSize)
    return fail("invalid texture size " + std::to_string(w) + "x" + std::to_string(h), true);
  // The internal format decides which channels survive; alpha is always 1 (A.6).
  bool keep_g = true, keep_b = true;
  const std::string& f = c.word;
  if (f.empty() || f == "GL_RGBA" || f == "GL_RGBA8" || f == "GL_RGB" || f == "GL_RGB8" ||
      f == "GL_RGBA16F" || f == "GL_RGBA32F" || f == "GL_RGB16F" || f == "GL_RGB32F") {
  } else if (f == "GL_RG" || f == "GL_RG8" || f == "GL_RG16F" || f == "GL_RG32F") {
    keep_b = false;
  } else if (f == "GL_RED" || f == "GL_R8" || f == "GL_R16F" || f == "GL_R32F") {
    keep_g = keep_b = false;
  } else {
    return skip("texture rgbw internal format " + f + " is not emulated");
  }
  const std::vector<uint8_t> bytes = rgbw_image(w, h, keep_g, keep_b);
  auto tex =
      std::make_unique<texture::Texture>(texture::Texture::from_unorm8(w, h, 4, bytes.data()));
  tex->sampler.min_filter = tex->sampler.mag_filter = texture::Filter::kNearest;
  tex->sampler.wrap_s = tex->sampler.wrap_t = texture::Wrap::kClampToEdge;
  textures_[unit] = std::move(tex);
  active_unit_ = unit;
  return pass();
}

LineResult Runner::texture_checkerboard(const Command& c) {
  const int unit = c.ints[0], level = c.ints[1], w = c.ints[2], h = c.ints[3];
  if (unit < 0 || unit >= kEmulatedTextureUnits)
    return fail("invalid texture index " + std::to_string(unit), true);
  if (level != 0)
    return skip("checkerboard texture level " + std::to_string(level) +
                " (only level 0 is emulated)");
  // Upstream divides by W/2 and H/2: a 1-texel side is a division by zero (a crash).
  if (w < 2 || h < 2 || w > texture::kMaxTextureSize || h > texture::kMaxTextureSize)
    return fail("invalid checkerboard size " + std::to_string(w) + "x" + std::to_string(h), true);
  // Desktop uploads floats that the driver rounds into RGBA8; GLES truncates to bytes
  // itself, so 0.5 is 128 on desktop and 127 on GLES (A.6).
  auto to_byte = [&](float v) {
    return cfg_.es ? c_ubyte_cast(static_cast<double>(v * 255.0f)) : interp::to_unorm8(v);
  };
  std::array<uint8_t, 4> c1, c2;
  for (int k = 0; k < 4; ++k) {
    c1[k] = to_byte(c.color1[k]);
    c2[k] = to_byte(c.color2[k]);
  }
  const std::vector<uint8_t> bytes = checkerboard_image(w, h, c1, c2);
  auto tex =
      std::make_unique<texture::Texture>(texture::Texture::from_unorm8(w, h, 4, bytes.data()));
  tex->sampler.min_filter = tex->sampler.mag_filter = texture::Filter::kNearest;
  tex->sampler.wrap_s = tex->sampler.wrap_t = texture::Wrap::kClampToEdge;
  if (!cfg_.es)
    notes_.push_back("line " + std::to_string(c.line) +
                     ": checkerboard CLAMP_TO_BORDER (red border) approximated by CLAMP_TO_EDGE");
  textures_[unit] = std::move(tex);
  active_unit_ = unit;
  return pass();
}

LineResult Runner::tex_parameter(const Command& c) {
  if (c.word != "2D") return skip("texparameter on target " + c.word + " (only 2D is emulated)");
  texture::Texture* tex = textures_[active_unit_].get();
  const std::string& param = c.word2;
  const std::string& value = c.word3;
  if (param == "min" || param == "mag") {
    texture::Filter f;
    const bool valid = texture::parse_filter(value, &f) && value.rfind("GL_", 0) != 0 &&
                       (param == "min" || value == "nearest" || value == "linear");
    if (!valid) return fail("bad texparameter " + param + " value " + value, true);
    if (tex) (param == "min" ? tex->sampler.min_filter : tex->sampler.mag_filter) = f;
    return pass();
  }
  if (param == "wrap_s" || param == "wrap_t" || param == "wrap_r") {
    if (value == "clamp_to_border") return skip("CLAMP_TO_BORDER is not supported by the renderer");
    texture::Wrap w;
    if ((value != "repeat" && value != "clamp_to_edge") || !texture::parse_wrap(value, &w))
      return fail("bad texparameter " + param + " value " + value, true);
    if (tex && param == "wrap_s") tex->sampler.wrap_s = w;
    if (tex && param == "wrap_t") tex->sampler.wrap_t = w;
    return pass();  // wrap_r has no effect on a 2D texture
  }
  static const char* const kKnown[] = {"compare_func", "depth_mode", "swizzle_r",   "lod_bias",
                                       "max_level",    "base_level", "border_color"};
  for (const char* k : kKnown)
    if (param == k) return skip("texparameter " + param + " is not emulated");
  return fail("unknown texparameter " + param, true);
}

LineResult Runner::probe_pixel(int x, int y, const float* expected, int n) {
  if (x < 0 || y < 0 || x >= fb_.width || y >= fb_.height)
    return fail("probe at (" + std::to_string(x) + "," + std::to_string(y) + ") is outside the " +
                std::to_string(fb_.width) + "x" + std::to_string(fb_.height) + " framebuffer");
  // Both the desktop float readback and the GLES byte readback give byte/255 (A.7).
  const auto px = fb_.rgba8(x, y);
  float obs[4];
  for (int k = 0; k < 4; ++k) obs[k] = static_cast<float>(px[k]) / 255.0f;
  for (int k = 0; k < n; ++k) {
    if (std::fabs(obs[k] - expected[k]) > tolerance_[k])
      return fail("probe at (" + std::to_string(x) + "," + std::to_string(y) + ") expected " +
                  fmt_tuple(expected, n) + " observed " + fmt_tuple(obs, n));
  }
  return pass();
}

LineResult Runner::probe_rect(int x, int y, int w, int h, const float* expected, int n) {
  if (w <= 0 || h <= 0 || x < 0 || y < 0 || int64_t{x} + w > fb_.width ||
      int64_t{y} + h > fb_.height)
    return fail("probe rectangle (" + std::to_string(x) + "," + std::to_string(y) + "," +
                std::to_string(w) + "," + std::to_string(h) + ") does not fit the " +
                std::to_string(fb_.width) + "x" + std::to_string(fb_.height) + " framebuffer");
  if (!cfg_.es) {
    // Desktop with an RGBA8 FBO compares bytes: the expected value truncated, the tolerance
    // rounded up (probe_rect_ubyte).
    uint8_t exp_b[4], tol_b[4];
    for (int k = 0; k < n; ++k) {
      exp_b[k] = c_ubyte_cast(static_cast<double>(expected[k] * 255));
      tol_b[k] = c_ubyte_cast(std::ceil(static_cast<double>(tolerance_[k] * 255)));
    }
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const auto px = fb_.rgba8(x + i, y + j);
        for (int k = 0; k < n; ++k) {
          if (std::abs(int(px[k]) - int(exp_b[k])) <= tol_b[k]) continue;
          float obs[4];
          for (int q = 0; q < 4; ++q) obs[q] = static_cast<float>(px[q]) / 255.0f;
          const uint8_t* pb = px.data();
          return fail("probe at (" + std::to_string(x + i) + "," + std::to_string(y + j) +
                      ") expected " + fmt_tuple(expected, n) + " observed " + fmt_tuple(obs, n) +
                      " [bytes: expected " + fmt_tuple(exp_b, n) + " observed " + fmt_tuple(pb, n) +
                      " tolerance " + fmt_tuple(tol_b, n) + "]");
        }
      }
    return pass();
  }
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      LineResult r = probe_pixel(x + i, y + j, expected, n);
      if (r.status != LineStatus::kPass) return r;
    }
  return pass();
}

LineResult Runner::probe(const Command& c) {
  const ProbeCommand& p = c.probe;
  const int W = cfg_.width, H = cfg_.height;  // read_width/read_height: no `fb` commands here
  const int n = p.channels();
  LineResult r;
  switch (p.region) {
    case ProbeCommand::Region::kPixel: {
      int x, y;
      if (p.relative) {
        x = std::min(c_int_cast(p.coords[0] * static_cast<float>(W)), W - 1);
        y = std::min(c_int_cast(p.coords[1] * static_cast<float>(H)), H - 1);
      } else {
        x = c_int_cast(p.coords[0]);
        y = c_int_cast(p.coords[1]);
      }
      r = probe_pixel(x, y, p.expected.data(), n);
      break;
    }
    case ProbeCommand::Region::kRect: {
      int q[4];
      for (int k = 0; k < 4; ++k)
        q[k] = p.relative ? c_int_cast(p.coords[k] * static_cast<float>(k % 2 ? H : W))
                          : c_int_cast(p.coords[k]);
      r = probe_rect(q[0], q[1], q[2], q[3], p.expected.data(), n);
      break;
    }
    case ProbeCommand::Region::kAll:
      r = probe_rect(0, 0, W, H, p.expected.data(), n);
      break;
  }
  if (p.warn && r.status == LineStatus::kFail) r.status = LineStatus::kWarn;
  return r;
}

LineResult Runner::execute(const Command& c) {
  using K = Command::Kind;
  if (!c.note.empty()) notes_.push_back("line " + std::to_string(c.line) + ": " + c.note);
  switch (c.kind) {
    case K::kClearColor:
      for (int k = 0; k < 4; ++k) clear_color_[k] = c.f[k];
      clear_color_bit_ = true;
      return pass();
    case K::kClearDepth:
      clear_depth_ = c.f[0];
      clear_depth_bit_ = true;
      return pass();
    case K::kClear:
      // glClear(mask) with the bits that earlier clear color/depth lines set (A.4).
      if (clear_color_bit_) fb_.clear_color(clear_color_);
      if (clear_depth_bit_ && cfg_.depth_buffer) fb_.clear_depth(clear_depth_);
      return pass();
    case K::kDrawRect:
      return draw_rect(c);
    case K::kDrawArrays:
      return draw_arrays(c);
    case K::kOrtho:
      if (cfg_.es) return skip("ortho is a desktop-only helper (GLES builds skip it)");
      projection_ = c.has_args ? ortho_matrix(c.f[0], c.f[1], c.f[2], c.f[3], -1, 1)
                               : ortho_matrix(0, static_cast<float>(cfg_.width), 0,
                                              static_cast<float>(cfg_.height), -1, 1);
      modelview_ = identity4();
      return pass();
    case K::kUniform:
      return set_uniform(c);
    case K::kTextureRgbw:
      return texture_rgbw(c);
    case K::kTextureCheckerboard:
      return texture_checkerboard(c);
    case K::kTexParameter:
      return tex_parameter(c);
    case K::kProbe:
      return probe(c);
    case K::kTolerance:
      for (int k = 0; k < c.float_count && k < 4; ++k) tolerance_[k] = c.f[k];
      return pass();
    case K::kLinkError:
      link_error_expected_ = true;
      if (link_ok_) return fail("shader link error expected, but it was successful", true);
      return pass();
    case K::kLinkSuccess:
      return program_in_use() ? pass() : fail(not_linked());
    case K::kEnable:
    case K::kDisable:
      if (c.word == "GL_DEPTH_TEST") {
        depth_test_ = c.kind == K::kEnable;
        return pass();
      }
      if (c.word == "GL_DITHER") return pass();  // no effect on an RGBA8 target (MESA-NOTES C.5)
      return skip(std::string(c.kind == K::kEnable ? "enable " : "disable ") + c.word +
                  " is not emulated");
    case K::kDepthFunc:
      if (c.word == "GL_LESS") return pass();  // the initial function; the only one emulated
      return skip("depthfunc " + c.word + " is not emulated (only GL_LESS)");
    case K::kNoop:
      return pass();
    case K::kUnsupported:
      return skip(c.message);
    case K::kUnknown:
    case K::kMalformed:
      return fail(c.message, true);
  }
  return fail("internal: unhandled command kind", true);
}

void Runner::run(CaseResult* out) {
  auto finish = [&](Outcome o, std::string reason) {
    out->outcome = o;
    out->warnings = warnings_;
    for (const auto& n : notes_) reason += (reason.empty() ? "" : "\n") + ("note: " + n);
    out->reason = std::move(reason);
  };
  // A float RGBA framebuffer of this size is already 256 MiB; larger windows are refused
  // rather than risking the process.
  if (int64_t{cfg_.width} * cfg_.height > int64_t{4096} * 4096)
    return finish(Outcome::kSkip, "window size " + std::to_string(cfg_.width) + "x" +
                                      std::to_string(cfg_.height) + " is larger than emulated");
  for (const auto& s : t_.unsupported_sections)
    return finish(Outcome::kSkip,
                  "line " + std::to_string(s.line) + ": section " + s.header + " is not supported");
  if (t_.vertex_data && !t_.vertex_data->unsupported.empty())
    return finish(Outcome::kSkip, "line " + std::to_string(t_.vertex_data->line) + ": " +
                                      t_.vertex_data->unsupported);

  LineResult b = build();
  if (b.status == LineStatus::kSkip) return finish(Outcome::kSkip, b.message);
  if (b.status != LineStatus::kPass) return finish(Outcome::kFail, b.message);
  b = setup_vertex_data();
  if (b.status != LineStatus::kPass) return finish(Outcome::kFail, b.message);
  fb_ = interp::Framebuffer(cfg_.width, cfg_.height, program_ ? program_->draw_buffer_count() : 1);

  // shader_runner returns PASS right away when there is no [test] section.
  if (!t_.has_test) return finish(Outcome::kPass, {});

  LineStatus full = LineStatus::kPass;
  std::vector<std::string> failures;  // "line N: message" for every non-PASS line
  bool stopped = false;
  for (const Command& c : t_.commands) {
    LineResult r = execute(c);
    if (r.status == LineStatus::kPass) continue;
    const std::string where = "line " + std::to_string(c.line) + ": ";
    if (r.status == LineStatus::kSkip) return finish(Outcome::kSkip, where + r.message);
    failures.push_back(where + r.message);
    full = r.status;
    if (r.fatal) {
      stopped = true;  // piglit_report_result: the process ends here
      break;
    }
  }
  // A program that failed to link (or no program at all) fails the test unless a
  // `link error` line expected it (piglit_display's final program_must_be_in_use).
  if (!stopped && !link_ok_ && !link_error_expected_) {
    failures.push_back(not_linked());
    full = LineStatus::kFail;
  }
  if (full == LineStatus::kPass) return finish(Outcome::kPass, {});
  // The first failure is the summary; the verdict is the last non-PASS line's (A.8).
  std::string reason = failures.front();
  if (failures.size() > 1) {
    reason += "\n" + std::to_string(failures.size()) + " non-passing lines:";
    for (size_t i = 1; i < failures.size() && i < 20; ++i)
      reason += "\n  " + failures[i].substr(0, failures[i].find('\n'));
  }
  if (full == LineStatus::kWarn) return finish(Outcome::kPass, "WARN: " + reason);
  finish(Outcome::kFail, reason);
}

}  // namespace

std::string piglit_case_name(const std::string& path) {
  const size_t k = path.rfind("/tests/");
  if (k != std::string::npos) return path.substr(k + 7);
  if (path.rfind("tests/", 0) == 0) return path.substr(6);
  return path;
}

CaseResult run_piglit_file(const std::string& path, const RunOptions& opts) {
  const Stopwatch start;
  CaseResult result;
  result.suite = "piglit";
  result.file = path;
  result.name = piglit_case_name(path);
  try {
    const ShaderTest test = load_shader_test(path);
    TestConfig config;
    const RequireResult req = check_requirements(test, &config);
    // shader_runner reads [require] line by line before the rest of the file is looked at,
    // so an unmet requirement wins over a structural error further down (except a missing
    // [require] section or an unreadable file, line 0, which fail first).
    const bool req_first =
        req.status != RequireResult::Status::kOk &&
        (test.errors.empty() || (test.errors[0].line != 0 && req.line < test.errors[0].line));
    if (!test.errors.empty() && !req_first) {
      result.outcome = Outcome::kFail;
      result.reason = test.error_string(0);
    } else if (req.status != RequireResult::Status::kOk) {
      result.outcome = req.status == RequireResult::Status::kSkip ? Outcome::kSkip : Outcome::kFail;
      result.reason = path + ":" + std::to_string(req.line) + ": " + req.reason;
    } else {
      Runner runner(test, config, opts);
      runner.run(&result);
    }
  } catch (const InternalError& e) {
    result.outcome = Outcome::kFail;
    result.reason = std::string("internal error: ") + e.what();
  } catch (const std::exception& e) {
    result.outcome = Outcome::kFail;
    result.reason = std::string("exception: ") + e.what();
  } catch (...) {
    result.outcome = Outcome::kFail;
    result.reason = "unknown exception";
  }
  result.ms =
      start.ms();
  return result;
}

}  // namespace fragcheck::conformance
