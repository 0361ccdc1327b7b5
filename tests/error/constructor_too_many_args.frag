// expect: constructor_too_many_args.frag:3: error: 'constructor' : too many arguments
precision mediump float;
void main() { gl_FragColor = vec4(1.0, 2.0, 3.0, 4.0, 5.0); }
