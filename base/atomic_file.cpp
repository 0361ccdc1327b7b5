// AtomicFile (atomic_file.h): a temporary beside the target, renamed over it, and a signal
// handler that removes the live temporaries of a process interrupted mid-write.
#include "base/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace fragcheck {

namespace {

// The live temporaries, in fixed storage that the signal handler can read without allocating.
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<bool> g_used[kSlots];

extern "C" void remove_temporaries_and_die(int sig) {
  for (int k = 0; k < kSlots; ++k)
    if (g_used[k].load()) ::unlink(g_paths[k]);  // async-signal-safe
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM}) {
      struct sigaction old {};
      sigaction(sig, nullptr, &old);
      if (old.sa_handler != SIG_DFL) continue;  // someone else handles it: leave theirs
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries_and_die;
      sigemptyset(&sa.sa_mask);
      sigaction(sig, &sa, nullptr);
    }
  });
}

int claim_slot(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (int k = 0; k < kSlots; ++k) {
    bool expected = false;
    if (!g_used[k].load() && g_used[k].compare_exchange_strong(expected, true)) {
      // Written while the slot reads as used but before the path is complete: a signal in
      // between would unlink a prefix, which names no file of ours. Harmless.
      std::memcpy(g_paths[k], path.c_str(), path.size() + 1);
      return k;
    }
  }
  return -1;  // more than 64 at once: still atomic, just not cleaned up on a signal
}

std::string temporary_for(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  const std::string ext = dot == std::string::npos || dot == 0 ? "" : name.substr(dot);
  return dir + "." + name + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ext;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_(temporary_for(path_)) {
  install_handlers_once();
  slot_ = claim_slot(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) ::unlink(temp_.c_str());
  if (slot_ >= 0) g_used[slot_].store(false);
}

bool AtomicFile::commit(std::string* error) {
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    if (error) *error = "cannot write '" + path_ + "': " + std::strerror(errno);
    return false;
  }
  committed_ = true;
  return true;
}

}  // namespace fragcheck
