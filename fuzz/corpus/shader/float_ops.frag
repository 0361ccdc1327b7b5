#version 300 es
// Float op families for the header-vs-interpreter tests (header_diff_test.cpp).
precision highp float;

float arith(float a, float b) { return (a + b) * (a - b) / (b + 0.5) - -a; }
vec4 common_fns(vec4 x, vec4 y) {
  return abs(x) + sign(y) * floor(x) - ceil(y) + fract(x) * trunc(y) + round(x) - roundEven(y) +
         min(x, y) * max(x, y) + clamp(x, -1.0, 1.0) + mod(x, y) + step(y, x) + smoothstep(0.0, 1.0, x) +
         mix(x, y, 0.25);
}
vec3 transcendental(vec3 x) {
  return sqrt(abs(x)) + inversesqrt(abs(x) + 1.0) + exp(x * 0.1) + exp2(x * 0.1) + log(abs(x) + 1.0) +
         log2(abs(x) + 2.0) + pow(abs(x), vec3(1.5)) + sin(x) + cos(x) + tan(x * 0.1);
}
vec4 inverse_trig(vec4 x) {
  vec4 c = clamp(x, -1.0, 1.0);
  return asin(c) + acos(c) + atan(x) + atan(x, c + 2.0) + sinh(c) + cosh(c) + tanh(x) + asinh(x) +
         acosh(abs(x) + 1.0) + atanh(c * 0.5) + radians(x) + degrees(c);
}
bvec4 classify(vec4 x, vec4 y) {
  return bvec4(isnan(x.x) || isinf(y.x), lessThan(x, y).y, greaterThanEqual(x, y).z, x.w != y.w);
}
vec3 geometry(vec3 a, vec3 b) {
  return normalize(a + 1e-3) * length(b) + cross(a, b) + reflect(a, normalize(b + 0.5)) +
         refract(normalize(a + 0.25), normalize(b + 0.5), 0.7) + faceforward(a, b, a) + distance(a, b) + dot(a, b);
}
float derivative(float x) { return x + dFdx(x) * 5.0 + fwidth(x); }
uint packing(vec4 v) { return packUnorm2x16(v.xy) ^ packSnorm2x16(v.zw) ^ packHalf2x16(v.xz); }
vec2 unpacking(uint u) { return unpackHalf2x16(u) + unpackSnorm2x16(u) + unpackUnorm2x16(u); }
vec4 bits(vec4 x) { return intBitsToFloat(floatBitsToInt(x) ^ ivec4(1)) + uintBitsToFloat(floatBitsToUint(x) & uvec4(0xffff0000u)); }
