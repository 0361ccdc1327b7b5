#version 300 es
// The fp64 policy: the module is marked binary64 (every float register in binary64 when it
// runs), no rounding ops are inserted, and the float arithmetic on constants is not folded in
// binary32 (a + 1.0 - a of the constant 2^24 stays two ops); the int arithmetic still folds.
// ir-precision: fp64
// ir-must-contain: float registers in binary64 (fp64)
// ir-must-contain: fadd
// ir-must-contain: fsub
precision highp float;
layout(location = 0) out vec4 o;
void main() {
  float a = 16777216.0;
  int k = 3 * 7;
  o = vec4((a + 1.0) - a, float(k), 0.0, 1.0);
}
