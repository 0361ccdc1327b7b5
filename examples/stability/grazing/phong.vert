#version 100
// Per-fragment Phong, vertex stage: world-space position and normal go to the fragment
// shader, which does all the lighting.
uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal_matrix;  // inverse transpose of the model matrix's upper 3x3

attribute vec3 position;
attribute vec3 normal;

varying vec3 v_worldpos;
varying vec3 v_normal;

void main() {
  vec4 world = u_model * vec4(position, 1.0);
  v_worldpos = world.xyz;
  v_normal = u_normal_matrix * normal;
  gl_Position = u_view_projection * world;
}
