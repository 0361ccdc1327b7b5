#version 100
// A full-screen quad with texture coordinates over [0, 1].
attribute vec4 position;
attribute vec2 texcoord;
varying vec2 v_uv;
void main() { v_uv = texcoord; gl_Position = position; }
