// pair: link_uniform_type.frag holds the expectation
attribute vec4 position;
uniform vec4 offset;
void main() { gl_Position = position + offset; }
