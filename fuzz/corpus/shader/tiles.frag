#version 100
// A texture tiled u_tiles times across the screen at mediump (examples/stability/README.md):
// far from the origin of the texture space, binary16 cannot hold the fraction within a tile
// (its step at 2048 is 2), so every pixel of a tile samples the same texel.
precision mediump float;
uniform sampler2D s_tex0;
uniform float u_tiles;
uniform float u_origin;
varying vec2 v_uv;
void main() {
  vec2 uv = v_uv * u_tiles + u_origin;
  gl_FragColor = texture2D(s_tex0, fract(uv));
}
