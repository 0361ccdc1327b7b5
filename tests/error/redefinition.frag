// expect: redefinition.frag:5:9: error: 'x' : redefinition
precision mediump float;
void main() {
  float x = 1.0;
  float x = 2.0;
  gl_FragColor = vec4(x);
}
