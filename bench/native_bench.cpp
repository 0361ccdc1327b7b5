// The same per-fragment Phong shader written as plain C++ (binary32, no fast-math, compiled
// with the project's strict flags) over a 1024x1024 image with the interpolated inputs the
// rasterizer would produce. It is the "strict-IEEE compiled C++" reference point: the
// interpreter's rate is quoted as a ratio to it, measured in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

struct V3 {
  float x, y, z;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
V3 operator*(V3 a, V3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
float dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 normalize(V3 v) { return v * (1.0f / std::sqrt(dot(v, v))); }

void native_phong(benchmark::State& state) {
  const int w = 1024, h = 1024;
  std::vector<float> out(size_t(w) * h * 4);
  const V3 light{0.5f, 0.8f, 2.0f}, eye{0, 0, 3}, ka{0.05f, 0.05f, 0.08f}, kd{0.6f, 0.5f, 0.4f},
      ks{0.5f, 0.5f, 0.5f}, lc{1.0f, 0.95f, 0.9f};
  for (auto _ : state) {
    for (int y = 0; y < h; ++y) {
      float v = (y + 0.5f) / h;
      for (int x = 0; x < w; ++x) {
        float u = (x + 0.5f) / w;
        V3 pos{u * 2 - 1, v * 2 - 1, 0};
        V3 nrm{-0.6f + 1.2f * u, -0.6f + 1.2f * v, 0.5f};
        V3 n = normalize(nrm);
        V3 l = normalize(light - pos);
        V3 vv = normalize(eye - pos);
        V3 r = l * -1.0f - n * (2.0f * dot(n, l * -1.0f));
        float diffuse = std::fmax(dot(n, l), 0.0f);
        float specular = std::pow(std::fmax(dot(r, vv), 0.0f), 64.0f);
        V3 c = ka + lc * (kd * diffuse + ks * specular);
        float* o = &out[(size_t(y) * w + x) * 4];
        o[0] = c.x;
        o[1] = c.y;
        o[2] = c.z;
        o[3] = 1.0f;
      }
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["Mpix/s"] = benchmark::Counter(double(state.iterations()) * w * h / 1e6, benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(native_phong)->Name("native_cpp/phong_1thread")->Unit(benchmark::kMillisecond)->UseRealTime();
