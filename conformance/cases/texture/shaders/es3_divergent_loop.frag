#version 300 es
// A lookup in a loop whose trip count differs per pixel (1 to 4 iterations as v_sel grows):
// each iteration overwrites the colour with a lookup at another explicit LOD, so a pixel's
// result is the lookup of its last iteration.
precision highp float;
uniform highp sampler2D s;
uniform float u_lods[4];
in vec2 v_tc;
in float v_sel;
out vec4 o_color;
void main() {
  o_color = vec4(0.0);
  for (int i = 0; i < 4; ++i) {
    if (float(i) >= v_sel) break;
    o_color = textureLod(s, v_tc, u_lods[i]);
  }
}
