// expect: link_uniform_type.frag:3:14: error: uniform 'offset' has type vec4 in the vertex shader and vec3 in the fragment shader
precision mediump float;
uniform vec3 offset;
void main() { gl_FragColor = vec4(offset, 1.0); }
