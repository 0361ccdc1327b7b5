// pair: link_static_recursion.frag holds the expectation
attribute vec4 position;
void main() { gl_Position = position; }
