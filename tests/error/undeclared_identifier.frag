// expect: undeclared_identifier.frag:5:26: error: 'colour' : undeclared identifier
precision mediump float;
uniform vec4 color;
void main() {
  gl_FragColor = color * colour;
}
