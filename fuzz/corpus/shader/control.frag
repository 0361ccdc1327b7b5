#version 300 es
// Control flow: if/else, loops with break/continue/return, switch with fall-through, early
// returns, nested calls with out/inout parameters (header_diff_test.cpp).
precision highp float;
precision highp int;

float branchy(float x) {
  if (x > 1.0) return x * 2.0;
  else if (x < -1.0) return -x;
  float y = x;
  if (y == 0.0) y = 42.0;
  return y + 1.0;
}
int loop_sum(int n) {
  int s = 0;
  for (int i = 0; i < 64; ++i) {
    if (i >= n) break;
    if (i % 3 == 1) continue;
    s += i * i;
  }
  return s;
}
int while_loop(int n) {
  int k = 0;
  int v = n;
  while (v > 1 && k < 200) {
    v = (v % 2 == 0) ? v / 2 : 3 * v + 1;
    ++k;
  }
  return k;
}
int do_while(int n) {
  int c = 0;
  do {
    c += 2;
    if (c > 10) continue;
    c += n & 3;
  } while (c < 40);
  return c;
}
float find_first(float a, float b) {
  for (int i = 0; i < 10; ++i) {
    float t = float(i) * a;
    if (t > b) return t;
    for (int j = 0; j < 4; ++j) {
      if (j == i) break;
      if (t + float(j) > b + 5.0) return -t;
    }
  }
  return -1.0;
}
int switcher(int x) {
  int r = 0;
  switch (x) {
    case 0: r = 10;
    case 1: r += 1; break;
    case 2:
    case 3: r = 30; break;
    default: r = -1;
    case 5: r += 5;
  }
  return r;
}
int switch_in_loop(int n) {
  int acc = 0;
  for (int i = 0; i < 8; ++i) {
    switch (i & 3) {
      case 0: continue;
      case 1: acc += n; break;
      default: acc *= 2;
    }
    acc += 1;
  }
  return acc;
}
void split(in vec2 v, out float s, out float d) {
  s = v.x + v.y;
  if (v.x > 0.0) { d = v.x - v.y; return; }
  d = 0.0;
}
float accumulate(inout float total, float x) {
  total += x;
  return total * 0.5;
}
vec3 caller(vec2 v, float t) {
  float s, d;
  split(v, s, d);
  float h = accumulate(t, s);
  return vec3(s, d, h + t);
}
void only_out(float x, out vec2 result, inout int counter) {
  result = vec2(x, -x);
  counter = counter * 2 + 1;
}
int endless(int n) {
  int i = 0;
  while (n >= 0) { i += 1; }
  return i;
}
