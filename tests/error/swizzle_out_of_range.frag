// expect: swizzle_out_of_range.frag:5:30: error: vector swizzle selection out of range
precision mediump float;
varying vec2 v_uv;
void main() {
  gl_FragColor = vec4(v_uv.xyz, 1.0);
}
