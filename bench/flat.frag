#version 100
// Flat colour: the cost of rasterization, interpolation setup and framebuffer writes.
precision highp float;
uniform vec4 color;
void main() { gl_FragColor = color; }
