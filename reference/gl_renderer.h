// A GL implementation as an oracle: the scene as plain data (shader texts, vertex arrays,
// uniform values, texels, state) goes in, float and RGBA8 images and per-stage times come out.
// Backends live beside this header (mesa/ = OSMesa in a child process). Callers see only this
// interface, so an EGL surfaceless backend (Mesa 25.1 removed OSMesa) can be added without
// touching them. Nothing here includes frontend/, ir/ or interp/: an oracle that shares code
// with what it checks checks nothing.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fragcheck::reference {

/// One vertex attribute, bound by name (glGetAttribLocation after linking).
struct GlAttribute {
  std::string name;
  int components = 4;        // 1..4 floats per vertex
  std::vector<float> data;   // vertex_count * components
};

/// One uniform leaf by its GL name ("lightpos", "lights[1].color", "m[2]"). The backend asks
/// GL for the leaf's type (glGetActiveUniform) and converts: floats and matrices (column-major)
/// via glUniform*fv, int/bool/sampler via glUniform*iv, uint via glUniform*uiv.
struct GlUniform {
  std::string name;
  std::vector<double> values;
};

/// A texture bound to a unit, every level given explicitly (level 0 first), texels exactly as
/// glTexImage2D / glTexImage3D receive them (`format`/`type` describe `data`), rows with row 0
/// = t near 0 (GL's order), tightly packed (UNPACK_ALIGNMENT 1). 3D textures and 2D arrays have
/// `depth` slices per level one after the other; cube maps have depth 6, the faces in GL's
/// order (+X, -X, +Y, -Y, +Z, -Z). Targets, formats, filters, wraps and compare state are GL
/// enum values; the defaults are a 2D RGBA8 texture with LINEAR filters and REPEAT.
struct GlTexture {
  int unit = 0;
  uint32_t target = 0x0DE1;          // GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_CUBE_MAP | GL_TEXTURE_2D_ARRAY
  uint32_t internal_format = 0x1908; // GL_RGBA (unsized, ES2 style) or a sized format (GL_RGBA8, GL_RGBA16F, ...)
  uint32_t format = 0x1908;          // GL_RGBA, GL_RGB, GL_LUMINANCE, GL_RGBA_INTEGER, GL_DEPTH_COMPONENT, ...
  uint32_t type = 0x1401;            // GL_UNSIGNED_BYTE, GL_BYTE, GL_HALF_FLOAT, GL_FLOAT, GL_INT, GL_UNSIGNED_INT
  struct Level {
    int width = 0, height = 0;
    std::vector<uint8_t> data;       // width * height * depth texels in format/type's layout
    int depth = 1;
  };
  std::vector<Level> levels;
  uint32_t min_filter = 0x2601 /*GL_LINEAR*/, mag_filter = 0x2601;
  uint32_t wrap_s = 0x2901 /*GL_REPEAT*/, wrap_t = 0x2901, wrap_r = 0x2901;
  // ES 3.0 state (§3.8.7); the defaults are GL's, and a backend leaves defaults unset.
  float min_lod = -1000, max_lod = 1000;
  int base_level = 0, max_level = 1000;
  uint32_t compare_mode = 0;         // GL_NONE or GL_COMPARE_REF_TO_TEXTURE (0x884E)
  uint32_t compare_func = 0x0203;    // GL_LEQUAL
};

struct GlRenderRequest {
  std::string vertex_source, fragment_source;  // exactly as the user wrote them
  std::string vertex_name, fragment_name;      // file names, for messages
  int width = 0, height = 0;
  std::array<float, 4> clear_color{0, 0, 0, 1};
  bool depth_test = false;                     // GL_LESS, depth cleared to 1
  enum class Cull : uint8_t { kNone, kBack, kFront } cull = Cull::kNone;  // CCW is front
  // ES 3.0 filters across cube faces (§3.8.9.1); ES 2.0 leaves it undefined and desktop GL's
  // GL_TEXTURE_CUBE_MAP_SEAMLESS is off by default, so the scene says which it wants.
  bool seamless_cube = false;
  uint32_t topology = 0x0004;                  // GL_TRIANGLES, GL_TRIANGLE_STRIP or GL_TRIANGLE_FAN
  uint32_t vertex_count = 0;
  std::vector<uint32_t> indices;               // empty: glDrawArrays(0, vertex_count)
  std::vector<GlAttribute> attributes;
  std::vector<GlUniform> uniforms;
  std::vector<GlTexture> textures;
  int repeat = 1;                              // draws timed in render_ms (benchmarks), >= 1
};

struct GlRenderResult {
  bool ok = false;
  std::string error;          // compile/link log, GL error, crash signal, timeout: one message
  std::string renderer;       // GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  int width = 0, height = 0;
  std::vector<float> rgba_float;   // width*height*4, unclamped float target, row 0 = bottom
  std::vector<uint8_t> rgba8;      // width*height*4, RGBA8 target, row 0 = bottom
  std::vector<uint8_t> covered;    // width*height, 1 = a fragment was written; empty = unknown
  // Wall times in milliseconds. setup = the render's framebuffers, plus process start + context
  // when this render had to start the backend's process (the first one, or after a failure);
  // render = `repeat` draws on the RGBA8 target divided by `repeat`, finished with glFinish;
  // readback = both glReadPixels.
  double setup_ms = 0, compile_ms = 0, upload_ms = 0, render_ms = 0, readback_ms = 0;
  double total_ms = 0;             // as seen by the caller, process creation included
};

class GlRenderer {
 public:
  virtual ~GlRenderer() = default;
  /// Engine name as reports show it, e.g. "mesa-llvmpipe".
  virtual std::string name() const = 0;
  /// Never throws for a bad shader or a crashing driver: those come back as !ok with a message.
  virtual GlRenderResult render(const GlRenderRequest& request) = 0;
};

}  // namespace fragcheck::reference
