// expect: discard_in_vertex.vert:4:49: error: 'discard' : not supported in this stage: vertex
attribute vec4 position;
void main() {
  gl_Position = position; if (position.x > 2.0) discard;
}
