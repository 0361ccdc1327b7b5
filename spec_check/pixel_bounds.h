// Per-pixel bounds for a scene: for every pixel, the RGBA8 values a conforming implementation
// may write there, from interval evaluation of both stages under the GLSL ES precision tables
// (interval_evaluator.h). docs/precision.md, "Judging against the spec", says what is modelled
// and what fragcheck assumes where the specs give no number (interpolation, rasterization).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace fragcheck::spec_check {

enum class PixelStatus : uint8_t {
  kNotCovered,  // the interpreter wrote no fragment there
  kEdge,        // next to a pixel no fragment covers: another rasterizer may or may not cover it
  kBounded,     // lo..hi hold the allowed RGBA8 values
  kUnbounded,   // the bounds blew up (reasons[reason] says why)
};

struct PixelBounds {
  int width = 0, height = 0;
  int channels = 4;  // colour components the shader writes (judged ones)
  std::vector<PixelStatus> status;  // width*height, row 0 = bottom
  std::vector<uint8_t> lo, hi;      // width*height*4: allowed RGBA8 range per channel
  std::vector<uint16_t> reason;     // width*height: for kUnbounded, an index into reasons
  std::vector<std::string> reasons; // "phong.frag:12: fdiv", "dFdx at ...", ...
  double evaluate_ms = 0;

  size_t count(PixelStatus s) const;
};

/// Evaluates the scene's stages on intervals at every pixel the interpreter covers (the same
/// fragment inputs and coverage: the interpreter draws once to record them). The scene's
/// --precision is ignored: the bounds are the specification's, whatever policy an engine ran.
/// False with `error` when the scene cannot be prepared or drawn, or has no RGBA8 colour output.
bool compute_pixel_bounds(const scene::Scene& scene, int threads, PixelBounds* out, std::string* error);

}  // namespace fragcheck::spec_check
