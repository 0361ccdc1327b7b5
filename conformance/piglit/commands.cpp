// piglit [test] command parsing: piglit_display's if/else chain of prefixes and sscanf
// patterns, in its order. See piglit_parser.h.
#include <cstring>

#include "conformance/piglit/parser.h"

namespace fragcheck::conformance::piglit {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

const char* skip_blanks(const char* s) {
  while (*s == ' ' || *s == '\t' || *s == '\v' || *s == '\f' || *s == '\r') ++s;
  return s;
}

Command make(Command::Kind kind, int line_no, std::string_view text, std::string msg = {}) {
  Command c;
  c.kind = kind;
  c.line = line_no;
  c.text = std::string(text);
  c.message = std::move(msg);
  return c;
}

std::string short_note(int needed, int got) {
  return "expected " + std::to_string(needed) + " numbers, got " + std::to_string(got) +
         "; shader_runner uses uninitialised values for the rest, here they are 0";
}

/// Read `n` floats with parse_floats into c.f. Fewer is not an error in shader_runner (the
/// rest of its buffer is uninitialised, which often does not matter, e.g. an alpha that an
/// rgb probe ignores), so the rest are 0 with a note.
void floats_into(Command* c, const char* rest, int n) {
  c->float_count = parse_floats(rest, c->f.data(), n);
  if (c->float_count < n) c->note = short_note(n, c->float_count);
  c->float_count = n;
}

void parse_uniform(const char* rest, Command* c) {
  UniformCommand& u = c->uniform;
  const char* p = rest;
  if (!parse_word(p, &u.type, &p) || !parse_word(p, &u.name, &p)) {
    c->kind = Command::Kind::kMalformed;
    c->message = "invalid set uniform command";
    return;
  }
  if (is_digit(u.name[0])) {
    c->kind = Command::Kind::kUnsupported;
    c->message = "uniform set by explicit location (" + u.name + ")";
    return;
  }
  const std::string& t = u.type;
  auto digit = [&](size_t i) {
    return i < t.size() && t[i] >= '2' && t[i] <= '4' ? t[i] - '0' : 0;
  };
  auto unsupported = [&](const char* what) {
    c->kind = Command::Kind::kUnsupported;
    c->message = std::string("uniform type ") + t + " (" + what + ")";
  };
  const char* ts = t.c_str();
  // set_uniform's prefix chain; the order matters ("int64_t" before "int", ...).
  if (parse_str(ts, "float")) {
    u.base = UniformCommand::Base::kFloat;
  } else if (parse_str(ts, "int64_t") || parse_str(ts, "uint64_t")) {
    return unsupported("64-bit integers");
  } else if (parse_str(ts, "int")) {
    u.base = UniformCommand::Base::kInt;
  } else if (parse_str(ts, "uint")) {
    u.base = UniformCommand::Base::kUint;
  } else if (parse_str(ts, "double")) {
    return unsupported("doubles");
  } else if (parse_str(ts, "vec") && digit(3)) {
    u.base = UniformCommand::Base::kFloat;
    u.rows = digit(3);
  } else if (parse_str(ts, "ivec") && digit(4)) {
    u.base = UniformCommand::Base::kInt;
    u.rows = digit(4);
  } else if (parse_str(ts, "uvec") && digit(4)) {
    u.base = UniformCommand::Base::kUint;
    u.rows = digit(4);
  } else if (parse_str(ts, "dvec") || parse_str(ts, "i64vec") || parse_str(ts, "u64vec")) {
    return unsupported("64-bit vectors");
  } else if (parse_str(ts, "mat") && t.size() > 3 && digit(3) &&
             (t.size() == 4 || (t[4] == 'x' && digit(5)))) {
    u.base = UniformCommand::Base::kFloat;
    u.columns = digit(3);
    u.rows = t.size() > 4 && t[4] == 'x' ? digit(5) : u.columns;
  } else if (parse_str(ts, "dmat")) {
    return unsupported("double matrices");
  } else if (parse_str(ts, "handle")) {
    return unsupported("bindless texture handles");
  } else {
    c->kind = Command::Kind::kMalformed;
    c->message = "unknown uniform type \"" + t + "\"";
    return;
  }
  const int n = u.count();
  int got = 0;
  if (u.base == UniformCommand::Base::kFloat) {
    float f[16] = {};
    got = parse_floats(p, f, n);
    for (int i = 0; i < got; ++i) u.values.push_back(f[i]);
  } else if (u.base == UniformCommand::Base::kInt) {
    int32_t v[4] = {};
    got = parse_ints(p, v, n);
    for (int i = 0; i < got; ++i) u.values.push_back(v[i]);
  } else {
    uint32_t v[4] = {};
    got = parse_uints(p, v, n);
    for (int i = 0; i < got; ++i) u.values.push_back(v[i]);
  }
  if (got < n) {
    c->note = short_note(n, got);
    u.values.resize(n, 0.0);
  }
  c->kind = Command::Kind::kUniform;
}

/// Commands shader_runner knows and this runner does not execute, by prefix. They are
/// checked after the implemented ones; where the implemented check is an exact sscanf
/// pattern, a line that fails it falls through to here exactly as in piglit_display.
const char* const kUnsupportedPrefixes[] = {
    "active shader program ",
    "atomic counter",
    "clip plane ",
    "color ",
    "compute ",
    "draw rect ortho patch ",
    "draw rect patch ",
    "draw instanced rect ",
    "draw arrays instanced ",
    "draw elements ",
    "fb ",
    "blit ",
    "frustum",
    "hint",
    "image texture ",
    "memory barrier ",
    "blend barrier",
    "fbfetch barrier",
    "viewport indexed ",
    "probe depth ",
    "probe stencil",
    "probe atomic counter",
    "probe ssbo ",
    "relative probe rect rgba int ",
    "relative probe rect rgba uint ",
    "probe rect rgba int ",
    "probe rect rgba uint ",
    "polygon mode ",
    "shade model flat",
    "ssbo ",
    "xfb ",
    "probe xfb ",
    "resident ",
    "texture integer ",
    "texture miptree ",
    "texture quads ",
    "texture junk ",
    "texture storage ",
    "texture rgbw 1D",
    "texture rgbw 3D",
    "texture rgbw 2DArray",
    "texture rgbw 1DArray",
    "texture shadow",
    "texcoord ",
    "subuniform ",
    "parameter ",
    "patch parameter ",
    "program binary save restore",
    "provoking vertex ",
    "ubo array index ",
    "block array index ",
    "block binding ",
    "block offset ",
    "block matrix stride",
    "block row major",
    "active uniform ",
    "verify program_query",
    "verify program_interface_query ",
    "verify query_object",
    "vertex attrib ",
    "newlist ",
    "endlist",
    "calllist",
    "deletelist",
    "viewport swizzle ",
    "light ",
    "blend ",
    "begin query",
    "end query",
};

void set_probe(Command* c, ProbeCommand::Region region, bool relative, bool rgba,
               const std::vector<double>& nums, int coord_count) {
  c->kind = Command::Kind::kProbe;
  c->probe.region = region;
  c->probe.relative = relative;
  c->probe.rgba = rgba;
  for (int i = 0; i < coord_count; ++i) c->probe.coords[i] = static_cast<float>(nums[i]);
  for (int i = 0; i < (rgba ? 4 : 3); ++i)
    c->probe.expected[i] = static_cast<float>(nums[coord_count + i]);
}

void probe_from_floats(Command* c, const char* rest, ProbeCommand::Region region, bool rgba,
                       int coord_count, bool warn = false) {
  const int n = coord_count + (rgba ? 4 : 3);
  floats_into(c, rest, n);
  c->kind = Command::Kind::kProbe;
  c->probe.region = region;
  c->probe.rgba = rgba;
  c->probe.warn = warn;
  for (int i = 0; i < coord_count; ++i) c->probe.coords[i] = c->f[i];
  for (int i = 0; i < (rgba ? 4 : 3); ++i) c->probe.expected[i] = c->f[coord_count + i];
}

}  // namespace

