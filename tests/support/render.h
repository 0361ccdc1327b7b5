// Test support: compile a shader pair and draw it, so tests state GLSL and check pixels.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "frontend/frontend.h"
#include "interp/framebuffer.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace fragcheck::testing {

/// A vertex shader that passes `position` (vec4) through and hands `texcoord` on as v_uv.
extern const char* const kPassthroughVS;
/// The same for GLSL ES 3.00 (in/out).
extern const char* const kPassthroughVS300;

struct RenderOutput {
  bool ok = false;
  std::string log;  // diagnostics, when !ok
  interp::Framebuffer fb;
  Diagnostics diagnostics;  // the build's and the draw's, warnings included
};

struct DrawSpec {
  int width = 8, height = 8;
  /// Triangles in NDC (x, y, z, w per vertex); empty = full-screen quad (two triangles).
  std::vector<float> positions;
  /// Per-vertex texcoords (2 per vertex) for `texcoord`; empty = derived from the quad.
  std::vector<float> texcoords;
  std::function<void(interp::UniformStore&)> uniforms;
  std::array<const texture::Texture*, texture::kMaxTextureUnits> textures{};
  int threads = 1;
  interp::RenderState state;
  std::array<float, 4> clear{0, 0, 0, 0};
  ir::PrecisionPolicy precision = ir::PrecisionPolicy::kFp32;
  ir::UbPolicy ub = ir::UbPolicy::kOff;  // checks compiled in unless off; error fails the draw
  std::vector<uint8_t>* finding_map = nullptr;  // DrawCall::finding_map
  bool optimize = true;  // CompileOptions::optimize (false: the lowering passes alone)
};

/// Build and draw. `fs` is a fragment shader; `vs` defaults to kPassthroughVS.
RenderOutput render(const std::string& fs, const DrawSpec& spec = {}, const std::string& vs = kPassthroughVS);

/// The pixel's float RGBA.
std::array<float, 4> pixel(const RenderOutput& out, int x, int y, int buffer = 0);

}  // namespace fragcheck::testing
