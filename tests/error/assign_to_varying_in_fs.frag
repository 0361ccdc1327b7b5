// expect: assign_to_varying_in_fs.frag:5:3: error: l-value required "v_uv" (can't modify shader input)
precision mediump float;
varying vec2 v_uv;
void main() {
  v_uv = vec2(0.0);
  gl_FragColor = vec4(v_uv, 0.0, 1.0);
}
