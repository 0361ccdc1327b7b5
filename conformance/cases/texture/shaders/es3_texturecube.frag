#version 300 es
precision highp float;
uniform highp samplerCube s;
in vec3 v_dir;
out vec4 o_color;
void main() { o_color = texture(s, v_dir); }
