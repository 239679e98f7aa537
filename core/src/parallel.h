// Private helper: run body(i) for i in [0, count) on the machine's cores. The first
// exception thrown by any call is rethrown on the calling thread once all stop.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "tutrace/progress.h"

namespace tutrace::detail {

template <typename Body>
void parallelFor(int count, Body&& body) {
  const int threads = std::max(1, std::min<int>(count, static_cast<int>(std::thread::hardware_concurrency())));
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        body(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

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
