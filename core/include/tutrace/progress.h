// Progress reporting and cooperative cancellation shared by every stage.
// A stage reports a fraction in [0, 1] of its own work; Progress::sub maps it into a
// sub-range of the caller's range (Potrace's progress sub-ranges), so inner loops
// never need to know the global scale.
#pragma once

#include <atomic>
#include <functional>
#include <string>

namespace tutrace {

struct Progress {
  // Called with the stage name and the overall fraction done; may be empty.
  std::function<void(const std::string& stage, double fraction)> callback;
  // Set by another thread to ask the running stage to stop; may be null.
  const std::atomic<bool>* cancel_flag = nullptr;
  double range_begin = 0.0;
  double range_end = 1.0;
  std::string stage;

  void report(double fraction) const {
    if (callback) callback(stage, range_begin + (range_end - range_begin) * fraction);
  }
  bool cancelled() const { return cancel_flag && cancel_flag->load(std::memory_order_relaxed); }
  // A Progress for a part of this one's range, [begin, end] in this one's fractions.
  Progress sub(std::string stage_name, double begin, double end) const {
    Progress p = *this;
    p.stage = std::move(stage_name);
    p.range_begin = range_begin + (range_end - range_begin) * begin;
    p.range_end = range_begin + (range_end - range_begin) * end;
    return p;
  }
};

// Thrown by a stage that saw Progress::cancelled(); the pipeline never caches it.
struct Cancelled {};

}  // namespace tutrace
