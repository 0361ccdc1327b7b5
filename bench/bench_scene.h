// The benchmark scene, described once as plain data so that the interpreter and Mesa draw
// exactly the same thing: a full-screen quad at 1024x1024 with position, normal and texture
// coordinate, the Phong uniforms, and a 256x256 RGBA8 texture with LINEAR filtering (for
// phong_trilinear.frag: LINEAR_MIPMAP_LINEAR with the chain from texture/mipmap.h, which
// Mesa receives level by level).
#pragma once

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "interp/renderer.h"
#include "texture/mipmap.h"
#include "reference/gl_renderer.h"

namespace fragcheck::bench {

constexpr int kSize = 1024;

inline std::string read_bench_file(const std::string& name) {
  std::ifstream in(std::string(FRAGCHECK_SOURCE_DIR) + "/bench/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct BenchUniform {
  const char* name;
  std::vector<double> values;
};

inline const std::vector<BenchUniform>& bench_uniforms() {
  static const std::vector<BenchUniform> u = {
      {"color", {0.2, 0.4, 0.6, 1.0}}, {"light_pos", {0.5, 0.8, 2.0}},      {"eye_pos", {0.0, 0.0, 3.0}},
      {"ka", {0.05, 0.05, 0.08}},      {"kd", {0.6, 0.5, 0.4}},             {"ks", {0.5, 0.5, 0.5}},
      {"light_color", {1.0, 0.95, 0.9}}, {"tex", {0}},
  };
  return u;
}

inline std::vector<interp::VertexAttrib> bench_attributes() {
  return {
      {"position", 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1}},
      {"normal", 3, {-0.6f, -0.6f, 0.5f, 0.6f, -0.6f, 0.5f, -0.6f, 0.6f, 0.5f, 0.6f, 0.6f, 0.5f}},
      {"texcoord", 2, {0, 0, 1, 0, 0, 1, 1, 1}},
  };
}

inline const std::vector<uint32_t>& bench_indices() {
  static const std::vector<uint32_t> i = {0, 1, 2, 2, 1, 3};
  return i;
}

inline std::vector<uint8_t> bench_texels() {
  std::vector<uint8_t> texels(256 * 256 * 4);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      uint8_t* p = &texels[(size_t(y) * 256 + x) * 4];
      bool odd = ((x / 16) ^ (y / 16)) & 1;
      p[0] = uint8_t(odd ? 230 : 40 + x / 2);
      p[1] = uint8_t(odd ? 120 : 90);
      p[2] = uint8_t(odd ? 40 : 200 - y / 2);
      p[3] = 255;
    }
  return texels;
}

/// Whether the shader's texture is sampled with LINEAR_MIPMAP_LINEAR and a mip chain.
inline bool bench_mipmapped(const std::string& fs_name) { return fs_name == "phong_trilinear.frag"; }

/// The same scene as a GL implementation receives it; `repeat` draws are timed.
inline reference::GlRenderRequest bench_gl_request(const char* fs_name, int repeat) {
  reference::GlRenderRequest r;
  r.vertex_source = read_bench_file("quad.vert");
  r.fragment_source = read_bench_file(fs_name);
  r.vertex_name = "quad.vert";
  r.fragment_name = fs_name;
  r.width = r.height = kSize;
  r.vertex_count = 4;
  r.indices = bench_indices();
  for (const interp::VertexAttrib& a : bench_attributes()) r.attributes.push_back({a.name, a.components, a.data});
  for (const BenchUniform& u : bench_uniforms()) r.uniforms.push_back({u.name, u.values});
  reference::GlTexture t;
  t.unit = 0;
  std::vector<uint8_t> texels = bench_texels();
  t.levels.push_back({256, 256, texels});
  if (bench_mipmapped(fs_name)) {
    for (texture::MipImage8& m : texture::generate_mipmaps(texels.data(), 256, 256))
      t.levels.push_back({m.width, m.height, std::move(m.rgba8)});
    t.min_filter = 0x2703;  // GL_LINEAR_MIPMAP_LINEAR
  }
  r.textures.push_back(t);  // LINEAR (or LINEAR_MIPMAP_LINEAR) / LINEAR / REPEAT, as the interpreter's
  r.repeat = repeat;
  return r;
}

}  // namespace fragcheck::bench