const char* command_kind_name(Command::Kind k) {
  switch (k) {
    case Command::Kind::kClearColor:
      return "clear color";
    case Command::Kind::kClearDepth:
      return "clear depth";
    case Command::Kind::kClear:
      return "clear";
    case Command::Kind::kDrawRect:
      return "draw rect";
    case Command::Kind::kDrawArrays:
      return "draw arrays";
    case Command::Kind::kOrtho:
      return "ortho";
    case Command::Kind::kUniform:
      return "uniform";
    case Command::Kind::kTextureRgbw:
      return "texture rgbw";
    case Command::Kind::kTextureCheckerboard:
      return "texture checkerboard";
    case Command::Kind::kTexParameter:
      return "texparameter";
    case Command::Kind::kProbe:
      return "probe";
    case Command::Kind::kTolerance:
      return "tolerance";
    case Command::Kind::kLinkError:
      return "link error";
    case Command::Kind::kLinkSuccess:
      return "link success";
    case Command::Kind::kEnable:
      return "enable";
    case Command::Kind::kDisable:
      return "disable";
    case Command::Kind::kDepthFunc:
      return "depthfunc";
    case Command::Kind::kNoop:
      return "noop";
    case Command::Kind::kUnsupported:
      return "unsupported";
    case Command::Kind::kUnknown:
      return "unknown";
    case Command::Kind::kMalformed:
      return "malformed";
  }
  return "?";
}

