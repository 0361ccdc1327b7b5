#version 100
// Full Phong with one point light: I = ka Ia + att (kd Id max(N.L, 0) + ks Is max(R.V, 0)^n),
// the specular term only where the light reaches the front of the surface (N.L > 0).
// highp throughout: the numbers are checked against a double-precision oracle.
precision highp float;

uniform vec3 u_eye;
uniform vec3 u_ambient_light;  // Ia
uniform vec3 u_light_pos;
uniform vec3 u_light_diffuse;  // Id
uniform vec3 u_light_specular; // Is
uniform vec3 u_attenuation;    // c1, c2, c3
uniform vec3 u_ka, u_kd, u_ks;
uniform float u_shininess;

varying vec3 v_worldpos;
varying vec3 v_normal;

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_light = u_light_pos - v_worldpos;
  float d = length(to_light);
  vec3 l = to_light / d;
  vec3 v = normalize(u_eye - v_worldpos);
  float att = 1.0 / (u_attenuation.x + u_attenuation.y * d + u_attenuation.z * d * d);
  float ndotl = dot(n, l);
  vec3 colour = u_ka * u_ambient_light;
  if (ndotl > 0.0) {
    vec3 r = reflect(-l, n);
    vec3 diffuse = u_kd * u_light_diffuse * ndotl;
    vec3 specular = u_ks * u_light_specular * pow(max(dot(r, v), 0.0), u_shininess);
    colour += att * (diffuse + specular);
  }
  gl_FragColor = vec4(colour, 1.0);
}
