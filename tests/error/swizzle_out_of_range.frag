// expect: swizzle_out_of_range.frag:5:28: error: 'xyz' : vector swizzle selection out of range
precision mediump float;
varying vec2 v_uv;
void main() {
  gl_FragColor = vec4(v_uv.xyz, 1.0);
}
