// expect: link_varying_type.frag:3:14: error: varying 'v_normal' has type vec3 in the vertex shader and vec4 in the fragment shader
precision mediump float;
varying vec4 v_normal;
void main() { gl_FragColor = v_normal; }
