// expect: missing_main.frag:1: error: Missing entry point
precision mediump float;
vec4 shade() { return vec4(1.0); }
