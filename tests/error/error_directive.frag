// expect: error_directive.frag:3:1: error: '#error' : this shader needs a light count
precision mediump float;
#error this shader needs a light count
void main() { gl_FragColor = vec4(1.0); }
