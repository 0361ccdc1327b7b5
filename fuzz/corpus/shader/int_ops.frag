#version 300 es
// Integer op families and their edge cases (division by zero, INT_MIN / -1, shifts >= 32,
// conversions out of range) for header_diff_test.cpp.
precision highp float;
precision highp int;

int sdiv(int a, int b) { return a / b; }
int smod(int a, int b) { return a % b; }
uint udiv(uint a, uint b) { return a / b; }
uint umod(uint a, uint b) { return a % b; }
ivec4 iarith(ivec4 a, ivec4 b) { return a + b * a - -b + abs(a) * sign(b) + min(a, b) - max(a, b) + clamp(a, -3, 7); }
uvec3 uarith(uvec3 a, uvec3 b) { return a * b + a - b + min(a, b) + max(a, b) + clamp(a, 2u, 9u); }
int shifts(int a, int n) { return (a << n) ^ (a >> n) ^ (a << (n & 31)) ^ (a >> 33); }
uint ushifts(uint a, uint n) { return (a << n) | (a >> n) | (a >> 40u); }
uvec2 bitwise(uvec2 a, uvec2 b) { return (a & b) | (a ^ ~b); }
ivec2 conversions(vec2 f) { return ivec2(f) + ivec2(uvec2(f)); }
vec4 to_float(ivec2 i, uvec2 u) { return vec4(vec2(i), vec2(u)); }
bvec4 compare(ivec2 a, uvec2 b) { return bvec4(a.x < a.y, a.x >= a.y, b.x <= b.y, b.x != b.y); }
bool logic(bool a, bool b, bool c) { return (a && b) || (b ^^ c) || !(a == c); }
float from_bool(bvec2 b) { return float(b.x) + float(int(b.y)) * 2.0 + float(uint(b.x)); }
