#version 300 es
// expect: link_versions_differ.frag:1:1: error: vertex and fragment shaders use different GLSL versions (100 and 300)
precision mediump float;
out vec4 color;
void main() { color = vec4(1.0); }
