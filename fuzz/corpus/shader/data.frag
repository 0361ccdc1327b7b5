#version 300 es
// Aggregates: arrays (dynamically indexed, read and written), structs, matrices
// (header_diff_test.cpp).
precision highp float;
precision highp int;

struct Light {
  vec3 position;
  float intensity;
  int kind;
};
struct Scene {
  Light lights[2];
  bool enabled;
};

uniform float u_weights[4];
uniform Light u_light;
uniform mat3 u_m;

float pick(float a[4], int i) { return a[i] + a[(i + 1) & 3]; }
float weights(int i) { return u_weights[i] * 2.0 + u_light.intensity; }
vec3 shade(Light l, vec3 p) { return (l.position - p) * l.intensity * float(l.kind); }
float scene_sum(Scene s, int i) {
  float r = s.enabled ? 1.0 : -1.0;
  return r * (s.lights[i].intensity + s.lights[1 - i].position.y);
}
Light make_light(vec3 p, float k) { return Light(p * 2.0, k, int(k)); }
void write_array(int i, float v, out float a[4]) {
  for (int k = 0; k < 4; ++k) a[k] = float(k);
  a[i] = v;
}
vec3 matrix_ops(mat3 m, vec3 v) { return m * v + v * m + (m * transpose(m))[1] + u_m[2]; }
mat2 matrix_math(mat2 a, mat2 b) { return a * b + matrixCompMult(a, b) - inverse(a + mat2(3.0)) * determinant(b); }
mat2x3 outer(vec3 c, vec2 r) { return outerProduct(c, r); }
float vec_index(vec4 v, int i) { vec4 w = v; w[i & 3] = 7.0; return w[i & 3] + w.x + v[i]; }
float const_table(int i) {
  const float table[5] = float[5](1.5, 2.5, 3.5, 4.5, 5.5);
  return table[i];
}
float g_scale = 2.0;
int g_calls;
float scaled(float x) {
  g_scale += 1.0;  // globals start from their initializers on every call
  g_calls += 1;
  return x * g_scale + float(g_calls);
}
