#version 300 es
// expect: es300_outputs_without_location.frag:5:10: error: all must have location qualifiers ('normal' has none)
precision mediump float;
layout(location = 0) out vec4 albedo;
out vec4 normal;
void main() { albedo = vec4(1.0); normal = vec4(0.0, 0.0, 1.0, 1.0); }
