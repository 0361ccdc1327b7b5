// expect: int_float_mix.frag:4:15: error: '*' : wrong operand types
precision mediump float;
void main() {
  float x = 2 * 0.5;
  gl_FragColor = vec4(x);
}
