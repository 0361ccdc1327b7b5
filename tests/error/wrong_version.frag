#version 200
// expect: wrong_version.frag:1:1: error: '#version 200' : version not supported
precision mediump float;
void main() { gl_FragColor = vec4(1.0); }
