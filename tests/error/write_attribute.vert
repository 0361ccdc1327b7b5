// expect: write_attribute.vert:4:3: error: l-value required "position" (can't modify shader input)
attribute vec4 position;
void main() {
  position = vec4(0.0);
  gl_Position = position;
}
