// Dead code elimination: the unused uniform stays in the interface marked (unused), the
// computation into `wasted` and the call whose result is dropped are gone, and so is the
// function nobody calls.
// ir-must-contain: gain : mediump float -> r
// ir-must-contain: (unused)
// ir-must-not-contain: never_called
// ir-must-not-contain: wasted
// ir-must-not-contain: fsin
precision mediump float;
uniform vec4 tint;
uniform float gain;
varying vec2 v_uv;
float never_called(float x) { return x * 42.0; }
float helper(float x) { return sin(x) * 3.0; }
void main() {
  vec4 wasted = tint * v_uv.x + vec4(helper(v_uv.y));
  gl_FragColor = tint * v_uv.y;
}
