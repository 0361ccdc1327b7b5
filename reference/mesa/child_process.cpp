#include "reference/mesa/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string_view>
#include <thread>
#include <utility>

namespace fragcheck::reference::mesa {
namespace {

using Clock = std::chrono::steady_clock;

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  ~Fd() { reset(); }

  int get() const { return fd_; }
  bool open() const { return fd_ >= 0; }
  int release() { return std::exchange(fd_, -1); }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

std::string errno_text(const char* call, int err) {
  return std::string(call) + ": " + std::strerror(err);
}

// A descriptor that is already 0, 1 or 2 would be dup2'ed onto itself in the child, which keeps
// its close-on-exec flag and so closes it at exec. That happens only when the caller runs with
// a standard stream closed, but then it would silently lose the pipe; move such ends up.
bool move_above_stdio(Fd& fd) {
  if (fd.get() > 2) return true;
  const int moved = ::fcntl(fd.get(), F_DUPFD_CLOEXEC, 3);
  if (moved < 0) return false;
  fd = Fd(moved);
  return true;
}

bool set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL);
  return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

void append_tail(std::string& tail, const char* data, size_t n, size_t keep, bool& cut) {
  tail.append(data, n);
  // Trim in amortized steps rather than on every read.
  if (tail.size() > 2 * keep + 4096) {
    tail.erase(0, tail.size() - keep);
    cut = true;
  }
}

void kill_and_reap(pid_t pid) {
  ::kill(pid, SIGKILL);
  while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
  }
}

struct SpawnAttributes {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  SpawnAttributes() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
  }
  ~SpawnAttributes() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
};

}  // namespace

std::vector<std::string> environment_with(const char* const* base,
                                          std::span<const std::pair<std::string, std::string>> set,
                                          std::span<const std::string> unset) {
  auto replaced = [&](std::string_view name) {
    return std::ranges::any_of(unset, [&](const std::string& n) { return n == name; }) ||
           std::ranges::any_of(set, [&](const auto& kv) { return kv.first == name; });
  };
  std::vector<std::string> env;
  for (const char* const* e = base; e && *e; ++e) {
    const std::string_view entry(*e);
    const size_t eq = entry.find('=');
    if (eq == std::string_view::npos || !replaced(entry.substr(0, eq))) env.emplace_back(entry);
  }
  for (size_t i = 0; i < set.size(); ++i) {
    const bool overridden_later = std::any_of(
        set.begin() + i + 1, set.end(), [&](const auto& kv) { return kv.first == set[i].first; });
    if (!overridden_later) env.push_back(set[i].first + "=" + set[i].second);
  }
  return env;
}

std::string signal_name(int signal) {
  if (const char* abbrev = ::sigabbrev_np(signal)) return std::string("SIG") + abbrev;
  return "signal " + std::to_string(signal);
}

namespace {

// The three parent ends of a spawned child's stdin (a socket), stdout and stderr, non-blocking.
struct SpawnedChild {
  pid_t pid = -1;
  Fd in, out, err;
};

// Spawns `program` with the given environment; an empty string on success, else the failing
// call. On failure no process is left behind.
std::string spawn_child(const std::string& program, const std::vector<std::string>& arguments,
                        const std::vector<std::string>& environment, SpawnedChild& child) {
  // stdin is a socket so the parent can write with MSG_NOSIGNAL: a child that dies before
  // reading everything then gives EPIPE instead of a SIGPIPE that would kill the harness.
  int sv[2], out[2], err[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    return errno_text("socketpair", errno);
  }
  Fd in_parent(sv[0]), in_child(sv[1]);
  if (::pipe2(out, O_CLOEXEC) != 0) return errno_text("pipe2", errno);
  Fd out_parent(out[0]), out_child(out[1]);
  if (::pipe2(err, O_CLOEXEC) != 0) return errno_text("pipe2", errno);
  Fd err_parent(err[0]), err_child(err[1]);
  if (!move_above_stdio(in_child) || !move_above_stdio(out_child) || !move_above_stdio(err_child)) {
    return errno_text("fcntl(F_DUPFD_CLOEXEC)", errno);
  }

  SpawnAttributes sa;
  posix_spawn_file_actions_adddup2(&sa.actions, in_child.get(), STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&sa.actions, out_child.get(), STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&sa.actions, err_child.get(), STDERR_FILENO);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
  // Descriptors some library opened without O_CLOEXEC must not leak into the worker.
  posix_spawn_file_actions_addclosefrom_np(&sa.actions, 3);
#endif
  // The worker starts with default dispositions and nothing blocked, whatever the caller's
  // threads have set up (an ignored SIGSEGV would turn a Mesa crash into a hang).
  sigset_t all, none;
  sigfillset(&all);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&sa.attr, &all);
  posix_spawnattr_setsigmask(&sa.attr, &none);
  posix_spawnattr_setflags(&sa.attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  envp.reserve(environment.size() + 1);
  for (const std::string& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);

  pid_t pid = -1;
  // glibc's posix_spawn reports a failed exec through its return value (since 2.24).
  if (const int rc =
          ::posix_spawn(&pid, program.c_str(), &sa.actions, &sa.attr, argv.data(), envp.data());
      rc != 0) {
    return errno_text("exec", rc);
  }
  if (!set_nonblocking(in_parent.get()) || !set_nonblocking(out_parent.get()) ||
      !set_nonblocking(err_parent.get())) {
    const std::string error = errno_text("fcntl(O_NONBLOCK)", errno);  // before kill() changes errno
    kill_and_reap(pid);
    return error;
  }
  child.pid = pid;
  child.in = std::move(in_parent);
  child.out = std::move(out_parent);
  child.err = std::move(err_parent);
  return {};
}

}  // namespace

