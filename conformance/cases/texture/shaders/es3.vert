#version 300 es
// Texture conformance set (docs/texture-conformance.md): the view is a texcoord transform, so
// the fragment shaders can sample their inputs unchanged (the reference sampler then sees the
// interpreter's exact fp32 coordinates). v_tcp3 / v_tcp4 are projective coordinates (S, T, Q)
// whose projection S/Q, T/Q spans about the range v_tc does; Q varies across the quad, so the
// projected coordinate and its derivatives vary per pixel. Every varying is affine in window
// coordinates over the whole quad, so the helper pixels a quad straddling the diagonal gets
// from the other triangle's plane hold the same values as the neighbours the reference reads.
in vec4 position;
in vec2 texcoord;
uniform vec2 u_tc_scale;
uniform vec2 u_tc_offset;
uniform vec2 u_q;  // q at texcoord.x = 0 and at texcoord.x = 1
uniform vec2 u_dir_scale, u_dir_offset;  // cube directions (x, y, 1)
uniform vec2 u_layer;                    // 2D array layer coordinate at texcoord.y = 0 and 1
out vec2 v_tc;
out vec3 v_tcp3;
out vec4 v_tcp4;
out float v_sel;
out vec3 v_dir;
out vec3 v_tca;
void main() {
  v_tc = texcoord * u_tc_scale + u_tc_offset;
  float q = mix(u_q.x, u_q.y, texcoord.x);
  vec2 st = v_tc * (0.5 * (u_q.x + u_q.y));
  v_tcp3 = vec3(st, q);
  v_tcp4 = vec4(st, 0.25, q);
  // 0.5 .. 3.5 across the quad: selects branches and loop trip counts per pixel.
  v_sel = 0.5 + 3.0 * texcoord.x;
  v_dir = vec3(texcoord * u_dir_scale + u_dir_offset, 1.0);
  v_tca = vec3(v_tc, mix(u_layer.x, u_layer.y, texcoord.y));
  gl_Position = position;
}
