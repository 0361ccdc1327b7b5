#version 300 es
// Mediump and lowp values for the header-vs-interpreter tests under the fp16 and es-min
// policies (header_diff_test.cpp): every result rounds, some overflow binary16, lowp saturates,
// mediump ints wrap.
precision mediump float;
precision mediump int;

float arith(float a, float b) { return (a * b + a) / (b - 0.3) * 100.0; }
float big(float a) { return a * a * 1000.0; }
lowp float low(lowp float a, float b) { return a * 0.7 + b; }
vec3 geometric(vec3 n, vec3 l) { return normalize(n + l) * max(dot(n, l), 0.0); }
float transcendental(float a) { return pow(abs(a) + 0.5, 2.2) + exp(a * 0.1) + sqrt(abs(a)); }
int ints(int a, int b) { return a * b * 300 + (a << 4); }
highp float mixed(float m, highp float h) { return m * h + h * 0.1; }
float loops(float a) {
  float s = 0.0;
  for (int i = 0; i < 20; ++i) s += a * float(i) * 0.37;
  return s;
}
void main() {}
