// Drawing: vertex stage (the interpreter with lanes = vertices), primitive assembly, near-plane
// clipping, GL rasterization (top-left rule, 8 sub-pixel bits, perspective-correct varyings),
// the fragment stage on 8x8 tiles of 2x2 quads, depth test, and framebuffer writes.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "interp/framebuffer.h"
#include "interp/program.h"
#include "interp/stage_kernel.h"
#include "texture/texture.h"
#include "interp/uniforms.h"
#include "base/diagnostic.h"

namespace fragcheck::interp {

enum class Topology : uint8_t { kTriangles, kTriangleStrip, kTriangleFan };

/// Per-vertex data of one attribute. Missing components take (0, 0, 0, 1) defaults, as GL does.
struct VertexAttrib {
  std::string name;        // matched against the vertex shader's inputs
  int components = 4;      // 1..4 per vertex (matrix attributes: columns x rows)
  std::vector<float> data; // vertex_count * components; integer inputs take the value converted
};

/// Per-pixel record of what the fragment stage received, for oracles that recompute a pixel
/// from the engine's own interpolated inputs (reference/phong's mode a checks the shader's
/// arithmetic alone that way). Inputs are captured before the shader runs because the
/// interpreter reuses an input's registers after its last read.
struct FragmentCapture {
  std::vector<std::string> inputs;  // fragment shader input names; may be empty (coverage only)
  // Filled by draw(), for the fragment that last wrote each pixel:
  int width = 0, height = 0;
  std::vector<uint32_t> offsets;    // per input, its first value in a pixel's record
  uint32_t stride = 0;              // values per pixel
  std::vector<float> values;        // width*height*stride, row 0 = bottom
  std::vector<uint8_t> covered;     // width*height, 1 = a fragment wrote the pixel
  const float* at(int x, int y) const { return &values[(size_t(y) * width + x) * stride]; }
};

struct DrawCall {
  Topology topology = Topology::kTriangles;
  uint32_t first = 0;
  uint32_t count = 0;                // vertices (or indices when `indices` is non-empty)
  std::vector<uint32_t> indices;
  std::vector<VertexAttrib> attribs;
  const UniformStore* uniforms = nullptr;
  std::array<const texture::Texture*, texture::kMaxTextureUnits> textures{};  // by texture unit
  FragmentCapture* capture = nullptr;  // optional; its inputs must be read by the shader
  /// Optional: set to the framebuffer's size, 1 at each pixel where an undefined-operation
  /// check held (row 0 = bottom), for maps of where they happened.
  std::vector<uint8_t>* finding_map = nullptr;
};

/// Limits that stop hostile shaders: both raise an error naming the loop or the line.
struct Budget {
  uint64_t max_loop_iterations = 1u << 20;     // per loop entry, per batch
  uint64_t max_instructions = 1ull << 32;      // per batch of 64 lanes
};

/// The API whose texture rules apply. ES 2.0 makes non-power-of-two textures incomplete unless
/// they use CLAMP_TO_EDGE and a non-mipmapped min filter (§3.8.2); ES 3.0 and desktop GL do not.
/// Mipmap completeness (levels base..q with the halving sizes) applies in all three.
enum class Api : uint8_t { kGles2, kGles3, kDesktopGl };

/// Compiled kernels of a program's two stages (nullptr: that stage is interpreted).
struct StageKernels {
  StageKernelFn vertex = nullptr, fragment = nullptr;
};

/// Supplies compiled kernels for a program (codegen/'s host compiler, `--engine cpp`); the
/// interpreter does not know how they are made. Called once per draw; must be thread-safe.
class KernelProvider {
 public:
  virtual ~KernelProvider() = default;
  /// False with a message (an internal error naming the shader) when it cannot provide them.
  virtual bool kernels_for(const Program& program, StageKernels* out, std::string* error) const = 0;
};

struct RenderState {
  Api api = Api::kGles2;
  int viewport_x = 0, viewport_y = 0, viewport_w = -1, viewport_h = -1;  // -1: whole framebuffer
  bool depth_test = false;
  bool depth_write = true;
  enum class Cull : uint8_t { kNone, kBack, kFront } cull = Cull::kNone;
  bool front_ccw = true;
  int threads = 1;  // 0 = one per core; output is bit-identical for any count
  Budget budget;
  /// Undefined operations the program's checks found (CompileOptions::ub) fail the
  /// draw (--ub error) instead of being warnings (--ub warn).
  bool findings_fail = false;
  const KernelProvider* kernels = nullptr;  // set: run the stages as compiled kernels
};

struct RenderStats {
  double vertex_ms = 0, raster_ms = 0, fragment_ms = 0;
  uint64_t triangles = 0, fragments = 0, batches = 0;
};

struct DrawResult {
  bool ok = true;
  Diagnostics diagnostics;  // runtime errors (budget exceeded, ...), findings and warnings
  RenderStats stats;
  uint64_t findings = 0;    // undefined operations reported (one per source place and kind)
};

DrawResult draw(const Program& program, const DrawCall& call, const RenderState& state,
                Framebuffer& fb);

}  // namespace fragcheck::interp
