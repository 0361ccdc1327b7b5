// expect: dfdx_in_vertex.vert:4:28: error: 'dFdx' : no matching overloaded function found
attribute vec4 position;
void main() {
  gl_Position = position * dFdx(position.x);
}
