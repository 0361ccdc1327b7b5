// expect: syntax_error.frag:5: error: syntax error, unexpected SEMICOLON
precision mediump float;
void main() {
  vec4 c = vec4(1.0);
  gl_FragColor = c +;
}
