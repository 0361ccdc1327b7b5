// expect: missing_main.frag: error: Missing entry point
precision mediump float;
vec4 shade() { return vec4(1.0); }
