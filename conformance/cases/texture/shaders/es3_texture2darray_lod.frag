#version 300 es
precision highp float;
uniform highp sampler2DArray s;
uniform float u_lod;
in vec3 v_tca;
out vec4 o_color;
void main() { o_color = textureLod(s, v_tca, u_lod); }
