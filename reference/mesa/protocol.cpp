#include "reference/mesa/protocol.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <type_traits>

namespace fragcheck::reference::mesa {
namespace {

// GL enum values, spelled out so this file needs no GL header (the library must not depend on
// one: only the worker links OSMesa).
constexpr uint32_t kGlTriangles = 0x0004, kGlTriangleStrip = 0x0005, kGlTriangleFan = 0x0006;
constexpr uint32_t kGlNearest = 0x2600, kGlLinear = 0x2601;
constexpr uint32_t kGlNearestMipmapNearest = 0x2700, kGlLinearMipmapNearest = 0x2701,
                   kGlNearestMipmapLinear = 0x2702, kGlLinearMipmapLinear = 0x2703;
constexpr uint32_t kGlRepeat = 0x2901, kGlClampToEdge = 0x812F, kGlMirroredRepeat = 0x8370;
constexpr uint32_t kGlTexture2D = 0x0DE1, kGlTexture3D = 0x806F, kGlTextureCubeMap = 0x8513,
                   kGlTexture2DArray = 0x8C1A;
constexpr uint32_t kGlNone = 0, kGlCompareRefToTexture = 0x884E;
constexpr uint32_t kGlNever = 0x0200, kGlAlways = 0x0207;  // the 8 functions are 0x0200..0x0207
// Pixel formats and types (ES 3.0 §3.7.1 tables 3.2, 3.3).
constexpr uint32_t kGlRgba = 0x1908, kGlRgb = 0x1907, kGlLuminance = 0x1909,
                   kGlLuminanceAlpha = 0x190A, kGlAlpha = 0x1906, kGlRgbaInteger = 0x8D99,
                   kGlDepthComponent = 0x1902;
constexpr uint32_t kGlUnsignedByte = 0x1401, kGlByte = 0x1400, kGlHalfFloat = 0x140B,
                   kGlFloat = 0x1406, kGlInt = 0x1404, kGlUnsignedInt = 0x1405;
// Sized internal formats (ES 3.0 table 3.13).
constexpr uint32_t kGlRgba8 = 0x8058, kGlRgb8 = 0x8051, kGlSrgb8Alpha8 = 0x8C43,
                   kGlRgba16f = 0x881A, kGlRgba32f = 0x8814, kGlRgba8i = 0x8D8E,
                   kGlRgba8ui = 0x8D7C, kGlRgba32i = 0x8D82, kGlRgba32ui = 0x8D70,
                   kGlDepthComponent32f = 0x8CAC;

constexpr uint64_t kMaxPixels = uint64_t{1} << 24;  // 4096 x 4096
constexpr uint64_t kMaxVertices = uint64_t{1} << 24;
constexpr int kMaxTextureUnits = 32;  // GL ES 3.0 minimum is 32 combined
constexpr int kMaxRepeat = 1'000'000;
constexpr size_t kStringAllowance = size_t{4} << 20;  // renderer string, error and info logs
constexpr int kMaxTextureLevels = 15;                 // a full chain of a 16384 side
// 3D depth / array layers: desktop GL 4.5 and ES 3.0 require at least 2048 / 256; the worker
// checks the driver's own limits (GL_MAX_3D_TEXTURE_SIZE, GL_MAX_ARRAY_TEXTURE_LAYERS).
constexpr int kMaxTextureDepth = 2048;
constexpr uint64_t kMaxTextureBytes = uint64_t{1} << 30;  // per texture, all levels

class Writer {
 public:
  explicit Writer(uint32_t magic) {
    u32(magic);
    u32(kProtocolVersion);
    u64(0);  // payload size, patched by finish()
  }

