// expect: break_outside_loop.frag:4: error: break statement only allowed in switch and loops
precision mediump float;
void main() {
  gl_FragColor = vec4(1.0); break;
}
