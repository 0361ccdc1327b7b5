#version 300 es
// pair: link_interpolation_differs.frag holds the expectation
in vec4 position;
flat out vec3 v_color;
void main() { v_color = position.xyz; gl_Position = position; }
