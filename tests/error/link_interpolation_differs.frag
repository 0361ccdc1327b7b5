#version 300 es
// expect: link_interpolation_differs.frag:4:9: error: varying 'v_color' has different interpolation qualifiers
precision mediump float;
in vec3 v_color;
out vec4 color;
void main() { color = vec4(v_color, 1.0); }
