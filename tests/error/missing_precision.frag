// expect: missing_precision.frag:3:3: error: 'float' : type requires declaration of default precision qualifier
void main() {
  float x = 0.5;
  gl_FragColor = vec4(x);
}
