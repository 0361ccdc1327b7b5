#include "interp/thread_pool.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace fragcheck::interp {

struct ThreadPool::Impl {
  std::mutex mutex;
  std::condition_variable wake, done;
  std::vector<std::thread> threads;
  std::mutex run_mutex;  // one draw at a time uses the helpers
  // current job
  const std::function<void(int, int)>* fn = nullptr;
  int tasks = 0;
  int active_workers = 0;  // helpers taking part in this job
  std::atomic<int> next{0};
  int running = 0;
  uint64_t generation = 0;
  bool stop = false;

  void work(int worker) {
    for (;;) {
      int t = next.fetch_add(1);
      if (t >= tasks) break;
      (*fn)(t, worker);
    }
  }

  void helper(int index) {
    uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      wake.wait(lock, [&] { return stop || generation != seen; });
      if (stop) return;
      seen = generation;
      if (index >= active_workers) continue;
      ++running;
      lock.unlock();
      work(index + 1);
      lock.lock();
      if (--running == 0) done.notify_all();
    }
  }
};

ThreadPool::ThreadPool() : impl_(new Impl) {
  int n = int(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 0; i + 1 < n; ++i) impl_->threads.emplace_back([this, i] { impl_->helper(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->wake.notify_all();
  for (auto& t : impl_->threads) t.join();
  delete impl_;
}

ThreadPool& ThreadPool::shared() {
  static ThreadPool pool;
  return pool;
}

int ThreadPool::max_workers() const { return int(impl_->threads.size()) + 1; }

void ThreadPool::run(int tasks, int workers, const std::function<void(int, int)>& fn) {
  workers = std::max(1, std::min(workers, max_workers()));
  if (workers == 1 || tasks <= 1) {
    for (int t = 0; t < tasks; ++t) fn(t, 0);
    return;
  }
  std::lock_guard<std::mutex> run_lock(impl_->run_mutex);
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->fn = &fn;
    impl_->tasks = tasks;
    impl_->active_workers = workers - 1;
    impl_->next = 0;
    ++impl_->generation;
  }
  impl_->wake.notify_all();
  impl_->work(0);
  std::unique_lock<std::mutex> lock(impl_->mutex);
  // Wait until every helper that joined has finished; helpers that wake late find no task.
  impl_->done.wait(lock, [&] { return impl_->running == 0 && impl_->next >= tasks; });
  impl_->fn = nullptr;
}

}  // namespace fragcheck::interp
