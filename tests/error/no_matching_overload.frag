// expect: no_matching_overload.frag:4:30: error: 'tint' : no matching overloaded function found
precision mediump float;
vec4 tint(vec4 c, float k) { return c * k; }
void main() { gl_FragColor = tint(vec4(1.0)); }
