#version 300
// expect: version_300_without_es.frag:1:1: error: require specifying the 'es' profile
precision mediump float;
out vec4 color;
void main() { color = vec4(1.0); }
