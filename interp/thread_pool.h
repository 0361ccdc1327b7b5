// A process-wide pool of worker threads for draws. Work is a set of independent tasks (bands
// of tile rows); any worker may run any task, and since tasks touch disjoint pixels the result
// does not depend on which thread ran what.
#pragma once

#include <functional>

namespace fragcheck::interp {

class ThreadPool {
 public:
  /// The shared pool, created on first use with `threads - 1` helpers (the caller works too).
  static ThreadPool& shared();

  /// Runs fn(task, worker) for task in [0, tasks) on at most `workers` threads (the calling
  /// thread included, as worker 0), and returns when all are done. Exceptions thrown by fn are
  /// the caller's business: fn must catch its own.
  void run(int tasks, int workers, const std::function<void(int task, int worker)>& fn);

  int max_workers() const;

  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  ~ThreadPool();

 private:
  ThreadPool();
  struct Impl;
  Impl* impl_;
};

}  // namespace fragcheck::interp
