#version 300 es
// The fp16 policy (ir/passes/lower_precision.cpp): the mediump uniform and input are read
// through rounded copies, the constant 0.1 is rounded in the mediump multiply, the mediump
// results are rounded, the highp ones are not, and the mediump int wraps at 16 bits.
// ir-precision: fp16
// ir-must-contain: fquant16 u
// ir-must-contain: 0.0999755859
// ir-must-contain: swrap
precision mediump float;
precision mediump int;
uniform float u;
uniform highp float h;
uniform int k;
in vec2 v;
layout(location = 0) out highp vec4 o;
void main() {
  float m = u * 0.1 + v.x;
  highp float w = h * h;
  int n = k * 300;
  o = vec4(m, w, float(n), v.y);
}
