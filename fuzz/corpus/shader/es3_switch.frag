#version 300 es
precision highp float;
uniform int sel;
uniform sampler2D tex;
out vec4 color;
int f(inout int x) { x += 1; return x * 2; }
void main() {
  vec4 c = vec4(0.0);
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    switch (sel + i) {
      case 0: c.r += 0.25; break;
      case 1: c.g += texture(tex, vec2(0.5)).g; // fall through
      case 2: if (f(k) > 2) continue; break;
      default: c.b = dFdx(gl_FragCoord.x);
    }
  }
  uint u = uint(k) << 3u;
  color = c + vec4(float(u) * 0.01, ivec2(gl_FragCoord.xy).x, 0.0, 1.0);
}
