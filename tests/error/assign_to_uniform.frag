// expect: assign_to_uniform.frag:5:3: error: l-value required "tint" (can't modify a uniform)
precision mediump float;
uniform vec4 tint;
void main() {
  tint = vec4(0.0);
  gl_FragColor = tint;
}
