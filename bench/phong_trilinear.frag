#version 100
// Per-fragment Phong with the diffuse colour from a minified LINEAR_MIPMAP_LINEAR texture2D
// lookup: 12 repeats of the 256x256 texture over 1024 pixels is 3 texels per pixel, λ = log2 3
// = 1.585, so every lookup blends two bilinear samples (levels 1 and 2); an integer λ (x16)
// would read one level only.
precision highp float;
uniform vec3 light_pos;
uniform vec3 eye_pos;
uniform vec3 ka, ks;
uniform vec3 light_color;
uniform sampler2D tex;
varying vec3 v_pos;
varying vec3 v_normal;
varying vec2 v_uv;
void main() {
  vec3 n = normalize(v_normal);
  vec3 l = normalize(light_pos - v_pos);
  vec3 v = normalize(eye_pos - v_pos);
  vec3 r = reflect(-l, n);
  vec3 kd = texture2D(tex, v_uv * 12.0).rgb;
  float diffuse = max(dot(n, l), 0.0);
  float specular = pow(max(dot(r, v), 0.0), 64.0);
  gl_FragColor = vec4(ka + light_color * (kd * diffuse + ks * specular), 1.0);
}
