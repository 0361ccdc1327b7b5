// Runs one helper process with bytes on its stdin, collecting stdout and the tail of stderr,
// under a deadline. Written for the Mesa worker but knows nothing about GL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace fragcheck::reference::mesa {

struct ChildSpec {
  std::string program;                   // path to the executable; no PATH search
  std::vector<std::string> environment;  // the complete environment, "NAME=value" entries
  std::span<const uint8_t> input;        // written to the child's stdin, then end of file
  size_t max_output_bytes = 0;           // more than this on stdout and the child is killed
  size_t stderr_tail_bytes = 2048;       // how much of the end of stderr to keep
  double timeout_seconds = 60;           // from spawn to reaping; then SIGKILL
};

struct ChildOutcome {
  // kError: a system call failed (spawn, exec, poll, waitpid); `error` names it.
  enum class Status { kError, kExited, kSignaled, kTimedOut, kOutputTooLarge };
  Status status = Status::kError;
  int exit_code = 0;  // kExited
  int signal = 0;     // kSignaled
  std::string error;  // kError: the failing call and errno's text
  std::vector<uint8_t> output;
  std::string stderr_tail;  // prefixed with "[...]" when the beginning was cut
};

/// Never leaves a zombie or an open descriptor behind, and never raises SIGPIPE in the caller
/// (the child's stdin is a socket written with MSG_NOSIGNAL, so no process-wide handler is
/// touched: other threads may be writing pipes of their own). Safe to call from several
/// threads at once: every descriptor is created close-on-exec.
ChildOutcome run_child(const ChildSpec& spec);

/// `base` (a null-terminated "NAME=value" array such as `environ`) with every name in `unset`
/// removed, then every `set` pair replacing or adding its name (a later pair wins).
std::vector<std::string> environment_with(const char* const* base,
                                          std::span<const std::pair<std::string, std::string>> set,
                                          std::span<const std::string> unset);

/// "SIGSEGV", or "signal 42" for one without a name.
std::string signal_name(int signal);

}  // namespace fragcheck::reference::mesa
