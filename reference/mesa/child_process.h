// Runs one helper process with bytes on its stdin, collecting stdout and the tail of stderr,
// under a deadline. Written for the Mesa worker but knows nothing about GL.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace fragcheck::reference::mesa {

struct ChildSpec {
  std::string program;                   // path to the executable; no PATH search
  std::vector<std::string> arguments;    // argv[1..]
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

/// A helper process kept alive across exchanges of framed messages: each exchange writes one
/// message to its stdin and reads one message back from its stdout (the caller's FrameLength
/// says where a message ends), keeping the tail of what it wrote on stderr meanwhile. Any
/// outcome but a complete frame ends the process (killed and reaped), so the next start() gets
/// a fresh one. Not thread-safe: one exchange at a time. Same descriptor and signal hygiene as
/// run_child.
class PersistentChild {
 public:
  using Clock = std::chrono::steady_clock;
  /// Bytes received so far -> the frame's full length once known, 0 while it is not; a
  /// non-empty `error` means the bytes are not a frame at all.
  using FrameLength = std::function<size_t(std::span<const uint8_t>, std::string& error)>;

  struct Exchange {
    // kFrame: one complete frame in `output`, the child still running. kBadFrame: FrameLength
    // rejected the bytes (`error`). kExited / kSignaled: the child ended before a whole frame
    // (`output` has what it wrote). kError, kTimedOut, kOutputTooLarge as in ChildOutcome.
    enum class Status { kFrame, kBadFrame, kError, kExited, kSignaled, kTimedOut, kOutputTooLarge };
    Status status = Status::kError;
    int exit_code = 0;
    int signal = 0;
    std::string error;
    std::vector<uint8_t> output;
    std::string stderr_tail;  // written during this exchange; "[...]" first when cut
  };

  PersistentChild() = default;
  PersistentChild(const PersistentChild&) = delete;
  PersistentChild& operator=(const PersistentChild&) = delete;
  ~PersistentChild() { stop(); }

  /// Spawns the child; empty on success, else the failing call. Stops a running one first.
  std::string start(const std::string& program, const std::vector<std::string>& environment);
  /// True while a started child has not been seen to end; reaps it when it has.
  bool alive();
  pid_t pid() const { return pid_; }

  /// Writes `input` (nothing when empty, e.g. to read a greeting) and reads one frame of at
  /// most `max_output_bytes`, all before `deadline`.
  Exchange exchange(std::span<const uint8_t> input, const FrameLength& frame_length,
                    size_t max_output_bytes, size_t stderr_tail_bytes, Clock::time_point deadline);

  /// Closes the child's stdin so it can exit by itself, waits at most `grace`, then SIGKILLs
  /// it, and reaps it. Nothing to do when no child is running.
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(500));

 private:
  void kill_now();
  // Once the child closed stdout or must be abandoned: drain stderr until `deadline`, then
  // wait for the exit status (SIGKILL at the deadline).
  void finish(Exchange& exchange, Clock::time_point deadline, size_t stderr_tail_bytes,
              bool& stderr_cut);

  pid_t pid_ = -1;
  int in_ = -1, out_ = -1, err_ = -1;
};

/// `base` (a null-terminated "NAME=value" array such as `environ`) with every name in `unset`
/// removed, then every `set` pair replacing or adding its name (a later pair wins).
std::vector<std::string> environment_with(const char* const* base,
                                          std::span<const std::pair<std::string, std::string>> set,
                                          std::span<const std::string> unset);

/// "SIGSEGV", or "signal 42" for one without a name.
std::string signal_name(int signal);

}  // namespace fragcheck::reference::mesa
