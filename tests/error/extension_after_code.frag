// expect: extension_after_code.frag:4:1: error: '#extension' : must occur before any non-preprocessor tokens
precision mediump float;
varying vec2 v_uv;
#extension GL_OES_standard_derivatives : enable
void main() { gl_FragColor = vec4(dFdx(v_uv.x)); }
