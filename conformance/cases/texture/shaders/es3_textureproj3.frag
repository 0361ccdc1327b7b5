#version 300 es
precision highp float;
uniform highp sampler2D s;
in vec3 v_tcp3;
out vec4 o_color;
void main() { o_color = textureProj(s, v_tcp3); }
