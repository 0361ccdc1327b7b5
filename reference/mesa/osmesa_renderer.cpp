#include "reference/mesa/osmesa_renderer.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>

#include "reference/mesa/child_process.h"
#include "reference/mesa/protocol.h"

extern char** environ;

namespace fragcheck::reference {
namespace {

using mesa::PersistentChild;
using Clock = std::chrono::steady_clock;

constexpr size_t kStderrTailBytes = 2048;

struct WorkerLocation {
  std::string path;
  std::string source;  // where the path came from, for the "not found" message
};

WorkerLocation locate_worker(const std::string& configured) {
  if (!configured.empty()) return {configured, "from OsmesaOptions::worker_path"};
  if (const char* env = std::getenv("FRAGCHECK_MESA_WORKER"); env && *env) {
    return {env, "from $FRAGCHECK_MESA_WORKER"};
  }
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {"", "no path: /proc/self/exe cannot be read (" + ec.message() + ")"};
  const std::filesystem::path beside = self.parent_path() / "fragcheck-mesa-worker";
  // An installed fragcheck (bin/fragcheck) has its worker in libexec/fragcheck/.
  const std::filesystem::path installed =
      self.parent_path().parent_path() / "libexec" / "fragcheck" / "fragcheck-mesa-worker";
  if (!std::filesystem::exists(beside, ec) && std::filesystem::exists(installed, ec))
    return {installed.string(), "in libexec/fragcheck beside the running executable's bin/"};
  return {beside.string(), "beside the running executable"};
}

bool is_executable_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

/// The worker's complete environment. Every variable that changes Mesa's arithmetic is either
/// set here or removed, so the oracle computes the same thing whatever the caller's shell
/// exported.
std::vector<std::string> worker_environment(const OsmesaOptions& options) {
  const bool llvmpipe = options.driver == OsmesaOptions::Driver::kLlvmpipe;
  std::vector<std::pair<std::string, std::string>> set;
  std::vector<std::string> unset;
  set.emplace_back("GALLIUM_DRIVER", llvmpipe ? "llvmpipe" : "softpipe");
  if (options.llvmpipe_threads >= 0) {
    set.emplace_back("LP_NUM_THREADS", std::to_string(options.llvmpipe_threads));
  } else {
    unset.emplace_back("LP_NUM_THREADS");
  }
  if (llvmpipe && options.exact) {
    set.emplace_back("GALLIVM_PERF", "no_aos_sampling");
    set.emplace_back("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1");
  } else {
    unset.emplace_back("GALLIVM_PERF");
    unset.emplace_back("GALLIUM_OVERRIDE_CPU_CAPS");
  }
  // An ASan build of the worker would report leaks at exit and turn every render into a
  // non-zero exit: Mesa never frees its screen and compiler singletons, and the worker
  // deliberately leaves its context to process exit (gl_render.cpp). The caller's other ASan
  // options are kept.
  const char* asan = std::getenv("ASAN_OPTIONS");
  set.emplace_back("ASAN_OPTIONS", asan && *asan ? std::string(asan) + ":detect_leaks=0" : "detect_leaks=0");
  set.insert(set.end(), options.extra_env.begin(), options.extra_env.end());
  return mesa::environment_with(environ, set, unset);
}

class OsmesaRenderer final : public GlRenderer {
 public:
  explicit OsmesaRenderer(const OsmesaOptions& options)
      : options_(options), worker_(locate_worker(options.worker_path)) {
    const bool llvmpipe = options.driver == OsmesaOptions::Driver::kLlvmpipe;
    name_ = llvmpipe ? "mesa-llvmpipe" : "mesa-softpipe";
    if (options.exact) name_ += "-exact";
  }

  std::string name() const override { return name_; }

  GlRenderResult render(const GlRenderRequest& request) override {
    const auto start = Clock::now();
    GlRenderResult result;
    try {
      result = run_worker(request);
    } catch (const std::exception& e) {
      result = failure(std::string("internal error: ") + e.what(), {});
    } catch (...) {
      result = failure("internal error: unknown exception", {});
    }
    result.total_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    return result;
  }