ChildOutcome run_child(const ChildSpec& spec) {
  ChildOutcome outcome;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(std::max(0.0, spec.timeout_seconds)));
  SpawnedChild child;
  if (std::string error = spawn_child(spec.program, spec.arguments, spec.environment, child); !error.empty()) {
    outcome.error = std::move(error);
    return outcome;
  }
  // From here on every return goes through reaping the child.
  const pid_t pid = child.pid;
  Fd& in_parent = child.in;
  Fd& out_parent = child.out;
  Fd& err_parent = child.err;

  size_t written = 0;
  if (spec.input.empty()) in_parent.reset();
  bool stderr_cut = false;
  bool timed_out = false, too_large = false;
  char buffer[65536];

  while (out_parent.open() || err_parent.open()) {
    const auto now = Clock::now();
    if (now >= deadline) {
      timed_out = true;
      break;
    }
    const auto wait_ms = std::chrono::ceil<std::chrono::milliseconds>(deadline - now).count();
    pollfd fds[3];
    int n = 0;
    int in_index = -1, out_index = -1, err_index = -1;
    if (in_parent.open()) {
      fds[n] = {in_parent.get(), POLLOUT, 0};
      in_index = n++;
    }
    if (out_parent.open()) {
      fds[n] = {out_parent.get(), POLLIN, 0};
      out_index = n++;
    }
    if (err_parent.open()) {
      fds[n] = {err_parent.get(), POLLIN, 0};
      err_index = n++;
    }
    const int ready = ::poll(fds, n, static_cast<int>(std::min<int64_t>(wait_ms, 1 << 30)));
    if (ready < 0) {
      if (errno == EINTR) continue;
      outcome.error = errno_text("poll", errno);
      kill_and_reap(pid);
      return outcome;
    }

    if (in_index >= 0 && fds[in_index].revents != 0) {
      const ssize_t sent = ::send(in_parent.get(), spec.input.data() + written,
                                  spec.input.size() - written, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (sent > 0) {
        written += static_cast<size_t>(sent);
        if (written == spec.input.size()) in_parent.reset();  // end of file for the child
      } else if (sent < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        // The child stopped reading (crashed, or rejected the input); its exit status says why.
        in_parent.reset();
      }
    }
    if (out_index >= 0 && fds[out_index].revents != 0) {
      const ssize_t got = ::read(out_parent.get(), buffer, sizeof buffer);
      if (got > 0) {
        if (outcome.output.size() + static_cast<size_t>(got) > spec.max_output_bytes) {
          too_large = true;
          break;
        }
        outcome.output.insert(outcome.output.end(), buffer, buffer + got);
      } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
        out_parent.reset();
      }
    }
    if (err_index >= 0 && fds[err_index].revents != 0) {
      const ssize_t got = ::read(err_parent.get(), buffer, sizeof buffer);
      if (got > 0) {
        append_tail(outcome.stderr_tail, buffer, static_cast<size_t>(got), spec.stderr_tail_bytes,
                    stderr_cut);
      } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
        err_parent.reset();
      }
    }
  }
  in_parent.reset();
  out_parent.reset();
  err_parent.reset();

  if (outcome.stderr_tail.size() > spec.stderr_tail_bytes) {
    outcome.stderr_tail.erase(0, outcome.stderr_tail.size() - spec.stderr_tail_bytes);
    stderr_cut = true;
  }
  if (stderr_cut) outcome.stderr_tail.insert(0, "[...]");

  if (timed_out || too_large) {
    kill_and_reap(pid);
    outcome.status =
        timed_out ? ChildOutcome::Status::kTimedOut : ChildOutcome::Status::kOutputTooLarge;
    return outcome;
  }

  // Both pipes are closed, which normally means the child is exiting; a child that closed them
  // and kept running still gets only the time that is left. Poll with a growing sleep rather
  // than block, so the deadline holds.
  auto nap = std::chrono::microseconds(50);
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      if (WIFSIGNALED(status)) {
        outcome.status = ChildOutcome::Status::kSignaled;
        outcome.signal = WTERMSIG(status);
      } else {
        outcome.status = ChildOutcome::Status::kExited;
        outcome.exit_code = WEXITSTATUS(status);
      }
      return outcome;
    }
    if (done < 0 && errno != EINTR) {
      // Someone else reaped it (a SIGCHLD handler set to SIG_IGN, say): nothing left to wait on.
      outcome.error = errno_text("waitpid", errno);
      return outcome;
    }
    if (Clock::now() >= deadline) {
      kill_and_reap(pid);
      outcome.status = ChildOutcome::Status::kTimedOut;
      return outcome;
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::microseconds(5000));
  }
}

