#version 100
precision highp float;
uniform sampler2D s;
varying vec4 v_tcp4;
void main() { gl_FragColor = texture2DProj(s, v_tcp4); }
