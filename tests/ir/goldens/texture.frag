// Texture lookups: an implicit-LOD texture2D and a biased one, each one tex op writing four
// registers.
// ir-must-contain: tex0: implicit sampler=base
// ir-must-contain: tex1: bias sampler=detail
// ir-must-contain: = sample tex0
precision mediump float;
uniform sampler2D base;
uniform sampler2D detail;
varying vec2 v_uv;
void main() {
  vec4 a = texture2D(base, v_uv);
  vec4 b = texture2D(detail, v_uv * 4.0, -1.0);
  gl_FragColor = a * b.r;
}
