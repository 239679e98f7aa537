// Private helpers: parallelFor runs body(i) for i in [0, count) on the machine's cores,
// SharedLoop lets threads join a loop another one runs, CountedProgress reports from
// either. The first exception thrown by any item is rethrown on the calling thread
// once all stop.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

#include "tutrace/progress.h"

namespace tutrace::detail {

// Items handed out one at a time from `next` until `count`, after item `first` if it
// is one the caller already claimed; the first exception is kept in r_error (under
// `mutex`) and stops the handing out. One thread's share of a loop.
template <typename Body>
void runItems(std::atomic<int>& next, int count, Body& body, std::mutex& mutex, std::exception_ptr& r_error,
              int first = -1) {
  for (int i = first >= 0 ? first : next++; i < count; i = next++) {
    try {
      body(i);
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!r_error) r_error = std::current_exception();
      next = count;
    }
  }
}

// Worker threads kept for the whole process, one per core beyond the first: starting
// a thread costs about 60 us on the machines measured, and a pipeline run has some 20
// parallel loops, many of them (temporal pruning's levels) far shorter than that.
// Each loop is run by its caller, joined by whichever workers are idle, so loops may
// nest and any number of threads may run loops at once.
class WorkerPool {
 public:
  // The process's pool (created on first use, never destroyed: workers may still be
  // idle in it while static destructors run).
  static WorkerPool& shared();
  // Runs call(context, i) for i in [0, count), count >= 1, on the calling thread and
  // idle workers, item 0 always on the calling thread; returns once every item is
  // done, rethrowing the first exception an item threw.
  void run(int count, void (*call)(void*, int), void* context);

 private:
  struct Loop;
  WorkerPool();
  void workerMain();

  std::size_t workers_ = 0;
  std::mutex mutex_;
  std::condition_variable work_;      // a loop was opened
  std::condition_variable finished_;  // a worker left a loop
  std::vector<Loop*> open_;           // loops with items left, newest last
};

template <typename Body>
void parallelFor(int count, Body&& body) {
  if (count <= 0) return;
  if (count == 1) {  // no thread to wake: the item runs here, exceptions as they are
    body(0);
    return;
  }
  using Fn = std::remove_reference_t<Body>;
  WorkerPool::shared().run(
      count, [](void* context, int i) { (*static_cast<Fn*>(context))(i); },
      const_cast<void*>(static_cast<const void*>(std::addressof(body))));
}

// A loop over [0, count) run by one thread (run) that other threads may join while it
// lasts (help): for work started in the background that the caller, once free, helps
// finish instead of waiting for it. Each item runs once, on whichever thread takes it.
// One run() per loop; help() before run() has started, or after it is over, returns
// at once (so a caller that came too early just waits for the owner instead).
class SharedLoop {
 public:
  // Runs items of body over [0, count) until none is left, waits for those that helpers
  // took, and rethrows the first exception any item threw. Nothing when stopped.
  void run(int count, const std::function<void(int)>& body) {
    {
      std::lock_guard lock(mutex_);
      if (stopped_) return;
      count_ = count;
      body_ = &body;
    }
    work(body);
    std::unique_lock lock(mutex_);
    helpers_done_.wait(lock, [&] { return helpers_ == 0; });
    body_ = nullptr;
    if (error_) std::rethrow_exception(error_);
  }

  // Runs items until none is left.
  void help() {
    const std::function<void(int)>* body = nullptr;
    {
      std::lock_guard lock(mutex_);
      body = body_;
      if (body) ++helpers_;
    }
    if (!body) return;
    work(*body);
    std::lock_guard lock(mutex_);
    if (--helpers_ == 0) helpers_done_.notify_all();
  }

  // Hands out no further item (those running finish), for a caller that abandons the
  // loop's result: run() then returns early, its work incomplete.
  void stop() {
    std::lock_guard lock(mutex_);
    stopped_ = true;
    next_ = count_;
  }

 private:
  void work(const std::function<void(int)>& body) { runItems(next_, count_, body, mutex_, error_); }

  int count_ = 0;  // set by run() before any item is handed out
  std::atomic<int> next_{0};
  std::mutex mutex_;
  std::condition_variable helpers_done_;
  const std::function<void(int)>* body_ = nullptr;
  int helpers_ = 0;
  bool stopped_ = false;
  std::exception_ptr error_;
};

// Progress from parallelFor bodies, one call per finished item. The callback need not
// be thread-safe (the CLI's progress bar is not; the race was found by scripts/tsan.sh),
// so calls are serialised, and counted under the same lock so fractions stay monotone.
class CountedProgress {
 public:
  // Reports scale * (items done) / total.
  CountedProgress(const Progress& progress, int total, double scale = 1.0)
      : progress_(progress), total_(std::max(1, total)), scale_(scale) {}
  void itemDone() {
    std::lock_guard lock(mutex_);
    progress_.report(scale_ * static_cast<double>(++done_) / static_cast<double>(total_));
  }

 private:
  const Progress& progress_;
  const int total_;
  const double scale_;
  std::mutex mutex_;
  int done_ = 0;
};

}  // namespace tutrace::detail
