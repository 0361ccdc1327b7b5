#version 100
precision highp float;
uniform sampler2D s;
uniform float u_bias;
varying vec2 v_tc;
void main() { gl_FragColor = texture2D(s, v_tc, u_bias); }
