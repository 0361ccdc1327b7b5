// Dynamic indexing: a uniform array read at a computed index (loadidx over its register
// range) and a local array written at one (storeidx).
// ir-must-contain: loadidx
// ir-must-contain: storeidx
precision mediump float;
uniform vec4 palette[4];
uniform int slot;
varying vec2 v_uv;
void main() {
  float weights[3];
  weights[0] = 0.0;
  weights[1] = 0.0;
  weights[2] = 0.0;
  int i = int(v_uv.x * 3.0);
  weights[i] = 1.0;
  gl_FragColor = palette[slot] * weights[int(v_uv.y * 3.0)];
}
