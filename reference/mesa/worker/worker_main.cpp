// fragcheck-mesa-worker: reads one encoded GlRenderRequest on stdin, renders it with OSMesa
// (the driver comes from GALLIUM_DRIVER, set by the parent), writes one encoded GlRenderResult
// on stdout and exits 0, also when the shader did not compile: that is a result with ok=false.
// A non-zero exit or a signal means the worker itself failed; the parent reports it.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string_view>
#include <vector>

#include "reference/mesa/protocol.h"
#include "reference/mesa/worker/gl_render.h"

namespace {

using namespace fragcheck::reference;

constexpr size_t kMaxErrorBytes = 256 * 1024;  // inside protocol's string allowance

std::vector<uint8_t> read_all(int fd) {
  std::vector<uint8_t> bytes;
  uint8_t buffer[65536];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got > 0) {
      bytes.insert(bytes.end(), buffer, buffer + got);
    } else if (got == 0 || errno != EINTR) {
      return bytes;
    }
  }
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
// read the request, so tests can drive each failure path of the parent without a Mesa bug to
// hand. "crash" dies of SIGSEGV, "hang" never finishes, "garbage" writes bytes that are not a
// result, "exit" exits with status 7. Unset in normal use.
void apply_test_fault(int result_fd) {
  const char* fault = std::getenv("FRAGCHECK_MESA_WORKER_FAULT");
  if (!fault) return;
  const std::string_view which(fault);
  if (which.empty()) return;
  // Said on stderr so that tests can also see the parent pass the stderr tail on.
  std::fprintf(stderr, "fragcheck-mesa-worker: test fault '%s'\n", fault);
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

GlRenderResult handle(const std::vector<uint8_t>& input, int result_fd) {
  GlRenderRequest request;
  if (std::string error = mesa::decode_request(input, request); !error.empty()) {
    return failed("malformed request: " + error);
  }
  apply_test_fault(result_fd);
  if (std::string error = mesa::validate_request(request); !error.empty()) {
    return failed("invalid request: " + error);
  }
  return mesa::render_with_osmesa(request);
}

}  // namespace

int main() {
  // The protocol owns the real stdout. Mesa and LLVM may print diagnostics; whatever they
  // print to stdout goes to stderr instead, where the parent keeps it as context.
  const int result_fd = ::dup(STDOUT_FILENO);
  if (result_fd < 0 || ::dup2(STDERR_FILENO, STDOUT_FILENO) < 0) {
    std::perror("fragcheck-mesa-worker: redirecting stdout");
    return 2;
  }

  GlRenderResult result;
  try {
    result = handle(read_all(STDIN_FILENO), result_fd);
  } catch (const std::exception& e) {
    result = failed(std::string("worker error: ") + e.what());
  }
  if (result.error.size() > kMaxErrorBytes) {
    result.error.resize(kMaxErrorBytes);
    result.error += "\n[message truncated]";
  }
  if (result.renderer.size() > 1024) result.renderer.resize(1024);

  if (!write_all(result_fd, mesa::encode_result(result))) {
    std::fprintf(stderr, "fragcheck-mesa-worker: writing the result: %s\n", std::strerror(errno));
    return 3;
  }
  return 0;
}
