// The --ub checks (ir/passes/ub_checks.cpp): pow's two domain checks on the user's call, the
// frontend's clamp argument check, overflow as one fused checknewinf per arithmetic op, and
// the shadow of a variable read before it is always written.
// ir-ub: warn
// ir-must-contain: "pow(x, y) with x < 0"
// ir-must-contain: "clamp(x, minVal, maxVal) with minVal > maxVal"
// ir-must-contain: checknewinf
// ir-must-contain: "a read of 's' before anything was written to it"
precision mediump float;
varying vec2 v;
void main() {
  float s;
  if (v.x > 0.5) s = 2.0;
  float p = pow(v.y - 0.5, 2.0) * s;
  gl_FragColor = vec4(p, clamp(v.x, 0.2, v.y), 0.0, 1.0);
}
