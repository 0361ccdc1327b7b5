#version 100
// A shader library for unit testing from C++: `fragcheck emit-cpp lighting.glsl -o lighting.hpp`
// turns every function below into a C++ function over glm values (see README.md).
precision highp float;

uniform vec3 u_light_pos;       // world space
uniform vec3 u_light_diffuse;   // Id
uniform vec3 u_light_specular;  // Is
uniform vec3 u_eye;
uniform vec3 u_kd, u_ks;
uniform float u_shininess;

// The seed lecture's diffuse term: max(n.l, 0) * Sd * Md.
vec3 phongdiffuse(vec3 n, vec3 l, vec3 sd, vec3 md) {
  return max(dot(n, l), 0.0) * sd * md;
}

// Blinn's specular term ks * Is * max(n.h, 0)^shininess with h the half vector, and no
// highlight where the light is behind the surface (n.l <= 0).
vec3 blinnspecular(vec3 n, vec3 l, vec3 v, vec3 ks, vec3 is, float shininess) {
  if (dot(n, l) <= 0.0) return vec3(0.0);
  vec3 h = normalize(l + v);
  return ks * is * pow(max(dot(n, h), 0.0), shininess);
}

// Reinhard's global tone map: c / (1 + c), per channel.
vec3 reinhard(vec3 c) {
  return c / (vec3(1.0) + c);
}

// Diffuse plus Blinn specular of the one point light for surface point p with normal n.
vec3 shade(vec3 p, vec3 n) {
  vec3 nn = normalize(n);
  vec3 l = normalize(u_light_pos - p);
  vec3 v = normalize(u_eye - p);
  return phongdiffuse(nn, l, u_light_diffuse, u_kd) +
         blinnspecular(nn, l, v, u_ks, u_light_specular, u_shininess);
}

void main() {
  gl_FragColor = vec4(reinhard(shade(vec3(0.0), vec3(0.0, 0.0, 1.0))), 1.0);
}
