// pair: link_uniform_precision.frag holds the expectation
attribute vec4 position;
uniform highp float scale;
void main() { gl_Position = position * scale; }
