// fragcheck-mesa-worker: makes one OSMesa context (the driver comes from GALLIUM_DRIVER, set by
// the parent), greets on stdout with a result frame naming GL_RENDERER, then reads encoded
// GlRenderRequests on stdin one after another and answers each with one encoded GlRenderResult
// on stdout, until stdin ends; then it exits 0. A shader that does not compile is a result
// with ok=false, not a failure of the worker. A non-zero exit or a signal means the worker
// itself failed; the parent reports it and starts a new worker for the next request.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "reference/mesa/protocol.h"
#include "reference/mesa/worker/gl_render.h"

namespace {

using namespace fragcheck::reference;

constexpr size_t kMaxErrorBytes = 256 * 1024;  // inside protocol's string allowance
// Texels dominate a request: 32 units of at most 1 GiB each (protocol.cpp) plus geometry.
constexpr uint64_t kMaxRequestBytes = uint64_t{40} << 30;

// Reads up to `n` more bytes onto `bytes`; false at end of file or on an error.
bool read_more(int fd, std::vector<uint8_t>& bytes, size_t n) {
  uint8_t buffer[65536];
  while (n > 0) {
    const ssize_t got = ::read(fd, buffer, std::min(n, sizeof buffer));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    // Grows with what arrives, not with what a header announces.
    bytes.insert(bytes.end(), buffer, buffer + got);
    n -= static_cast<size_t>(got);
  }
  return true;
}

enum class Frame { kRequest, kEnd, kBroken };

// One request frame off stdin. kEnd: stdin ended between frames (the parent is done). kBroken:
// the stream cannot be followed any further (`error` says why).
Frame read_request(int fd, std::vector<uint8_t>& bytes, std::string& error) {
  bytes.clear();
  if (!read_more(fd, bytes, mesa::kHeaderBytes)) {
    if (bytes.empty()) return Frame::kEnd;
    error = "request truncated in its header (" + std::to_string(bytes.size()) + " bytes)";
    return Frame::kBroken;
  }
  const size_t length =
      mesa::frame_length(bytes, mesa::kRequestMagic, kMaxRequestBytes, error);
  if (length == 0) return Frame::kBroken;
  if (!read_more(fd, bytes, length - bytes.size())) {
    error = "request truncated: " + std::to_string(bytes.size()) + " of " +
            std::to_string(length) + " bytes";
    return Frame::kBroken;
  }
  return Frame::kRequest;
}

bool write_all(int fd, const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// Test-only hook: FRAGCHECK_MESA_WORKER_FAULT makes the worker fail on purpose after it has
// read a request, so tests can drive each failure path of the parent without a Mesa bug to
// hand. "crash" dies of SIGSEGV, "hang" never finishes, "garbage" writes bytes that are not a
// result, "exit" exits with status 7. "crash:N" (any of them with ":N") fails only on the N-th
// request this process serves, so that tests can see the parent recover with a new worker.
// Unset in normal use.
void apply_test_fault(int result_fd, long served) {
  const char* fault = std::getenv("FRAGCHECK_MESA_WORKER_FAULT");
  if (!fault || !*fault) return;
  std::string_view which(fault);
  if (const size_t colon = which.find(':'); colon != std::string_view::npos) {
    const long only = std::strtol(fault + colon + 1, nullptr, 10);
    if (only != served) return;
    which = which.substr(0, colon);
  }
  // Said on stderr so that tests can also see the parent pass the stderr tail on.
  std::fprintf(stderr, "fragcheck-mesa-worker: test fault '%s'\n", fault);
  std::fflush(stderr);
  if (which == "crash") {
    // ASan's SIGSEGV handler would turn the signal into a report and exit(1); the hook is
    // meant to look like a crash that kills the process, and without a core file in the cwd.
    const rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);
    ::signal(SIGSEGV, SIG_DFL);
    ::raise(SIGSEGV);
  } else if (which == "hang") {
    for (;;) ::pause();
  } else if (which == "garbage") {
    const std::vector<uint8_t> junk{'n', 'o', 't', ' ', 'a', ' ', 'r', 'e', 's', 'u', 'l', 't'};
    write_all(result_fd, junk);
    std::_Exit(0);
  } else if (which == "exit") {
    std::_Exit(7);
  }
}

GlRenderResult failed(std::string message) {
  GlRenderResult result;
  result.error = std::move(message);
  return result;
}

GlRenderResult handle(const std::vector<uint8_t>& input, int result_fd, long served) {
  GlRenderRequest request;
  if (std::string error = mesa::decode_request(input, request); !error.empty()) {
    return failed("malformed request: " + error);
  }
  apply_test_fault(result_fd, served);
  if (std::string error = mesa::validate_request(request); !error.empty()) {
    return failed("invalid request: " + error);
  }
  return mesa::render_with_osmesa(request);
}

bool send(int result_fd, GlRenderResult result) {
  if (result.error.size() > kMaxErrorBytes) {
    result.error.resize(kMaxErrorBytes);
    result.error += "\n[message truncated]";
  }
  if (result.renderer.size() > 1024) result.renderer.resize(1024);
  if (!write_all(result_fd, mesa::encode_result(result))) {
    std::fprintf(stderr, "fragcheck-mesa-worker: writing a result: %s\n", std::strerror(errno));
    return false;
  }
  return true;
}

/// `fragcheck-mesa-worker --version`: the context's GL_VERSION and GL_RENDERER as two
/// "NAME=value" lines, then exit (what `fragcheck --version` reports of Mesa).
int print_version() {
  std::string renderer;
  const std::string error = mesa::create_context(renderer);
  if (!error.empty()) {
    std::fprintf(stderr, "fragcheck-mesa-worker: %s\n", error.c_str());
    return 2;
  }
  std::printf("GL_VERSION=%s\nGL_RENDERER=%s\n", mesa::gl_version().c_str(), renderer.c_str());
  return std::fflush(stdout) == 0 ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string_view(argv[1]) == "--version") return print_version();
  // The protocol owns the real stdout. Mesa and LLVM may print diagnostics; whatever they
  // print to stdout goes to stderr instead, where the parent keeps it as context.
  const int result_fd = ::dup(STDOUT_FILENO);
  if (result_fd < 0 || ::dup2(STDERR_FILENO, STDOUT_FILENO) < 0) {
    std::perror("fragcheck-mesa-worker: redirecting stdout");
    return 2;
  }

  // The greeting: the context is made before any request, so the parent can tell process and
  // context start-up (once per worker) from the work of each request.
  GlRenderResult greeting;
  const auto start = std::chrono::steady_clock::now();
  const std::string context_error = mesa::create_context(greeting.renderer);
  greeting.setup_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  greeting.ok = context_error.empty();
  greeting.error = context_error;
  if (!send(result_fd, greeting)) return 3;
  if (!greeting.ok) return 0;

  std::vector<uint8_t> input;
  for (long served = 1;; ++served) {
    std::string error;
    const Frame frame = read_request(STDIN_FILENO, input, error);
    if (frame == Frame::kEnd) return 0;
    if (frame == Frame::kBroken) {
      // Where the next frame would start is unknown: answer this one and stop.
      send(result_fd, failed("malformed request: " + error));
      return 4;
    }
    GlRenderResult result;
    try {
      result = handle(input, result_fd, served);
    } catch (const std::exception& e) {
      result = failed(std::string("worker error: ") + e.what());
    }
    if (!send(result_fd, std::move(result))) return 3;
  }
}
