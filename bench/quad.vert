#version 100
// Full-screen quad for the benchmark: world position, normal and texture coordinate per vertex.
attribute vec4 position;
attribute vec3 normal;
attribute vec2 texcoord;
varying vec3 v_pos;
varying vec3 v_normal;
varying vec2 v_uv;
void main() {
  v_pos = position.xyz;
  v_normal = normal;
  v_uv = texcoord;
  gl_Position = position;
}
