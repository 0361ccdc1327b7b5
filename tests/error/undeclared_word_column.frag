// expect: undeclared_word_column.frag:5:27: error: 'x' : undeclared identifier
precision mediump float;
uniform float xmax;
void main() {
  float m = max(xmax, 1.0+x);
  gl_FragColor = vec4(m);
}
