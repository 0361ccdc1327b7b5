// expect: link_varying_not_written.frag:3:14: error: varying 'v_uv' is used by the fragment shader but not declared by the vertex shader
precision mediump float;
varying vec2 v_uv;
void main() { gl_FragColor = vec4(v_uv, 0.0, 1.0); }
