#version 300 es
precision highp float;
uniform highp sampler2D s;
uniform vec2 u_dx, u_dy;
in vec2 v_tc;
out vec4 o_color;
void main() { o_color = textureGrad(s, v_tc, u_dx, u_dy); }
