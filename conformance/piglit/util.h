// The pieces of piglit-util that shader_runner commands rely on, reproduced without GL:
// the fixed-function matrices `ortho` loads, the texel images of `texture rgbw` and
// `texture checkerboard` (RUNNER-NOTES A.3, A.6), and the C conversions whose x86 behaviour
// the probes depend on (A.7). Engine-free.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace fragcheck::conformance::piglit {

/// A 4x4 matrix, column-major as GL stores it.
using Mat4 = std::array<float, 16>;

Mat4 identity4();
/// glOrtho(l, r, b, t, n, f) as Mesa's _math_matrix_ortho computes it, in float.
Mat4 ortho_matrix(float l, float r, float b, float t, float n, float f);
/// a * b, summing in float in k order as Mesa's matmul4 does.
Mat4 multiply(const Mat4& a, const Mat4& b);
Mat4 transpose(const Mat4& a);
/// Gauss-Jordan in double; a singular matrix gives zeros (GL leaves its inverse undefined).
Mat4 inverse(const Mat4& a);

/// piglit_rgbw_image as RGBA8, row 0 first (t = 0): red bottom-left, green bottom-right, blue
/// top-left, white top-right, split at w/2 and h/2 (integer division), alpha 1. `keep_g` /
/// `keep_b` false drop those channels, as a GL_RG / GL_RED internal format does.
std::vector<uint8_t> rgbw_image(int w, int h, bool keep_g = true, bool keep_b = true);
/// piglit_checkerboard_texture's level image as RGBA8, row 0 first: texel (j, i) is c1 when
/// i/(h/2) + j/(w/2) is even, else c2. Needs w, h >= 2 (upstream divides by w/2 and h/2).
std::vector<uint8_t> checkerboard_image(int w, int h, const std::array<uint8_t, 4>& c1,
                                        const std::array<uint8_t, 4>& c2);

/// C's (GLubyte) cast of a floating value as x86 code performs it: truncate to int32, keep the
/// low byte; out of int32 range (and NaN) gives 0. In [0, 256) it is plain truncation.
uint8_t c_ubyte_cast(double v);
/// C's (int) cast of a float as x86 performs it: out of range (and NaN) gives INT32_MIN.
int c_int_cast(float v);

}  // namespace fragcheck::conformance::piglit
