#version 100
// Gouraud shading: the same Phong model as examples/phong, evaluated once per vertex; the
// rasterizer interpolates the colour. The lecture's comparison: cheaper, and the highlight
// smears or vanishes between vertices, which the error against the analytic reference shows.
uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal_matrix;
uniform vec3 u_eye;
uniform vec3 u_ambient_light;
uniform vec3 u_light_pos;
uniform vec3 u_light_diffuse;
uniform vec3 u_light_specular;
uniform vec3 u_attenuation;
uniform vec3 u_ka, u_kd, u_ks;
uniform float u_shininess;

attribute vec3 position;
attribute vec3 normal;

varying vec3 v_colour;

void main() {
  vec4 world = u_model * vec4(position, 1.0);
  vec3 n = normalize(u_normal_matrix * normal);
  vec3 to_light = u_light_pos - world.xyz;
  float d = length(to_light);
  vec3 l = to_light / d;
  vec3 v = normalize(u_eye - world.xyz);
  float att = 1.0 / (u_attenuation.x + u_attenuation.y * d + u_attenuation.z * d * d);
  float ndotl = dot(n, l);
  vec3 colour = u_ka * u_ambient_light;
  if (ndotl > 0.0) {
    vec3 r = reflect(-l, n);
    colour += att * (u_kd * u_light_diffuse * ndotl +
                     u_ks * u_light_specular * pow(max(dot(r, v), 0.0), u_shininess));
  }
  v_colour = colour;
  gl_Position = u_view_projection * world;
}