// ---------------------------------------------------------------------------------------------
// PersistentChild

std::string PersistentChild::start(const std::string& program,
                                   const std::vector<std::string>& environment) {
  stop();
  SpawnedChild child;
  if (std::string error = spawn_child(program, {}, environment, child); !error.empty()) return error;
  pid_ = child.pid;
  // The raw descriptors live as long as the child; kill_now() and alive() close them.
  in_ = child.in.release();
  out_ = child.out.release();
  err_ = child.err.release();
  return {};
}

bool PersistentChild::alive() {
  if (pid_ < 0) return false;
  int status = 0;
  pid_t done;
  do {
    done = ::waitpid(pid_, &status, WNOHANG);
  } while (done < 0 && errno == EINTR);
  if (done == 0) return true;
  // Ended (or reaped by someone else): nothing to kill, only descriptors to close.
  pid_ = -1;
  for (int* fd : {&in_, &out_, &err_}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
  return false;
}

void PersistentChild::kill_now() {
  if (pid_ >= 0) kill_and_reap(pid_);
  pid_ = -1;
  for (int* fd : {&in_, &out_, &err_}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
}

void PersistentChild::stop(std::chrono::milliseconds grace) {
  if (pid_ < 0) return;
  if (in_ >= 0) ::close(in_);  // end of file: the worker's loop returns
  in_ = -1;
  const auto until = Clock::now() + grace;
  auto nap = std::chrono::microseconds(50);
  while (Clock::now() < until) {
    int status = 0;
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_ || (done < 0 && errno != EINTR)) {
      pid_ = -1;
      break;
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::microseconds(5000));
  }
  kill_now();
}

void PersistentChild::finish(Exchange& exchange, Clock::time_point deadline,
                             size_t stderr_tail_bytes, bool& stderr_cut) {
  char buffer[65536];
  // The child may still be writing why it failed (a sanitizer report, a Mesa message).
  while (err_ >= 0) {
    const auto now = Clock::now();
    if (now >= deadline) break;
    pollfd fd{err_, POLLIN, 0};
    const auto wait_ms = std::chrono::ceil<std::chrono::milliseconds>(deadline - now).count();
    const int ready = ::poll(&fd, 1, static_cast<int>(std::min<int64_t>(wait_ms, 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) break;
    const ssize_t got = ::read(err_, buffer, sizeof buffer);
    if (got > 0) {
      append_tail(exchange.stderr_tail, buffer, static_cast<size_t>(got), stderr_tail_bytes,
                  stderr_cut);
    } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
      break;
    }
  }
  auto nap = std::chrono::microseconds(50);
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      pid_ = -1;
      if (WIFSIGNALED(status)) {
        exchange.status = Exchange::Status::kSignaled;
        exchange.signal = WTERMSIG(status);
      } else {
        exchange.status = Exchange::Status::kExited;
        exchange.exit_code = WEXITSTATUS(status);
      }
      break;
    }
    if (done < 0 && errno != EINTR) {
      pid_ = -1;
      exchange.status = Exchange::Status::kError;
      exchange.error = errno_text("waitpid", errno);
      break;
    }
    if (Clock::now() >= deadline) {
      exchange.status = Exchange::Status::kTimedOut;
      break;
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::microseconds(5000));
  }
  kill_now();  // closes the descriptors; kills only a child still running at the deadline
}

