#version 100
// The seed lecture's per-fragment lighting vertex shader: world-space position and normal
// travel to the fragment shader, which does the lighting.
uniform mat4 viewprojmat;
uniform mat4 worldmat;

attribute vec3 position;
attribute vec3 normal;
attribute vec2 texcoord;

varying vec3 v_worldpos;
varying vec3 v_normal;
varying vec2 v_texcoord;

void main() {
  vec4 world = worldmat * vec4(position, 1.0);
  v_worldpos = world.xyz;
  // worldmat is a rotation and uniform scale here, so it maps normals correctly.
  v_normal = (worldmat * vec4(normal, 0.0)).xyz;
  v_texcoord = texcoord;
  gl_Position = viewprojmat * world;
}
