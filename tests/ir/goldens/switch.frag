#version 300 es
// switch with fall-through and a default (GLSL ES 3.00).
// ir-must-contain: switch mode {
// ir-must-contain: case 0, 1:
// ir-must-contain: default:
precision mediump float;
uniform int mode;
in vec2 v_uv;
out vec4 color;
void main() {
  vec4 c = vec4(0.0);
  switch (mode) {
    case 0:
    case 1:
      c.r = v_uv.x;
      break;
    case 2:
      c.g = v_uv.y;
    default:
      c.b = 1.0;
  }
  color = c;
}
