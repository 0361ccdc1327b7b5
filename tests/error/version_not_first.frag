// expect: version_not_first.frag:2:1: error: statement must appear first in es-profile shader
#version 300 es
precision mediump float;
out vec4 color;
void main() { color = vec4(1.0); }
