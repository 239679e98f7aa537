// Private k-nearest-neighbour index over 2-D points (a thin wrapper around nanoflann).
// Lives in core/src so nanoflann never reaches a public header.
#pragma once

#include <memory>
#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {

struct Neighbor {
  int index = -1;
  double squared_distance = 0.0;
};

// Static kd-tree over a copy of the points. Queries are exact and deterministic:
// neighbours come sorted by (squared distance, index), so equal distances are
// resolved towards the lower index whatever the tree layout.
class KdTree2 {
 public:
  explicit KdTree2(const std::vector<Vec2>& points);
  ~KdTree2();
  KdTree2(const KdTree2&) = delete;
  KdTree2& operator=(const KdTree2&) = delete;
  KdTree2(KdTree2&&) noexcept;
  KdTree2& operator=(KdTree2&&) noexcept;

  int size() const;

  // The min(k, size()) nearest points to `query`, written to `out` (cleared first).
  void kNearest(Vec2 query, int k, std::vector<Neighbor>& out) const;

  // The nearest point; index -1 when the tree is empty.
  Neighbor nearest(Vec2 query) const;
  // Same result, faster when `hint` (a valid index) is already close to the answer:
  // its distance bounds the search from the start (e.g. the previous ICP match).
  Neighbor nearest(Vec2 query, int hint) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tutrace
