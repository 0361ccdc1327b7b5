#version 300 es
precision highp float;
uniform highp sampler2D s;
uniform float u_lod;
in vec2 v_tc;
out vec4 o_color;
void main() { o_color = textureLod(s, v_tc, u_lod); }
