#version 100
// Phong at mediump (examples/stability/README.md): every value in binary16 on a phone, with
// the scene's stiff generators setting up the case.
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
  float spec = ndotl > 0.0 ? pow(max(dot(r, v), 0.0), u_shininess) : 0.0;
  gl_FragColor = vec4(u_kd * ndotl + u_ks * spec, 1.0);
}
