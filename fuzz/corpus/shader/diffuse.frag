#version 100
// The seed lecture's per-fragment diffuse shader: phongdiffuse = max(n.l, 0) * Sd * Md, with
// the material's diffuse colour Md read from the texture.
precision mediump float;

uniform vec3 lightpos;   // world space
uniform vec3 Sd;         // light's diffuse colour
uniform sampler2D s_tex0;

varying vec3 v_worldpos;
varying vec3 v_normal;
varying vec2 v_texcoord;

vec3 phongdiffuse(vec3 n, vec3 l, vec3 sd, vec3 md) {
  return max(dot(n, l), 0.0) * sd * md;
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 l = normalize(lightpos - v_worldpos);
  vec3 md = texture2D(s_tex0, v_texcoord).rgb;
  gl_FragColor = vec4(phongdiffuse(n, l, Sd, md), 1.0);
}
