#version 100
// texture2D in a loop whose trip count differs per pixel (as es2_divergent_if.frag, the
// filters make λ immaterial): the last iteration's lookup, at v_tc + u_offs[i], is the result.
precision highp float;
uniform sampler2D s;
uniform vec2 u_offs[4];
varying vec2 v_tc;
varying float v_sel;
void main() {
  gl_FragColor = vec4(0.0);
  for (int i = 0; i < 4; ++i) {
    if (float(i) >= v_sel) break;
    gl_FragColor = texture2D(s, v_tc + u_offs[i]);
  }
}
