// expect: type_mismatch.frag:4:11: error: cannot convert from ' const 3-component vector of float' to ' temp mediump float'
precision mediump float;
void main() {
  float x = vec3(1.0);
  gl_FragColor = vec4(x);
}
