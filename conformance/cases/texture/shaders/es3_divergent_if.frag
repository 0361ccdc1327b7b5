#version 300 es
// Lookups in both branches of a per-pixel if/else. Implicit derivatives are undefined in
// non-uniform control flow (GLSL ES 3.00 §8.9), so both branches give the LOD explicitly.
precision highp float;
uniform highp sampler2D s;
uniform float u_lod;
uniform vec2 u_dx, u_dy;
in vec2 v_tc;
in float v_sel;
out vec4 o_color;
void main() {
  if (v_sel < 2.0)
    o_color = textureLod(s, v_tc, u_lod);
  else
    o_color = textureGrad(s, v_tc, u_dx, u_dy);
}
