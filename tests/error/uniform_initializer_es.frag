// expect: uniform_initializer_es.frag:3:1: error: 'uniform' : cannot initialize this type of qualifier
precision mediump float;
uniform float gain = 2.0;
void main() { gl_FragColor = vec4(gain); }
