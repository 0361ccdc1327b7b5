#version 100
precision highp float;
uniform sampler2D s;
varying vec2 v_tc;
void main() { gl_FragColor = texture2D(s, v_tc); }
