// pair: link_function_without_body.frag holds the expectation
attribute vec4 position;
void main() { gl_Position = position; }
