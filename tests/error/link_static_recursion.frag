// expect: link_static_recursion.frag:4:7: error: Recursion detected
precision mediump float;
float down(float x);
float up(float x) { return down(x) + 1.0; }
float down(float x) { return up(x) - 1.0; }
// GLSL ES forbids static recursion even in code that never runs.
void main() { if (false) gl_FragColor = vec4(up(1.0)); else gl_FragColor = vec4(0.0); }
