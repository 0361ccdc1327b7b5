// expect: missing_return_value.frag:4:3: error: 'return' : non-void function must return a value
precision mediump float;
float half_of(float x) {
  return;
}
void main() { gl_FragColor = vec4(half_of(1.0)); }