 private:
  GlRenderResult failure(const std::string& message, const std::string& stderr_tail) const {
    GlRenderResult result;
    result.error = name_ + ": " + message;
    if (!stderr_tail.empty()) {
      result.error += "\nworker stderr (tail):\n" + stderr_tail;
      while (!result.error.empty() && result.error.back() == '\n') result.error.pop_back();
    }
    return result;
  }

  std::vector<std::string> child_environment() const { return worker_environment(options_); }

  // The failure for an exchange that did not bring a frame; the worker is gone by then.
  GlRenderResult exchange_failure(const PersistentChild::Exchange& ex, size_t max_output) const {
    using Status = PersistentChild::Exchange::Status;
    switch (ex.status) {
      case Status::kFrame: break;
      case Status::kError:
        return failure("cannot talk to worker " + worker_.path + ": " + ex.error, ex.stderr_tail);
      case Status::kTimedOut:
        return failure("timed out after " + format_seconds(options_.timeout_seconds),
                       ex.stderr_tail);
      case Status::kOutputTooLarge:
        return failure("worker wrote more than " + std::to_string(max_output) +
                           " bytes, more than any result can take",
                       ex.stderr_tail);
      case Status::kBadFrame:
        return failure("garbled result from worker: " + ex.error, ex.stderr_tail);
      case Status::kSignaled:
        return failure("worker killed by " + mesa::signal_name(ex.signal) + " (" +
                           ::strsignal(ex.signal) + ")",
                       ex.stderr_tail);
      case Status::kExited: {
        if (ex.exit_code != 0) {
          return failure("worker exited with status " + std::to_string(ex.exit_code),
                         ex.stderr_tail);
        }
        if (ex.output.empty()) return failure("worker exited without a result", ex.stderr_tail);
        // It ended cleanly in the middle of a frame: say what is wrong with what it sent.
        GlRenderResult partial;
        std::string problem = mesa::decode_result(ex.output, partial);
        if (problem.empty()) problem = "the result is incomplete";
        return failure("garbled result from worker: " + problem, ex.stderr_tail);
      }
    }
    return failure("internal error: exchange_failure on a complete frame", {});
  }

  static PersistentChild::FrameLength result_frames(size_t max_bytes) {
    return [max_bytes](std::span<const uint8_t> bytes, std::string& error) {
      return mesa::frame_length(bytes, mesa::kResultMagic, max_bytes, error);
    };
  }

  // Starts a worker and takes its greeting; empty on success, else the failure to report.
  std::optional<GlRenderResult> start_worker(Clock::time_point deadline) {
    if (std::string error = child_.start(worker_.path, child_environment()); !error.empty()) {
      return failure("cannot run worker " + worker_.path + ": " + error, {});
    }
    const size_t max_greeting = mesa::max_result_bytes(GlRenderRequest{});
    const PersistentChild::Exchange ex = child_.exchange(
        {}, result_frames(max_greeting), max_greeting, kStderrTailBytes, deadline);
    if (ex.status != PersistentChild::Exchange::Status::kFrame) {
      return exchange_failure(ex, max_greeting);
    }
    GlRenderResult greeting;
    if (std::string problem = mesa::decode_result(ex.output, greeting); !problem.empty()) {
      child_.stop();
      return failure("garbled greeting from worker: " + problem, ex.stderr_tail);
    }
    if (!greeting.ok) {
      child_.stop();
      GlRenderResult result = failure(greeting.error, ex.stderr_tail);
      result.renderer = greeting.renderer;
      return result;
    }
    return std::nullopt;
  }

