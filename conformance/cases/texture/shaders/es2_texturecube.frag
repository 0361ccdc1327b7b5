#version 100
precision highp float;
uniform samplerCube s;
varying vec3 v_dir;
void main() { gl_FragColor = textureCube(s, v_dir); }