  void u8(uint8_t v) { bytes_.push_back(v); }
  void u32(uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void u64(uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void boolean(bool v) { u8(v ? 1 : 0); }

  void string(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }

  // Images are the bulk of a result; on little-endian hosts their bytes are already the wire
  // format, so copy them in one go instead of element by element.
  template <typename T>
  void array(const std::vector<T>& values) {
    static_assert(std::is_arithmetic_v<T>);
    u32(static_cast<uint32_t>(values.size()));
    if constexpr (sizeof(T) == 1 || std::endian::native == std::endian::little) {
      const auto* raw = reinterpret_cast<const uint8_t*>(values.data());
      bytes_.insert(bytes_.end(), raw, raw + values.size() * sizeof(T));
    } else {
      for (const T& v : values) scalar(v);
    }
  }

  std::vector<uint8_t> finish() && {
    const uint64_t payload = bytes_.size() - kHeaderBytes;
    for (int i = 0; i < 8; ++i) bytes_[8 + i] = static_cast<uint8_t>(payload >> (8 * i));
    return std::move(bytes_);
  }

 private:
  template <typename T>
  void scalar(T v) {
    if constexpr (std::is_same_v<T, float>)
      f32(v);
    else if constexpr (std::is_same_v<T, double>)
      f64(v);
    else if constexpr (sizeof(T) == 4)
      u32(static_cast<uint32_t>(v));
    else
      u64(static_cast<uint64_t>(v));
  }

  std::vector<uint8_t> bytes_;
};

// Reads fail soft: the first problem is kept, later reads return zeros, and the caller looks at
// error() once at the end. That keeps the decode functions a plain list of fields.
class Reader {
 public:
  explicit Reader(std::span<const uint8_t> bytes) : bytes_(bytes) {}

  const std::string& error() const { return error_; }
  bool failed() const { return !error_.empty(); }
  size_t remaining() const { return bytes_.size() - pos_; }

  void fail(std::string message) {
    if (error_.empty()) error_ = std::move(message);
  }

  uint8_t u8(const char* what) {
    if (!need(1, what)) return 0;
    return bytes_[pos_++];
  }
  uint32_t u32(const char* what) {
    if (!need(4, what)) return 0;
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t{bytes_[pos_++]} << (8 * i);
    return v;
  }
  uint64_t u64(const char* what) {
    if (!need(8, what)) return 0;
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= uint64_t{bytes_[pos_++]} << (8 * i);
    return v;
  }
  int32_t i32(const char* what) { return static_cast<int32_t>(u32(what)); }
  float f32(const char* what) { return std::bit_cast<float>(u32(what)); }
  double f64(const char* what) { return std::bit_cast<double>(u64(what)); }

  bool boolean(const char* what) {
    const uint8_t v = u8(what);
    if (v > 1) fail(std::string("bad boolean for ") + what);
    return v == 1;
  }

  std::string string(const char* what) {
    const uint32_t n = u32(what);
    if (!need(n, what)) return {};
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }

  template <typename T>
  std::vector<T> array(const char* what) {
    static_assert(std::is_arithmetic_v<T>);
    const uint64_t n = u32(what);
    if (!need(n * sizeof(T), what) || n == 0) return {};  // memcpy must not see a null pointer
    std::vector<T> values(n);
    if constexpr (sizeof(T) == 1 || std::endian::native == std::endian::little) {
      std::memcpy(values.data(), bytes_.data() + pos_, n * sizeof(T));
      pos_ += n * sizeof(T);
    } else {
      for (T& v : values) v = scalar<T>(what);
    }
    return values;
  }

  /// A count of records that each take at least `min_record_bytes`, so a forged count cannot
  /// make the caller reserve or loop more than the bytes could possibly describe.
  uint32_t count(const char* what, size_t min_record_bytes) {
    const uint32_t n = u32(what);
    if (!failed() && uint64_t{n} * min_record_bytes > remaining()) {
      fail(std::string("count of ") + what + " exceeds the remaining bytes");
      return 0;
    }
    return n;
  }

 private:
  bool need(uint64_t n, const char* what) {
    if (failed()) return false;
    if (n > remaining()) {
      fail(std::string("truncated at ") + what + " (" + std::to_string(n) + " bytes needed, " +
           std::to_string(remaining()) + " left)");
      return false;
    }
    return true;
  }

  template <typename T>
  T scalar(const char* what) {
    if constexpr (std::is_same_v<T, float>)
      return f32(what);
    else if constexpr (std::is_same_v<T, double>)
      return f64(what);
    else if constexpr (sizeof(T) == 4)
      return static_cast<T>(u32(what));
    else
      return static_cast<T>(u64(what));
  }

  std::span<const uint8_t> bytes_;
  size_t pos_ = 0;
  std::string error_;
};

void read_header(Reader& in, uint32_t magic, const char* kind) {
  if (in.remaining() < kHeaderBytes) {
    in.fail(std::string("truncated ") + kind + ": " + std::to_string(in.remaining()) +
            " bytes, shorter than the header");
    return;
  }
  if (in.u32("magic") != magic) {
    in.fail(std::string("not a ") + kind + " (bad magic)");
    return;
  }
  const uint32_t version = in.u32("version");
  if (version != kProtocolVersion) {
    in.fail(std::string(kind) + " has protocol version " + std::to_string(version) + ", expected " +
            std::to_string(kProtocolVersion));
    return;
  }
  const uint64_t payload = in.u64("payload size");
  if (payload != in.remaining()) {
    in.fail(std::string(kind) + " payload is " + std::to_string(in.remaining()) +
            " bytes, header says " + std::to_string(payload) +
            (payload > in.remaining() ? " (truncated)" : ""));
  }
}

std::string finish_decode(Reader& in, const char* kind) {
  if (!in.failed() && in.remaining() != 0) {
    in.fail(std::to_string(in.remaining()) + " trailing bytes after the " + kind);
  }
  return in.error();
}

bool is_min_filter(uint32_t f) {
  return f == kGlNearest || f == kGlLinear || f == kGlNearestMipmapNearest ||
         f == kGlLinearMipmapNearest || f == kGlNearestMipmapLinear || f == kGlLinearMipmapLinear;
}

bool is_wrap(uint32_t w) { return w == kGlRepeat || w == kGlClampToEdge || w == kGlMirroredRepeat; }

std::string hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", v);
  return buf;
}

std::string name_or_hex(uint32_t v) {
  const char* name = texture_enum_name(v);
  return name ? std::string(name) : hex(v);
}

// The (internal format, format, type) triples the worker uploads: ES 2.0's unsized formats with
// UNSIGNED_BYTE (ES 3.0 table 3.3), and the sized formats of texture/texel_format.h with the
// format/type pairs ES 3.0 table 3.2 allows for them.
struct FormatTriple {
  uint32_t internal_format, format, type;
};
constexpr FormatTriple kFormatTriples[] = {
    {kGlRgba, kGlRgba, kGlUnsignedByte},
    {kGlRgb, kGlRgb, kGlUnsignedByte},
    {kGlLuminance, kGlLuminance, kGlUnsignedByte},
    {kGlLuminanceAlpha, kGlLuminanceAlpha, kGlUnsignedByte},
    {kGlAlpha, kGlAlpha, kGlUnsignedByte},
    {kGlRgba8, kGlRgba, kGlUnsignedByte},
    {kGlRgb8, kGlRgb, kGlUnsignedByte},
    {kGlSrgb8Alpha8, kGlRgba, kGlUnsignedByte},
    {kGlRgba16f, kGlRgba, kGlHalfFloat},
    {kGlRgba16f, kGlRgba, kGlFloat},
    {kGlRgba32f, kGlRgba, kGlFloat},
    {kGlRgba8i, kGlRgbaInteger, kGlByte},
    {kGlRgba8ui, kGlRgbaInteger, kGlUnsignedByte},
    {kGlRgba32i, kGlRgbaInteger, kGlInt},
    {kGlRgba32ui, kGlRgbaInteger, kGlUnsignedInt},
    {kGlDepthComponent32f, kGlDepthComponent, kGlFloat},
};

bool is_known_internal_format(uint32_t f) {
  return std::ranges::any_of(kFormatTriples,
                             [f](const FormatTriple& t) { return t.internal_format == f; });
}

bool is_compare_func(uint32_t f) { return f >= kGlNever && f <= kGlAlways; }

// Everything the worker assumes about one texture; `what` names it in the message.
std::string texture_problem(const GlTexture& t, const std::string& what) {
  const bool cube = t.target == kGlTextureCubeMap;
  const bool layered = t.target == kGlTexture3D || t.target == kGlTexture2DArray;
  if (t.target != kGlTexture2D && !cube && !layered) {
    return what + ": unknown target " + hex(t.target) +
           " (GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP or GL_TEXTURE_2D_ARRAY)";
  }
  if (!is_known_internal_format(t.internal_format)) {
    return what + ": unknown internal format " + hex(t.internal_format);
  }
  const bool triple_ok = std::ranges::any_of(kFormatTriples, [&t](const FormatTriple& f) {
    return f.internal_format == t.internal_format && f.format == t.format && f.type == t.type;
  });
  if (!triple_ok) {
    return what + ": internal format " + name_or_hex(t.internal_format) + " cannot be given as " +
           name_or_hex(t.format) + " / " + name_or_hex(t.type) + " (ES 3.0 tables 3.2, 3.3)";
  }
  // ES 3.0 §3.8.3: depth formats exist for 2D, 2D array and cube map textures only.
  if (t.format == kGlDepthComponent && t.target == kGlTexture3D) {
    return what + ": a depth format cannot be a GL_TEXTURE_3D (ES 3.0 §3.8.3)";
  }
  const int texel = texel_bytes(t.format, t.type);  // > 0: every triple above has a size
  if (t.levels.empty()) return what + ": no levels";
  if (t.levels.size() > size_t{kMaxTextureLevels}) {
    return what + ": " + std::to_string(t.levels.size()) + " levels, at most " +
           std::to_string(kMaxTextureLevels);
  }
  uint64_t total = 0;
  for (size_t l = 0; l < t.levels.size(); ++l) {
    const GlTexture::Level& level = t.levels[l];
    const std::string where = what + ": level " + std::to_string(l);
    if (level.width < 1 || level.height < 1 || level.width > kMaxImageSide ||
        level.height > kMaxImageSide) {
      return where + " size " + std::to_string(level.width) + "x" + std::to_string(level.height) +
             " out of range (1.." + std::to_string(kMaxImageSide) + ")";
    }
    if (cube) {
      if (level.depth != 6) {
        return where + " has depth " + std::to_string(level.depth) +
               ", a cube map level has 6 faces";
      }
      if (level.width != level.height) {
        return where + " faces are " + std::to_string(level.width) + "x" +
               std::to_string(level.height) + ", cube map faces are square";
      }
    } else if (layered) {
      if (level.depth < 1 || level.depth > kMaxTextureDepth) {
        return where + " depth " + std::to_string(level.depth) + " out of range (1.." +
               std::to_string(kMaxTextureDepth) + ")";
      }
    } else if (level.depth != 1) {
      return where + " has depth " + std::to_string(level.depth) + ", a 2D texture has 1";
    }
    const uint64_t expected =
        uint64_t(level.width) * uint64_t(level.height) * uint64_t(level.depth) * uint64_t(texel);
    if (level.data.size() != expected) {
      return where + " has " + std::to_string(level.data.size()) + " bytes, expected " +
             std::to_string(expected) + " (" + std::to_string(level.width) + "x" +
             std::to_string(level.height) + "x" + std::to_string(level.depth) + " texels of " +
             std::to_string(texel) + " bytes, " + name_or_hex(t.format) + " / " +
             name_or_hex(t.type) + ")";
    }
    total += expected;
  }
  if (total > kMaxTextureBytes) {
    return what + ": " + std::to_string(total) + " bytes of texels, more than the limit of " +
           std::to_string(kMaxTextureBytes);
  }
  if (!is_min_filter(t.min_filter)) return what + ": bad min filter " + hex(t.min_filter);
  if (t.mag_filter != kGlNearest && t.mag_filter != kGlLinear) {
    return what + ": bad mag filter " + hex(t.mag_filter);
  }
  for (const uint32_t wrap : {t.wrap_s, t.wrap_t, t.wrap_r}) {
    if (!is_wrap(wrap)) return what + ": bad wrap mode " + hex(wrap);
  }
  // GL takes any float for the LOD clamps (ES 3.0 §3.8.7); NaN would make the clamp undefined.
  if (std::isnan(t.min_lod) || std::isnan(t.max_lod)) return what + ": min/max lod is NaN";
  // Negative levels are GL_INVALID_VALUE (ES 3.0 §3.8.7); a base above the last level given
  // is legal and makes the texture incomplete, which scenes may want to test.
  if (t.base_level < 0 || t.max_level < 0) {
    return what + ": base level " + std::to_string(t.base_level) + " / max level " +
           std::to_string(t.max_level) + " must not be negative";
  }
  if (t.compare_mode != kGlNone && t.compare_mode != kGlCompareRefToTexture) {
    return what + ": bad compare mode " + hex(t.compare_mode) +
           " (GL_NONE or GL_COMPARE_REF_TO_TEXTURE)";
  }
  if (!is_compare_func(t.compare_func)) return what + ": bad compare func " + hex(t.compare_func);
  // ES 3.0 §3.8.16: a comparison only exists for depth formats; on others a shadow sampler's
  // result is undefined, which is nothing an oracle should be asked for.
  if (t.compare_mode == kGlCompareRefToTexture && t.format != kGlDepthComponent) {
    return what + ": compare mode on " + name_or_hex(t.internal_format) +
           ", which is not a depth format";
  }
  return {};
}

}  // namespace

std::vector<uint8_t> encode_request(const GlRenderRequest& r) {
  Writer out(kRequestMagic);
  out.string(r.vertex_source);
  out.string(r.fragment_source);
  out.string(r.vertex_name);
  out.string(r.fragment_name);
  out.i32(r.width);
  out.i32(r.height);
  for (float c : r.clear_color) out.f32(c);
  out.boolean(r.depth_test);
  out.u8(static_cast<uint8_t>(r.cull));
  out.boolean(r.seamless_cube);
  out.u32(r.topology);
  out.u32(r.vertex_count);
  out.array(r.indices);
  out.u32(static_cast<uint32_t>(r.attributes.size()));
  for (const GlAttribute& a : r.attributes) {
    out.string(a.name);
    out.i32(a.components);
    out.array(a.data);
  }
  out.u32(static_cast<uint32_t>(r.uniforms.size()));
  for (const GlUniform& u : r.uniforms) {
    out.string(u.name);
    out.array(u.values);
  }
  out.u32(static_cast<uint32_t>(r.textures.size()));
  for (const GlTexture& t : r.textures) {
    out.i32(t.unit);
    out.u32(t.target);
    out.u32(t.internal_format);
    out.u32(t.format);
    out.u32(t.type);
    out.u32(t.min_filter);
    out.u32(t.mag_filter);
    out.u32(t.wrap_s);
    out.u32(t.wrap_t);
    out.u32(t.wrap_r);
    out.f32(t.min_lod);
    out.f32(t.max_lod);
    out.i32(t.base_level);
    out.i32(t.max_level);
    out.u32(t.compare_mode);
    out.u32(t.compare_func);
    out.u32(static_cast<uint32_t>(t.levels.size()));
    for (const GlTexture::Level& level : t.levels) {
      out.i32(level.width);
      out.i32(level.height);
      out.i32(level.depth);
      out.array(level.data);
    }
  }
  out.i32(r.repeat);
  return std::move(out).finish();
}

std::string decode_request(std::span<const uint8_t> bytes, GlRenderRequest& r) {
  Reader in(bytes);
  read_header(in, kRequestMagic, "request");
  r.vertex_source = in.string("vertex source");
  r.fragment_source = in.string("fragment source");
  r.vertex_name = in.string("vertex name");
  r.fragment_name = in.string("fragment name");
  r.width = in.i32("width");
  r.height = in.i32("height");
  for (float& c : r.clear_color) c = in.f32("clear colour");
  r.depth_test = in.boolean("depth test");
  const uint8_t cull = in.u8("cull");
  if (cull > static_cast<uint8_t>(GlRenderRequest::Cull::kFront)) in.fail("bad cull mode");
  r.cull = static_cast<GlRenderRequest::Cull>(cull);
  r.seamless_cube = in.boolean("seamless cube");
  r.topology = in.u32("topology");
  r.vertex_count = in.u32("vertex count");
  r.indices = in.array<uint32_t>("indices");

  // Minimum record sizes: each string or array count is 4 bytes.
  r.attributes.resize(in.count("attributes", 4 + 4 + 4));
  for (GlAttribute& a : r.attributes) {
    a.name = in.string("attribute name");
    a.components = in.i32("attribute components");
    a.data = in.array<float>("attribute data");
  }
  r.uniforms.resize(in.count("uniforms", 4 + 4));
  for (GlUniform& u : r.uniforms) {
    u.name = in.string("uniform name");
    u.values = in.array<double>("uniform values");
  }
  r.textures.resize(in.count("textures", 4 * 17));
  for (GlTexture& t : r.textures) {
    t.unit = in.i32("texture unit");
    t.target = in.u32("texture target");
    t.internal_format = in.u32("internal format");
    t.format = in.u32("texel format");
    t.type = in.u32("texel type");
    t.min_filter = in.u32("min filter");
    t.mag_filter = in.u32("mag filter");
    t.wrap_s = in.u32("wrap s");
    t.wrap_t = in.u32("wrap t");
    t.wrap_r = in.u32("wrap r");
    t.min_lod = in.f32("min lod");
    t.max_lod = in.f32("max lod");
    t.base_level = in.i32("base level");
    t.max_level = in.i32("max level");
    t.compare_mode = in.u32("compare mode");
    t.compare_func = in.u32("compare func");
    t.levels.resize(in.count("texture levels", 4 * 4));
    for (GlTexture::Level& level : t.levels) {
      level.width = in.i32("level width");
      level.height = in.i32("level height");
      level.depth = in.i32("level depth");
      level.data = in.array<uint8_t>("level texels");
    }
  }
  r.repeat = in.i32("repeat");
  return finish_decode(in, "request");
}

std::vector<uint8_t> encode_result(const GlRenderResult& r) {
  Writer out(kResultMagic);
  out.boolean(r.ok);
  out.string(r.error);
  out.string(r.renderer);
  out.i32(r.width);
  out.i32(r.height);
  out.array(r.rgba_float);
  out.array(r.rgba8);
  out.array(r.covered);
  for (double t : {r.setup_ms, r.compile_ms, r.upload_ms, r.render_ms, r.readback_ms, r.total_ms})
    out.f64(t);
  return std::move(out).finish();
}

std::string decode_result(std::span<const uint8_t> bytes, GlRenderResult& r) {
  Reader in(bytes);
  read_header(in, kResultMagic, "result");
  r.ok = in.boolean("ok");
  r.error = in.string("error");
  r.renderer = in.string("renderer");
  r.width = in.i32("width");
  r.height = in.i32("height");
  r.rgba_float = in.array<float>("float image");
  r.rgba8 = in.array<uint8_t>("RGBA8 image");
  r.covered = in.array<uint8_t>("coverage");
  for (double* t :
       {&r.setup_ms, &r.compile_ms, &r.upload_ms, &r.render_ms, &r.readback_ms, &r.total_ms}) {
    *t = in.f64("times");
    if (!in.failed() && !(std::isfinite(*t) && *t >= 0)) in.fail("bad time value");
  }
  if (in.failed()) return in.error();

  if (r.width < 0 || r.height < 0 || r.width > kMaxImageSide || r.height > kMaxImageSide) {
    return "bad result size " + std::to_string(r.width) + "x" + std::to_string(r.height);
  }
  const size_t expected = size_t(r.width) * size_t(r.height) * 4;
  const bool sized = r.rgba_float.size() == expected && r.rgba8.size() == expected &&
                     (r.covered.empty() || r.covered.size() == expected / 4);
  if (r.ok ? !sized : (!r.rgba_float.empty() || !r.rgba8.empty()) && !sized) {
    return "image sizes (" + std::to_string(r.rgba_float.size()) + " floats, " +
           std::to_string(r.rgba8.size()) + " bytes) do not match " + std::to_string(r.width) +
           "x" + std::to_string(r.height);
  }
  if (!r.ok && r.error.empty()) return "failed result without a message";
  return finish_decode(in, "result");
}

std::string validate_request(const GlRenderRequest& r) {
  if (r.width < 1 || r.height < 1 || r.width > kMaxImageSide || r.height > kMaxImageSide ||
      uint64_t(r.width) * uint64_t(r.height) > kMaxPixels) {
    return "image size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
           " out of range (1.." + std::to_string(kMaxImageSide) + " per side, at most " +
           std::to_string(kMaxPixels) + " pixels)";
  }
  if (r.repeat < 1 || r.repeat > kMaxRepeat) {
    return "repeat " + std::to_string(r.repeat) + " out of range (1.." +
           std::to_string(kMaxRepeat) + ")";
  }
  if (r.topology != kGlTriangles && r.topology != kGlTriangleStrip &&
      r.topology != kGlTriangleFan) {
    return "topology " + hex(r.topology) +
           " is not GL_TRIANGLES, GL_TRIANGLE_STRIP or GL_TRIANGLE_FAN";
  }
  if (r.vertex_count > kMaxVertices) {
    return "vertex count " + std::to_string(r.vertex_count) + " exceeds " +
           std::to_string(kMaxVertices);
  }
  for (size_t i = 0; i < r.indices.size(); ++i) {
    if (r.indices[i] >= r.vertex_count) {
      return "index " + std::to_string(i) + " is " + std::to_string(r.indices[i]) +
             ", not below the vertex count " + std::to_string(r.vertex_count);
    }
  }
  std::set<std::string> names;
  for (const GlAttribute& a : r.attributes) {
    if (a.name.empty()) return "attribute without a name";
    if (!names.insert(a.name).second) return "attribute '" + a.name + "' given twice";
    if (a.components < 1 || a.components > 4) {
      return "attribute '" + a.name + "' has " + std::to_string(a.components) +
             " components (1..4)";
    }
    const uint64_t expected = uint64_t(r.vertex_count) * uint64_t(a.components);
    if (a.data.size() != expected) {
      return "attribute '" + a.name + "' has " + std::to_string(a.data.size()) +
             " floats, expected " + std::to_string(expected) + " (" +
             std::to_string(r.vertex_count) + " vertices x " + std::to_string(a.components) + ")";
    }
  }
  names.clear();
  for (const GlUniform& u : r.uniforms) {
    if (u.name.empty()) return "uniform without a name";
    if (!names.insert(u.name).second) return "uniform '" + u.name + "' given twice";
    if (u.values.empty()) return "uniform '" + u.name + "' has no values";
  }
  std::set<int> units;
  for (const GlTexture& t : r.textures) {
    const std::string what = "texture on unit " + std::to_string(t.unit);
    if (t.unit < 0 || t.unit >= kMaxTextureUnits) {
      return what + ": unit out of range (0.." + std::to_string(kMaxTextureUnits - 1) + ")";
    }
    // One texture per unit: GL would allow one per target on a unit, but a program may not
    // sample two targets through one unit (ES 3.0 §2.11.7), so a second one is a scene error.
    if (!units.insert(t.unit).second) return what + ": unit used twice";
    if (std::string problem = texture_problem(t, what + " (" + name_or_hex(t.target) + ")");
        !problem.empty()) {
      return problem;
    }
  }
  return {};
}

int texel_bytes(uint32_t format, uint32_t type) {
  int components = 0;
  switch (format) {
    case kGlRgba:
    case kGlRgbaInteger: components = 4; break;
    case kGlRgb: components = 3; break;
    case kGlLuminanceAlpha: components = 2; break;
    case kGlLuminance:
    case kGlAlpha:
    case kGlDepthComponent: components = 1; break;
    default: return 0;
  }
  switch (type) {
    case kGlUnsignedByte:
    case kGlByte: return components;
    case kGlHalfFloat: return components * 2;
    case kGlFloat:
    case kGlInt:
    case kGlUnsignedInt: return components * 4;
    default: return 0;
  }
}

const char* texture_enum_name(uint32_t value) {
  switch (value) {
    case kGlTexture2D: return "GL_TEXTURE_2D";
    case kGlTexture3D: return "GL_TEXTURE_3D";
    case kGlTextureCubeMap: return "GL_TEXTURE_CUBE_MAP";
    case kGlTexture2DArray: return "GL_TEXTURE_2D_ARRAY";
    case kGlRgba: return "GL_RGBA";
    case kGlRgb: return "GL_RGB";
    case kGlLuminance: return "GL_LUMINANCE";
    case kGlLuminanceAlpha: return "GL_LUMINANCE_ALPHA";
    case kGlAlpha: return "GL_ALPHA";
    case kGlRgbaInteger: return "GL_RGBA_INTEGER";
    case kGlDepthComponent: return "GL_DEPTH_COMPONENT";
    case kGlUnsignedByte: return "GL_UNSIGNED_BYTE";
    case kGlByte: return "GL_BYTE";
    case kGlHalfFloat: return "GL_HALF_FLOAT";
    case kGlFloat: return "GL_FLOAT";
    case kGlInt: return "GL_INT";
    case kGlUnsignedInt: return "GL_UNSIGNED_INT";
    case kGlRgba8: return "GL_RGBA8";
    case kGlRgb8: return "GL_RGB8";
    case kGlSrgb8Alpha8: return "GL_SRGB8_ALPHA8";
    case kGlRgba16f: return "GL_RGBA16F";
    case kGlRgba32f: return "GL_RGBA32F";
    case kGlRgba8i: return "GL_RGBA8I";
    case kGlRgba8ui: return "GL_RGBA8UI";
    case kGlRgba32i: return "GL_RGBA32I";
    case kGlRgba32ui: return "GL_RGBA32UI";
    case kGlDepthComponent32f: return "GL_DEPTH_COMPONENT32F";
    default: return nullptr;
  }
}

size_t frame_length(std::span<const uint8_t> received, uint32_t magic, uint64_t max_bytes,
                    std::string& error) {
  if (received.size() < kHeaderBytes) return 0;
  Reader in(received.first(kHeaderBytes));
  const uint32_t got_magic = in.u32("magic");
  const uint32_t version = in.u32("version");
  const uint64_t payload = in.u64("payload size");
  if (got_magic != magic) {
    error = "bad magic " + hex(got_magic);
  } else if (version != kProtocolVersion) {
    error = "protocol version " + std::to_string(version) + ", expected " +
            std::to_string(kProtocolVersion);
  } else if (payload > max_bytes - std::min<uint64_t>(max_bytes, kHeaderBytes)) {
    error = "header announces " + std::to_string(payload) + " payload bytes, more than the " +
            std::to_string(max_bytes) + " allowed";
  } else {
    return kHeaderBytes + static_cast<size_t>(payload);
  }
  return 0;
}

size_t max_result_bytes(const GlRenderRequest& request) {
  const int w = std::clamp(request.width, 0, kMaxImageSide);
  const int h = std::clamp(request.height, 0, kMaxImageSide);
  const size_t values = size_t(w) * size_t(h) * 4;
  return kHeaderBytes + 64 + values * (sizeof(float) + 1) + values / 4 + kStringAllowance;  // + coverage
}

}  // namespace fragcheck::reference::mesa
