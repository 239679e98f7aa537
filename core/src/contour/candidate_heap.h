// Private to the decimation: the priority queue of paper section 4.2's greedy edge
// collapse, cheapest candidate first, one entry per vertex, updated in place.
#pragma once

#include <cstddef>
#include <vector>

namespace tutrace::detail {

// Min-heap of at most one queued collapse per vertex, keyed by (cost, vertex): the
// cheapest on top, ties to the lower vertex index, so the order is deterministic. An
// entry moves in place when its vertex's window changes (no stale entries to skip).
class CandidateHeap {
 public:
  explicit CandidateHeap(int vertices) : slot_(static_cast<std::size_t>(vertices), kAbsent) {
    heap_.reserve(static_cast<std::size_t>(vertices));
  }
  bool empty() const { return heap_.empty(); }
  int top() const { return heap_.front().v; }
  // Queues v at `cost`, or moves it there if already queued.
  void set(int v, double cost) {
    int& slot = slot_[static_cast<std::size_t>(v)];
    if (slot == kAbsent) {
      slot = static_cast<int>(heap_.size());
      heap_.push_back({cost, v});
    } else {
      // Same key (a neighbour's collapse changed only the window): no sift would move it.
      if (heap_[static_cast<std::size_t>(slot)].cost == cost) return;
      heap_[static_cast<std::size_t>(slot)].cost = cost;
    }
    siftDown(siftUp(slot));
  }
  void erase(int v) {
    const int slot = slot_[static_cast<std::size_t>(v)];
    if (slot == kAbsent) return;
    slot_[static_cast<std::size_t>(v)] = kAbsent;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (last.v == v) return;
    place(last, slot);
    siftDown(siftUp(slot));
  }

 private:
  static constexpr int kAbsent = -1;
  struct Entry {  // the key inline, so comparisons need no lookup
    double cost;
    int v;
  };
  // The same order as a.cost != b.cost ? a.cost < b.cost : a.v < b.v (NaN included),
  // with the usual case, different costs, on one compare.
  static bool before(const Entry& a, const Entry& b) { return a.cost < b.cost || (a.cost == b.cost && a.v < b.v); }
  void place(const Entry& e, int slot) {
    heap_[static_cast<std::size_t>(slot)] = e;
    slot_[static_cast<std::size_t>(e.v)] = slot;
  }
  int siftUp(int slot) {
    const Entry e = heap_[static_cast<std::size_t>(slot)];
    while (slot > 0) {
      const int parent = (slot - 1) / 2;
      if (!before(e, heap_[static_cast<std::size_t>(parent)])) break;
      place(heap_[static_cast<std::size_t>(parent)], slot);
      slot = parent;
    }
    place(e, slot);
    return slot;
  }
  void siftDown(int slot) {
    const Entry e = heap_[static_cast<std::size_t>(slot)];
    const int size = static_cast<int>(heap_.size());
    for (;;) {
      int child = 2 * slot + 1;
      if (child >= size) break;
      if (child + 1 < size && before(heap_[static_cast<std::size_t>(child) + 1], heap_[static_cast<std::size_t>(child)])) ++child;
      if (!before(heap_[static_cast<std::size_t>(child)], e)) break;
      place(heap_[static_cast<std::size_t>(child)], slot);
      slot = child;
    }
    place(e, slot);
  }
  std::vector<Entry> heap_;  // heap-ordered by before()
  std::vector<int> slot_;    // per vertex: its index in heap_, or kAbsent
};

}  // namespace tutrace::detail
