#version 100
// Phong at mediump with shininess 10,000 (examples/stability/README.md): pow(r.v, 10000) turns
// binary16's step just below 1 (2^-11) into a factor of e^-4.9, so the highlight is wrong
// wherever r.v is within a few steps of 1.
precision mediump float;

uniform vec3 u_eye;
uniform vec3 u_light_pos;
uniform vec3 u_kd, u_ks;
uniform float u_shininess;

varying vec3 v_worldpos;
varying vec3 v_normal;

void main() {
  vec3 n = normalize(v_normal);
  vec3 l = normalize(u_light_pos - v_worldpos);
  vec3 v = normalize(u_eye - v_worldpos);
  float ndotl = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float rv = max(dot(r, v), 0.0);
  float spec = ndotl > 0.0 ? pow(rv, u_shininess) : 0.0;
  gl_FragColor = vec4(u_kd * ndotl + u_ks * spec, 1.0);
}