PersistentChild::Exchange PersistentChild::exchange(std::span<const uint8_t> input,
                                                    const FrameLength& frame_length,
                                                    size_t max_output_bytes,
                                                    size_t stderr_tail_bytes,
                                                    Clock::time_point deadline) {
  Exchange ex;
  if (pid_ < 0) {
    ex.error = "no child process";
    return ex;
  }
  size_t written = 0;
  size_t expected = 0;  // the frame's length once its header is in
  bool stderr_cut = false;
  bool in_done = input.empty();
  char buffer[65536];

  auto close_tail = [&] {
    if (ex.stderr_tail.size() > stderr_tail_bytes) {
      ex.stderr_tail.erase(0, ex.stderr_tail.size() - stderr_tail_bytes);
      stderr_cut = true;
    }
    if (stderr_cut) ex.stderr_tail.insert(0, "[...]");
  };
  auto abandon = [&](Exchange::Status status) {
    kill_now();
    ex.status = status;
    close_tail();
    return std::move(ex);
  };

  for (;;) {
    const auto now = Clock::now();
    if (now >= deadline) return abandon(Exchange::Status::kTimedOut);
    const auto wait_ms = std::chrono::ceil<std::chrono::milliseconds>(deadline - now).count();
    pollfd fds[3];
    int n = 0;
    int in_index = -1, err_index = -1;
    if (!in_done) {
      fds[n] = {in_, POLLOUT, 0};
      in_index = n++;
    }
    fds[n] = {out_, POLLIN, 0};
    const int out_index = n++;
    if (err_ >= 0) {
      fds[n] = {err_, POLLIN, 0};
      err_index = n++;
    }
    const int ready = ::poll(fds, n, static_cast<int>(std::min<int64_t>(wait_ms, 1 << 30)));
    if (ready < 0) {
      if (errno == EINTR) continue;
      ex.error = errno_text("poll", errno);
      return abandon(Exchange::Status::kError);
    }
    if (in_index >= 0 && fds[in_index].revents != 0) {
      const ssize_t sent = ::send(in_, input.data() + written, input.size() - written,
                                  MSG_NOSIGNAL | MSG_DONTWAIT);
      if (sent > 0) {
        written += static_cast<size_t>(sent);
        in_done = written == input.size();
      } else if (sent < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        // The child stopped reading (it died, most likely): its exit status says why.
        in_done = true;
      }
    }
    if (err_index >= 0 && fds[err_index].revents != 0) {
      const ssize_t got = ::read(err_, buffer, sizeof buffer);
      if (got > 0) {
        append_tail(ex.stderr_tail, buffer, static_cast<size_t>(got), stderr_tail_bytes,
                    stderr_cut);
      } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
        ::close(err_);
        err_ = -1;
      }
    }
    if (fds[out_index].revents != 0) {
      // Never read past the frame: the next one belongs to the next exchange.
      const size_t want = expected ? expected - ex.output.size() : sizeof buffer;
      const ssize_t got = ::read(out_, buffer, std::min(want, sizeof buffer));
      if (got > 0) {
        if (ex.output.size() + static_cast<size_t>(got) > max_output_bytes) {
          return abandon(Exchange::Status::kOutputTooLarge);
        }
        ex.output.insert(ex.output.end(), buffer, buffer + got);
        if (expected == 0) {
          expected = frame_length(ex.output, ex.error);
          if (!ex.error.empty()) return abandon(Exchange::Status::kBadFrame);
          if (expected > max_output_bytes) return abandon(Exchange::Status::kOutputTooLarge);
        }
        if (expected != 0 && ex.output.size() > expected) {
          ex.error = std::to_string(ex.output.size() - expected) + " bytes after the frame";
          return abandon(Exchange::Status::kBadFrame);
        }
        if (expected != 0 && ex.output.size() == expected) {
          if (!in_done) {
            // An answer before the whole question was read cannot be a reply to it.
            ex.error = "frame arrived before the input was fully written";
            return abandon(Exchange::Status::kBadFrame);
          }
          // Whatever it said on stderr so far belongs to this exchange.
          while (err_ >= 0) {
            const ssize_t more = ::read(err_, buffer, sizeof buffer);
            if (more <= 0) break;
            append_tail(ex.stderr_tail, buffer, static_cast<size_t>(more), stderr_tail_bytes,
                        stderr_cut);
          }
          ex.status = Exchange::Status::kFrame;
          close_tail();
          return ex;
        }
      } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
        // End of file before a whole frame: the child is ending; say how.
        finish(ex, deadline, stderr_tail_bytes, stderr_cut);
        close_tail();
        return ex;
      }
    }
  }
}

}  // namespace fragcheck::reference::mesa
