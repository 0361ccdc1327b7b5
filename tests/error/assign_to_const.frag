// expect: assign_to_const.frag:5:10: error: l-value required (can't modify a const)
precision mediump float;
const float kScale = 2.0;
void main() {
  kScale = 3.0;
  gl_FragColor = vec4(kScale);
}
