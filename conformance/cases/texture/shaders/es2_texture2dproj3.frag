#version 100
precision highp float;
uniform sampler2D s;
varying vec3 v_tcp3;
void main() { gl_FragColor = texture2DProj(s, v_tcp3); }
