// pair: link_varying_not_written.frag holds the expectation
attribute vec4 position;
varying vec2 v_other;
void main() { v_other = position.xy; gl_Position = position; }
