#version 100
// texture2D in both branches of a per-pixel if/else. GLSL ES 1.00 fragment shaders have no
// explicit-LOD lookups and implicit derivatives are undefined in non-uniform control flow, so
// the cases use min filter = mag filter without mipmaps: the result does not depend on λ.
precision highp float;
uniform sampler2D s;
uniform vec2 u_off;
varying vec2 v_tc;
varying float v_sel;
void main() {
  if (v_sel < 2.0)
    gl_FragColor = texture2D(s, v_tc);
  else
    gl_FragColor = texture2D(s, v_tc + u_off);
}
