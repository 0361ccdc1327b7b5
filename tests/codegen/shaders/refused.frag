#version 300 es
// Functions emit-cpp cannot generate, each for its reason; `fine` is generated
// (header_emit_test.cpp).
precision highp float;
uniform sampler2D s_tex;
in vec2 v_uv;
out vec4 o_colour;

vec4 lookup(vec2 uv) { return texture(s_tex, uv); }
float kill(float x) { if (x < 0.0) discard; return x; }
vec2 varying_reader() { return v_uv * 2.0; }
void writer(vec4 c) { o_colour = c; }
float fine(float x) { return x * 3.0; }
void main() { o_colour = lookup(v_uv) + vec4(kill(1.0) + fine(varying_reader().x)); writer(o_colour); }
float coord_reader() { return gl_FragCoord.x; }
