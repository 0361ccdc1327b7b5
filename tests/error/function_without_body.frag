// expect: function_without_body.frag:5:30: error: function shade is called but has no definition
precision mediump float;
varying vec2 v_uv;
vec4 shade(vec2 uv);
void main() { gl_FragColor = shade(v_uv); }