  GlRenderResult run_worker(const GlRenderRequest& request) {
    if (const std::string problem = mesa::validate_request(request); !problem.empty()) {
      return failure("invalid request: " + problem, {});
    }
    if (worker_.path.empty() || !is_executable_file(worker_.path)) {
      return failure("worker not found" + (worker_.path.empty() ? "" : ": " + worker_.path) + " (" +
                         worker_.source +
                         "; build the fragcheck-mesa-worker target or set FRAGCHECK_MESA_WORKER)",
                     {});
    }
    const std::vector<uint8_t> input = mesa::encode_request(request);

    // One request at a time per worker. The timeout starts once the worker is this render's:
    // time spent waiting for another thread's render must not make this one kill a healthy
    // worker (that wait is bounded by the other render's own timeout).
    std::lock_guard<std::mutex> lock(mutex_);
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(std::max(0.0, options_.timeout_seconds)));
    double start_ms = 0;  // process start, library loading, context: only when started here
    if (!child_.alive()) {
      const auto spawn = Clock::now();
      if (std::optional<GlRenderResult> failed = start_worker(deadline)) return *failed;
      start_ms = std::chrono::duration<double, std::milli>(Clock::now() - spawn).count();
    }

    const size_t max_output = mesa::max_result_bytes(request);
    const PersistentChild::Exchange ex =
        child_.exchange(input, result_frames(max_output), max_output, kStderrTailBytes, deadline);
    if (ex.status != PersistentChild::Exchange::Status::kFrame) {
      return exchange_failure(ex, max_output);
    }

    GlRenderResult result;
    if (const std::string problem = mesa::decode_result(ex.output, result); !problem.empty()) {
      child_.stop();  // it speaks the protocol wrongly: do not trust it with the next request
      return failure("garbled result from worker: " + problem, ex.stderr_tail);
    }
    if (result.ok && (result.width != request.width || result.height != request.height)) {
      child_.stop();
      return failure("garbled result from worker: image is " + std::to_string(result.width) + "x" +
                         std::to_string(result.height) + ", requested " +
                         std::to_string(request.width) + "x" + std::to_string(request.height),
                     ex.stderr_tail);
    }
    result.setup_ms += start_ms;
    // A worker that could not follow the request stream answers once and exits (worker_main.cpp);
    // make sure the next render does not find it half gone.
    if (!result.ok && result.error.rfind("malformed request:", 0) == 0) child_.stop();
    if (!result.ok) {
      // Keep the worker's renderer string and phase times: they say how far it got.
      result.error = failure(result.error, ex.stderr_tail).error;
    }
    return result;
  }

  OsmesaOptions options_;
  WorkerLocation worker_;
  std::mutex mutex_;         // guards child_
  PersistentChild child_;    // the worker, kept between renders
  std::string name_;
};

}  // namespace

std::unique_ptr<GlRenderer> make_osmesa_renderer(const OsmesaOptions& options) {
  return std::make_unique<OsmesaRenderer>(options);
}

bool identify_mesa(const OsmesaOptions& options, MesaIdentity* out, std::string* error) {
  const WorkerLocation worker = locate_worker(options.worker_path);
  if (!is_executable_file(worker.path)) {
    *error = "no Mesa worker at '" + worker.path + "' (" + worker.source + ")";
    return false;
  }
  mesa::ChildSpec spec;
  spec.program = worker.path;
  spec.arguments = {"--version"};
  spec.environment = worker_environment(options);
  spec.max_output_bytes = 4096;
  spec.timeout_seconds = options.timeout_seconds;
  const mesa::ChildOutcome o = mesa::run_child(spec);
  const std::string text(o.output.begin(), o.output.end());
  auto field = [&text](const std::string& key) {
    const size_t at = text.find(key + "=");
    if (at == std::string::npos) return std::string();
    const size_t from = at + key.size() + 1;
    return text.substr(from, text.find('\n', from) - from);
  };
  out->worker = worker.path;
  out->gl_version = field("GL_VERSION");
  out->gl_renderer = field("GL_RENDERER");
  if (o.status != mesa::ChildOutcome::Status::kExited || o.exit_code != 0 || out->gl_version.empty()) {
    *error = "the Mesa worker '" + worker.path + "' gave no version" +
             (o.stderr_tail.empty() ? std::string() : ": " + o.stderr_tail.substr(0, o.stderr_tail.find('\n')));
    return false;
  }
  return true;
}

}  // namespace fragcheck::reference