Command parse_command(std::string_view line_in, int line_no) {
  std::string owned(line_in);
  while (!owned.empty() && (owned.back() == '\r' || owned.back() == '\n')) owned.pop_back();
  const char* line = skip_blanks(owned.c_str());
  const std::string_view text(line);
  Command c = make(Command::Kind::kUnknown, line_no, text);
  const char* rest = nullptr;
  std::vector<double> n;
  std::vector<std::string> w;
  using K = Command::Kind;
  using R = ProbeCommand::Region;

  // The checks below follow piglit_display's if/else chain; unsupported commands that come
  // earlier in that chain are caught by the prefix table at the end, which is equivalent
  // because none of their prefixes is also a prefix of an implemented command.
  if (parse_str(line, "clear color ", &rest)) {
    c.kind = K::kClearColor;
    floats_into(&c, rest, 4);
  } else if (parse_str(line, "clear depth ", &rest)) {
    c.kind = K::kClearDepth;
    floats_into(&c, rest, 1);
  } else if (parse_str(line, "clear")) {
    c.kind = K::kClear;
  } else if (parse_str(line, "draw rect tex ", &rest)) {
    c.kind = K::kDrawRect;
    c.rect_mode = Command::RectMode::kTex;
    floats_into(&c, rest, 8);
  } else if (parse_str(line, "draw rect ortho patch ") || parse_str(line, "draw rect patch ")) {
    c = make(K::kUnsupported, line_no, text, "patch drawing (tessellation)");
  } else if (parse_str(line, "draw rect ortho ", &rest)) {
    c.kind = K::kDrawRect;
    c.rect_mode = Command::RectMode::kOrtho;
    floats_into(&c, rest, 4);
  } else if (parse_str(line, "draw rect ", &rest)) {
    c.kind = K::kDrawRect;
    c.rect_mode = Command::RectMode::kNdc;
    floats_into(&c, rest, 4);
  } else if (parse_str(line, "draw instanced rect ") ||
             scan(text, "draw arrays instanced %31s %d %d %d", &n, &w) == 4) {
    c = make(K::kUnsupported, line_no, text, "instanced drawing");
  } else if (n.clear(), w.clear(), scan(text, "draw arrays %31s %d %d", &n, &w) == 3) {
    c.kind = K::kDrawArrays;
    c.word = w[0];
    c.ints[0] = static_cast<int32_t>(n[0]);
    c.ints[1] = static_cast<int32_t>(n[1]);
  } else if (parse_str(line, "disable ", &rest) || parse_str(line, "enable ", &rest)) {
    c.kind = parse_str(line, "disable ") ? K::kDisable : K::kEnable;
    if (!parse_word(rest, &c.word) || c.word.rfind("GL_", 0) != 0) {
      c.kind = K::kMalformed;
      c.message = "bad enable/disable enum";
    }
  } else if (w.clear(), scan(text, "depthfunc %31s", nullptr, &w) == 1) {
    c.kind = K::kDepthFunc;
    c.word = w[0];
  } else if (n.clear(), scan(text, "ortho %f %f %f %f", &n) == 4) {
    c.kind = K::kOrtho;
    c.has_args = true;
    for (int i = 0; i < 4; ++i) c.f[i] = static_cast<float>(n[i]);
    c.float_count = 4;
  } else if (parse_str(line, "ortho")) {
    c.kind = K::kOrtho;
  } else if (parse_str(line, "probe rgba ", &rest)) {
    probe_from_floats(&c, rest, R::kPixel, true, 2);
  } else if (n.clear(),
             scan(text, "relative probe rgba ( %f , %f ) ( %f , %f , %f , %f )", &n) == 6) {
    set_probe(&c, R::kPixel, true, true, n, 2);
  } else if (parse_str(line, "probe rgb ", &rest)) {
    probe_from_floats(&c, rest, R::kPixel, false, 2);
  } else if (n.clear(), scan(text, "relative probe rgb ( %f , %f ) ( %f , %f , %f )", &n) == 5) {
    set_probe(&c, R::kPixel, true, false, n, 2);
  } else if (n.clear(),
             scan(text, "probe rect rgba ( %d , %d , %d , %d ) ( %f , %f , %f , %f )", &n) == 8) {
    set_probe(&c, R::kRect, false, true, n, 4);
  } else if (n.clear(), scan(text, "relative probe rect rgb ( %f , %f , %f , %f ) ( %f , %f , %f )",
                             &n) == 7) {
    set_probe(&c, R::kRect, true, false, n, 4);
  } else if (n.clear(), scan(text,
                             "relative probe rect rgba ( %f , %f , %f , %f ) "
                             "( %f , %f , %f , %f )",
                             &n) == 8) {
    set_probe(&c, R::kRect, true, true, n, 4);
  } else if (parse_str(line, "probe all rgba ", &rest)) {
    probe_from_floats(&c, rest, R::kAll, true, 0);
  } else if (parse_str(line, "probe warn all rgba ", &rest)) {
    probe_from_floats(&c, rest, R::kAll, true, 0, true);
  } else if (parse_str(line, "probe all rgb", &rest)) {
    probe_from_floats(&c, rest, R::kAll, false, 0);
  } else if (parse_str(line, "tolerance", &rest)) {
    c.kind = K::kTolerance;
    c.float_count = parse_floats(rest, c.f.data(), 4);
  } else if (parse_str(line, "shade model smooth")) {
    c.kind = K::kNoop;  // GL_SMOOTH is the initial shade model
  } else if (n.clear(), scan(text, "texture rgbw %d ( %d", &n) == 2) {
    n.clear();
    w.clear();
    const int got = scan(text, "texture rgbw %d ( %d , %d ) %31s", &n, &w);
    if (got < 3) {
      c = make(K::kMalformed, line_no, text, "invalid texture rgbw command");
    } else {
      c.kind = K::kTextureRgbw;
      for (int i = 0; i < 3; ++i) c.ints[i] = static_cast<int32_t>(n[i]);
      if (got >= 4) c.word = w[0];
    }
  } else if (n.clear(), scan(text,
                             "texture checkerboard %d %d ( %d , %d ) ( %f , %f , %f , %f ) "
                             "( %f , %f , %f , %f )",
                             &n) == 12) {
    c.kind = K::kTextureCheckerboard;
    for (int i = 0; i < 4; ++i) c.ints[i] = static_cast<int32_t>(n[i]);
    for (int i = 0; i < 4; ++i) c.color1[i] = static_cast<float>(n[4 + i]);
    for (int i = 0; i < 4; ++i) c.color2[i] = static_cast<float>(n[8 + i]);
  } else if (parse_str(line, "texparameter ", &rest)) {
    c.kind = K::kTexParameter;
    if (!parse_word(rest, &c.word, &rest) || !parse_word(rest, &c.word2, &rest) ||
        !parse_word(rest, &c.word3, &rest)) {
      c.kind = K::kMalformed;
      c.message = "texparameter needs TARGET PARAM VALUE";
    }
  } else if (parse_str(line, "uniform ", &rest)) {
    parse_uniform(rest, &c);
  } else if (parse_str(line, "link error")) {
    c.kind = K::kLinkError;
  } else if (parse_str(line, "link success")) {
    c.kind = K::kLinkSuccess;
  } else {
    for (const char* prefix : kUnsupportedPrefixes) {
      if (parse_str(line, prefix)) {
        std::string name(prefix);
        while (!name.empty() && name.back() == ' ') name.pop_back();
        return make(K::kUnsupported, line_no, text, "command `" + name + "`");
      }
    }
    c.message = "unknown command \"" + std::string(text) + "\"";
  }
  return c;
}

}  // namespace fragcheck::conformance::piglit
