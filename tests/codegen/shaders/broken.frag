#version 300 es
// A broken shader: emit-cpp must give file:line diagnostics and a non-zero exit.
precision highp float;
float f(float x) {
  return x * undeclared_thing;
}
