// The timed draw shared by the interpreter and cpp-engine benchmarks: the bench/ scene (quad,
// uniforms, 256x256 texture, mip chain for the trilinear shader) drawn at 1024x1024, so the
// two engines' rows differ only in RenderState::kernels.
#pragma once

#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "bench/bench_scene.h"
#include "frontend/frontend.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace fragcheck::bench {

/// quad.vert + `fs_name` built into a program; on failure the benchmark is skipped with the
/// diagnostics.
inline std::optional<interp::Program> bench_program(benchmark::State& state, const char* fs_name,
                                                    ir::PrecisionPolicy precision = ir::PrecisionPolicy::kFp32,
                                                    ir::UbPolicy ub = ir::UbPolicy::kOff) {
  frontend::CompileOptions options;
  options.precision = precision;
  options.ub = ub;
  frontend::BuildResult b = frontend::build_program({read_bench_file("quad.vert"), "quad.vert"},
                                                    {read_bench_file(fs_name), fs_name}, options);
  if (!b.ok()) {
    state.SkipWithError(format_diagnostics(b.diagnostics).c_str());
    return std::nullopt;
  }
  return interp::Program(std::move(b.vertex), std::move(b.fragment));
}

/// The bench texture: LINEAR, or LINEAR_MIPMAP_LINEAR with its generated chain (bench_mipmapped).
inline texture::Texture bench_texture(const char* fs_name) {
  std::vector<uint8_t> texels = bench_texels();
  texture::Texture t = texture::Texture::from_unorm8(256, 256, 4, texels.data());
  t.sampler.min_filter = texture::Filter::kLinear;
  if (bench_mipmapped(fs_name)) {
    for (const texture::MipImage8& m : texture::generate_mipmaps(texels.data(), 256, 256))
      t.add_level_unorm8(m.width, m.height, m.rgba8.data());
    t.sampler.min_filter = texture::Filter::kLinearMipmapLinear;
  }
  t.sampler.mag_filter = texture::Filter::kLinear;
  return t;
}

/// Times draws of the scene with `fs_name` on `threads` threads; `kernels` set runs the
/// compiled stages, built (or found in the cache) by an untimed first draw.
inline void time_draws(benchmark::State& state, const char* fs_name, int threads,
                       const interp::KernelProvider* kernels,
                       ir::PrecisionPolicy precision = ir::PrecisionPolicy::kFp32,
                       ir::UbPolicy ub = ir::UbPolicy::kOff) {
  std::optional<interp::Program> prog = bench_program(state, fs_name, precision, ub);
  if (!prog) return;
  interp::UniformStore u(*prog);
  for (const BenchUniform& x : bench_uniforms()) u.set(x.name, x.values);
  texture::Texture tex = bench_texture(fs_name);
  interp::DrawCall call;
  call.uniforms = &u;
  call.textures[0] = &tex;
  call.attribs = bench_attributes();
  call.indices = bench_indices();
  call.count = 6;
  interp::Framebuffer fb(1024, 1024);
  interp::RenderState rs;
  rs.threads = threads;
  rs.kernels = kernels;
  if (kernels) {
    interp::DrawResult warm = interp::draw(*prog, call, rs, fb);
    if (!warm.ok) {
      state.SkipWithError(format_diagnostics(warm.diagnostics).c_str());
      return;
    }
  }
  for (auto _ : state) {
    interp::DrawResult r = interp::draw(*prog, call, rs, fb);
    if (!r.ok) {
      state.SkipWithError(format_diagnostics(r.diagnostics).c_str());
      return;
    }
    benchmark::DoNotOptimize(fb.color[0].data());
  }
  state.counters["Mpix/s"] =
      benchmark::Counter(double(state.iterations()) * 1024 * 1024 / 1e6, benchmark::Counter::kIsRate);
}

}  // namespace fragcheck::bench
