#version 300 es
precision highp float;
uniform highp sampler2D s;
in vec2 v_tc;
out vec4 o_color;
void main() { o_color = textureOffset(s, v_tc, ivec2(3, -2)); }
