#version 300 es
precision highp float;
uniform highp sampler2DArray s;
in vec3 v_tca;
out vec4 o_color;
void main() { o_color = texture(s, v_tca); }
