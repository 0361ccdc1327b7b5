#version 300 es
precision highp float;
uniform highp sampler2D s;
in vec4 v_tcp4;
out vec4 o_color;
void main() { o_color = textureProj(s, v_tcp4); }
