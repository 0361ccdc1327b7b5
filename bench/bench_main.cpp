// fragcheck_bench's main: Google Benchmark's console output, then one table that puts the
// interpreter beside Mesa llvmpipe and softpipe for each shader, with the ratios, from the
// rates measured in this same run (the machines are shared and noisy: only same-run ratios
// mean anything).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

namespace {

constexpr int kPixels = 1024 * 1024;

/// Keeps each benchmark's Mpix/s (the median when repetitions are aggregated).
class RateCollector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> rate;  // "run/phong_1thread" -> Mpix/s

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      bool aggregate = r.run_type == Run::RT_Aggregate;
      if (aggregate && r.aggregate_name != "median") continue;
      // The rate from the (median) wall time per iteration: every benchmark here shades one
      // 1024x1024 image per iteration (manual time for Mesa: the worker's own draw time).
      double seconds = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
      if (!(seconds > 0)) continue;
      // "run/phong_1thread/real_time" -> "run/phong_1thread": function and capture label.
      std::string name = r.run_name.function_name;
      size_t slash = name.find('/');
      std::string key = slash == std::string::npos ? name : name.substr(0, name.find('/', slash + 1));
      if (!aggregate && rate.count(key) && has_median_.count(key)) continue;
      if (aggregate) has_median_[key] = true;
      rate[key] = double(kPixels) / seconds / 1e6;
    }
  }

 private:
  std::map<std::string, bool> has_median_;
};

void print_ratios(const std::map<std::string, double>& rate) {
  auto get = [&](const std::string& k) {
    auto it = rate.find(k);
    return it == rate.end() ? 0.0 : it->second;
  };
  auto ratio = [](double a, double b) { return b > 0 && a > 0 ? a / b : 0.0; };
  std::printf("\nMpixels/s at 1024x1024, this run; ratios = interpreter / Mesa\n");
  std::printf("%-15s %9s %9s %9s %9s %9s | %9s %9s %9s %9s\n", "shader", "interp-1", "interp-N", "llvmpipe-1",
              "llvmpipe-N", "softpipe", "i1/lp1", "iN/lpN", "i1/sp", "iN/sp");
  for (const char* s : {"flat", "phong", "phong_tex", "phong_trilinear"}) {
    std::string k = s;
    double i1 = get("run/" + k + "_1thread"), iN = get("run/" + k + "_allthreads"),
           l1 = get("mesa/" + k + "_llvmpipe_1thread"), lN = get("mesa/" + k + "_llvmpipe_allthreads"),
           sp = get("mesa/" + k + "_softpipe");
    std::printf("%-15s %9.1f %9.1f %10.1f %10.1f %9.1f | %9.2f %9.2f %9.2f %9.2f\n", s, i1, iN, l1, lN, sp,
                ratio(i1, l1), ratio(iN, lN), ratio(i1, sp), ratio(iN, sp));
  }
  std::printf("(llvmpipe-1 = LP_NUM_THREADS=1; -N = every core; 0.00 = not run or failed)\n");
  if (double native = get("native_cpp/phong_1thread"))
    std::printf("phong as strict binary32 C++: %.1f Mpixels/s; interp-1 / native = %.2f\n", native,
                ratio(get("run/phong_1thread"), native));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RateCollector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  print_ratios(collector.rate);
  benchmark::Shutdown();
  return 0;
}
