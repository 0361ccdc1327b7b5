// pair: link_varying_type.frag holds the expectation
attribute vec4 position;
varying vec3 v_normal;
void main() { v_normal = position.xyz; gl_Position = position; }
