#version 300 es
// expect: gl_fragcolor_in_es300.frag:4:15: error: 'gl_FragColor' : undeclared identifier
precision mediump float;
void main() { gl_FragColor = vec4(1.0); }
