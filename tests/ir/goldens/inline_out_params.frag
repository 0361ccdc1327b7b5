// Inlining with out and inout parameters: copy-in for inout, copy-out in parameter order
// after the inlined scope.
// ir-must-contain: scope split {
// ir-must-contain: scope accumulate {
precision mediump float;
varying vec2 v_uv;
void split(vec2 v, out float a, out float b) {
  a = v.x * 2.0;
  b = v.y + 1.0;
}
void accumulate(inout float total, float x) {
  if (x > 0.5) return;
  total += x;
}
void main() {
  float a, b;
  split(v_uv, a, b);
  float t = a;
  accumulate(t, b);
  gl_FragColor = vec4(a, b, t, 1.0);
}
