// expect: huge_array.frag:4:9: error: array of 100000000 elements is too large
precision mediump float;
void main() {
  float a[100000000];
  a[0] = 1.0;
  gl_FragColor = vec4(a[0]);
}
