#version 100
// bench/phong.frag at mediump: the precision policies round its every value (docs/precision.md).
precision mediump float;
uniform vec3 light_pos;
uniform vec3 eye_pos;
uniform vec3 ka, kd, ks;
uniform vec3 light_color;
varying vec3 v_pos;
varying vec3 v_normal;
varying vec2 v_uv;
void main() {
  vec3 n = normalize(v_normal);
  vec3 l = normalize(light_pos - v_pos);
  vec3 v = normalize(eye_pos - v_pos);
  vec3 r = reflect(-l, n);
  float diffuse = max(dot(n, l), 0.0);
  float specular = pow(max(dot(r, v), 0.0), 64.0);
  gl_FragColor = vec4(ka + light_color * (kd * diffuse + ks * specular), 1.0);
}
