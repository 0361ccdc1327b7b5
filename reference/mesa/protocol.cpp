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

constexpr uint64_t kMaxPixels = uint64_t{1} << 24;  // 4096 x 4096
constexpr uint64_t kMaxVertices = uint64_t{1} << 24;
constexpr int kMaxTextureUnits = 32;  // GL ES 3.0 minimum is 32 combined
constexpr int kMaxRepeat = 1'000'000;
constexpr size_t kStringAllowance = size_t{4} << 20;  // renderer string, error and info logs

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
    out.u32(t.min_filter);
    out.u32(t.mag_filter);
    out.u32(t.wrap_s);
    out.u32(t.wrap_t);
    out.u32(static_cast<uint32_t>(t.levels.size()));
    for (const GlTexture::Level& level : t.levels) {
      out.i32(level.width);
      out.i32(level.height);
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
  r.textures.resize(in.count("textures", 4 * 6));
  for (GlTexture& t : r.textures) {
    t.unit = in.i32("texture unit");
    t.min_filter = in.u32("min filter");
    t.mag_filter = in.u32("mag filter");
    t.wrap_s = in.u32("wrap s");
    t.wrap_t = in.u32("wrap t");
    t.levels.resize(in.count("texture levels", 4 * 3));
    for (GlTexture::Level& level : t.levels) {
      level.width = in.i32("level width");
      level.height = in.i32("level height");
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
    if (!units.insert(t.unit).second) return what + ": unit used twice";
    if (t.levels.empty()) return what + ": no levels";
    if (t.levels.size() > 15) return what + ": more than 15 levels";
    for (size_t l = 0; l < t.levels.size(); ++l) {
      const GlTexture::Level& level = t.levels[l];
      if (level.width < 1 || level.height < 1 || level.width > kMaxImageSide ||
          level.height > kMaxImageSide) {
        return what + ": level " + std::to_string(l) + " size " + std::to_string(level.width) +
               "x" + std::to_string(level.height) + " out of range";
      }
      const uint64_t expected = uint64_t(level.width) * uint64_t(level.height) * 4;
      if (level.data.size() != expected) {
        return what + ": level " + std::to_string(l) + " has " +
               std::to_string(level.data.size()) + " bytes, expected " + std::to_string(expected);
      }
    }
    if (!is_min_filter(t.min_filter)) return what + ": bad min filter " + hex(t.min_filter);
    if (t.mag_filter != kGlNearest && t.mag_filter != kGlLinear) {
      return what + ": bad mag filter " + hex(t.mag_filter);
    }
    if (!is_wrap(t.wrap_s) || !is_wrap(t.wrap_t)) {
      return what + ": bad wrap mode " + hex(is_wrap(t.wrap_s) ? t.wrap_t : t.wrap_s);
    }
  }
  return {};
}

size_t max_result_bytes(const GlRenderRequest& request) {
  const int w = std::clamp(request.width, 0, kMaxImageSide);
  const int h = std::clamp(request.height, 0, kMaxImageSide);
  const size_t values = size_t(w) * size_t(h) * 4;
  return kHeaderBytes + 64 + values * (sizeof(float) + 1) + values / 4 + kStringAllowance;  // + coverage
}

}  // namespace fragcheck::reference::mesa
