// expect: dfdx_without_extension.frag:4:35: error: 'dFdx' : required extension not requested: GL_OES_standard_derivatives
precision mediump float;
varying vec2 v_uv;
void main() { gl_FragColor = vec4(dFdx(v_uv.x), 0.0, 0.0, 1.0); }
