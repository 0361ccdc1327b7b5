// mat4 * vec4 scalarized: sixteen multiplies and twelve adds into gl_Position.
// ir-must-contain: gl_Position.3:f
// ir-must-contain: fmul mvp.15, position.3
attribute vec4 position;
uniform mat4 mvp;
void main() {
  gl_Position = mvp * position;
}
