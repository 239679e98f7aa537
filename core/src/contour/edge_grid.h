// Private to the decimation: a uniform grid over a changing set of edges, for the
// simplicity constraint of paper section 4.2 (no new edge may touch another).
#pragma once

#include <cstddef>
#include <vector>

#include "tutrace/geometry.h"
#include "support/uniform_grid.h"

namespace tutrace::detail {

// Uniform grid over the current edges (keyed by their first vertex), each edge listed in
// every cell its bounding box overlaps. Edges never exceed d_max, so with cells of about
// d_max an edge touches at most 2 x 2 cells and every lookup stays local. A cell is a
// doubly linked list of nodes from one pool (no allocation per cell), and the nodes of
// one edge are chained too, so removing an edge unlinks them without finding its cells
// or searching them (lists, not CellBuckets: edges come and go with every collapse). The
// queries only ask whether any listed edge passes a test, so the order within a cell is
// free.
class EdgeGrid {
 public:
  EdgeGrid(Vec2 lo, Vec2 hi, double cell, std::size_t keys)
      : grid_(lo.x, lo.y, hi.x, hi.y, cell), head_(grid_.cellCount(), kNone), first_(keys, kNone) {
    nodes_.reserve(2 * keys);
  }
  void insert(int key, Vec2 a, Vec2 b) {
    int& first = first_[static_cast<std::size_t>(key)];
    grid_.anyCellUnder(a, b, [&](int cell) {
      int& head = head_[static_cast<std::size_t>(cell)];
      int node = free_;
      if (node != kNone) {
        free_ = nodes_[static_cast<std::size_t>(node)].next;
        nodes_[static_cast<std::size_t>(node)] = {key, head, -1 - cell, first};
      } else {
        node = static_cast<int>(nodes_.size());
        nodes_.push_back({key, head, -1 - cell, first});
      }
      if (head != kNone) nodes_[static_cast<std::size_t>(head)].prev = node;
      head = node;
      first = node;
      return false;
    });
  }
  void remove(int key) {
    int& first = first_[static_cast<std::size_t>(key)];
    for (int node = first; node != kNone;) {
      Node& n = nodes_[static_cast<std::size_t>(node)];
      (n.prev < 0 ? head_[static_cast<std::size_t>(-1 - n.prev)] : nodes_[static_cast<std::size_t>(n.prev)].next) = n.next;
      if (n.next != kNone) nodes_[static_cast<std::size_t>(n.next)].prev = n.prev;
      const int next_of_key = n.same_key;
      n.next = free_;
      free_ = node;
      node = next_of_key;
    }
    first = kNone;
  }
  // Calls f(key, other key) for every pair of edges listed in the same cell (a pair may
  // be seen more than once); stops and returns true as soon as f does.
  template <class F>
  bool anyPair(F f) const {
    for (int head : head_)
      for (int x = head; x != kNone; x = nodes_[static_cast<std::size_t>(x)].next)
        for (int y = nodes_[static_cast<std::size_t>(x)].next; y != kNone; y = nodes_[static_cast<std::size_t>(y)].next)
          if (f(nodes_[static_cast<std::size_t>(x)].key, nodes_[static_cast<std::size_t>(y)].key)) return true;
    return false;
  }
  // Calls f(key) for every edge in the cells under the box of [a, b] (an edge may be
  // seen more than once); stops and returns true as soon as f does.
  template <class F>
  bool any(Vec2 a, Vec2 b, F f) {
    return grid_.anyCellUnder(a, b, [&](int cell) {
      for (int node = head_[static_cast<std::size_t>(cell)]; node != kNone; node = nodes_[static_cast<std::size_t>(node)].next)
        if (f(nodes_[static_cast<std::size_t>(node)].key)) return true;
      return false;
    });
  }

 private:
  static constexpr int kNone = -1;
  struct Node {
    int key;
    int next;      // next node of the same cell (or of the free list)
    int prev;      // previous node of the same cell, or -1 - cell for the first
    int same_key;  // next node of the same edge
  };
  GridLayout grid_;
  std::vector<int> head_;   // per cell: its first node
  std::vector<Node> nodes_;
  int free_ = kNone;        // removed nodes, for reuse
  std::vector<int> first_;  // per key: the first of its nodes
};

}  // namespace tutrace::detail
