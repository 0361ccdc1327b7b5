// expect: link_function_without_body.frag:4:30: error: function lighting is called but has no definition
precision mediump float;
vec4 lighting();
void main() { gl_FragColor = lighting() * 0.5; }
