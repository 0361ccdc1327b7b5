// expect: constant_index_out_of_range.frag:6:28: error: '[' : array index out of range '4'
precision mediump float;
uniform vec4 colors[4];
void main() {
  vec4 c = colors[0];
  gl_FragColor = c + colors[4];
}
