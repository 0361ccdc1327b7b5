// Structured control flow: if/else, a for loop with continue and break, discard, and an early
// return from main.
// ir-must-contain: loop {
// ir-must-contain: } continuing {
// ir-must-contain: break
// ir-must-contain: continue
// ir-must-contain: discard
// ir-must-contain: return
// ir-must-contain: } else {
precision mediump float;
uniform int count;
varying vec2 v_uv;
void main() {
  if (v_uv.x < 0.1) discard;
  float sum = 0.0;
  for (int i = 0; i < 8; i++) {
    if (i == 2) continue;
    if (i >= count) break;
    sum += v_uv.y;
  }
  if (sum > 4.0) {
    gl_FragColor = vec4(1.0);
    return;
  } else {
    sum = sum * 0.25;
  }
  gl_FragColor = vec4(sum);
}
