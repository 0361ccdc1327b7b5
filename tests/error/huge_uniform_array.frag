// expect: huge_uniform_array.frag:3:14: error: array of 50000000 elements is too large
precision mediump float;
uniform vec4 palette[50000000];
void main() { gl_FragColor = palette[7]; }
