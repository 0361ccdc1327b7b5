// expect: link_uniform_precision.frag:3:23: error: uniform 'scale' is declared with different precisions in the two stages
precision mediump float;
uniform mediump float scale;
void main() { gl_FragColor = vec4(scale); }
