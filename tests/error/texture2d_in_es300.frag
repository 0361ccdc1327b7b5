#version 300 es
// expect: texture2d_in_es300.frag:7:23: error: 'texture2D' : no matching overloaded function found
precision mediump float;
uniform sampler2D tex;
in vec2 v_uv;
out vec4 color;
void main() { color = texture2D(tex, v_uv); }
