#include "support/parallel.h"

#include <algorithm>
#include <thread>

namespace tutrace::detail {

// One parallel loop, on its caller's stack. `active` (under the pool's mutex) counts
// the workers inside it: the caller waits for none before the loop goes out of scope.
struct WorkerPool::Loop {
  int count = 0;
  void (*call)(void*, int) = nullptr;
  void* context = nullptr;
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  int active = 0;

  void work(int first = -1) {
    auto item = [this](int i) { call(context, i); };
    runItems(next, count, item, error_mutex, error, first);
  }
};

WorkerPool& WorkerPool::shared() {
  static WorkerPool* const pool = new WorkerPool;  // intentionally never deleted
  return *pool;
}

WorkerPool::WorkerPool() {
  const unsigned cores = std::thread::hardware_concurrency();
  for (unsigned t = 1; t < cores; ++t) {
    try {
      std::thread(&WorkerPool::workerMain, this).detach();
      ++workers_;
    } catch (const std::system_error&) {
      break;  // no more threads to be had: loops run on fewer (at least their caller)
    }
  }
}

void WorkerPool::workerMain() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [&] { return !open_.empty(); });
    // The newest loop first: a loop nested in another's item finishes sooner, which
    // frees the item that waits for it.
    Loop& loop = *open_.back();
    ++loop.active;
    lock.unlock();
    loop.work();
    lock.lock();
    // Its items are all handed out: no other worker need look at it.
    const auto it = std::find(open_.begin(), open_.end(), &loop);
    if (it != open_.end()) open_.erase(it);
    if (--loop.active == 0) finished_.notify_all();
  }
}

void WorkerPool::run(int count, void (*call)(void*, int), void* context) {
  Loop loop;
  loop.count = count;
  loop.call = call;
  loop.context = context;
  // Item 0 is the caller's, claimed before any worker can see the loop.
  loop.next = 1;
  if (workers_ > 0) {
    {
      std::lock_guard lock(mutex_);
      open_.push_back(&loop);
    }
    // Waking more workers than items beyond the caller's first would only have them
    // find the loop taken.
    if (count - 1 >= static_cast<int>(workers_)) work_.notify_all();
    else
      for (int i = 0; i < count - 1; ++i) work_.notify_one();
  }
  loop.work(0);
  if (workers_ > 0) {
    std::unique_lock lock(mutex_);
    const auto it = std::find(open_.begin(), open_.end(), &loop);
    if (it != open_.end()) open_.erase(it);  // no worker joins it from now on
    finished_.wait(lock, [&] { return loop.active == 0; });
  }
  if (loop.error) std::rethrow_exception(loop.error);
}

}  // namespace tutrace::detail
