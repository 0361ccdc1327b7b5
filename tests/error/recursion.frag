// expect: recursion.frag:4:20: error: recursive call of countdown
precision mediump float;
float countdown(float x) {
  return x > 0.0 ? countdown(x - 1.0) : 0.0;
}
void main() { gl_FragColor = vec4(countdown(3.0)); }
