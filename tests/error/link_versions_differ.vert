// pair: link_versions_differ.frag holds the expectation
attribute vec4 position;
void main() { gl_Position = position; }
