// Constant folding: glslang folds literal expressions itself, so the constants here reach
// fragcheck's folder through an inlined parameter and a local: sq(3.0) + 0.5 becomes 9.5,
// and the `if` on the folded comparison keeps only the branch taken.
// ir-must-contain: 9.5
// ir-must-not-contain: if %
// ir-must-not-contain: fmul 3.0, 3.0
precision mediump float;
uniform vec4 tint;
float sq(float x) { return x * x; }
void main() {
  float k = sq(3.0) + 0.5;
  vec4 c = tint;
  if (k > 9.0) c = c * k;
  else c = vec4(0.0);
  gl_FragColor = c;
}
