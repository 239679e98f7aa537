// Private helper: a uniform grid over the edges of one closed polygon, for local
// crossing queries and point-to-polygon distances in O(1) typical time.
#pragma once

#include <cstdint>
#include <vector>

#include "tutrace/geometry.h"

namespace tutrace::detail {

class SegmentGrid {
 public:
  SegmentGrid() = default;
  // `cell` <= 0 picks twice the mean edge length.
  explicit SegmentGrid(const Polygon& polygon, double cell = 0.0);

  // Edge indices i (joining vertex i to i+1) whose cells meet the box of [a, b]; each once.
  void candidates(Vec2 a, Vec2 b, std::vector<int>& r_edges) const;
  // True when [a, b] properly crosses an edge outside the circular edge range
  // [skip_first, skip_first + skip_count).
  bool crossesOutside(Vec2 a, Vec2 b, int skip_first, int skip_count) const;
  // Distance from p to the polygon's boundary (infinity for an empty polygon). With
  // `floor`, stops at the first edge found within `floor` and returns that edge's
  // distance: the exact distance whenever it is above `floor`, at most `floor`
  // otherwise (a running maximum needs nothing more, and most queries then stop in
  // the first cell).
  double distanceTo(Vec2 p, double floor = -1.0) const;

 private:
  std::int64_t cellX(double x) const;
  std::int64_t cellY(double y) const;
  const Polygon* polygon_ = nullptr;
  double cell_ = 1.0;
  double min_x_ = 0.0, min_y_ = 0.0;
  std::int64_t columns_ = 0, rows_ = 0;
  std::vector<int> cell_start_;  // CSR over cells
  std::vector<int> cell_edges_;
  // Per-edge visit stamps for de-duplication: one grid must not be queried by two
  // threads at once (callers split work by frame, one grid per frame).
  mutable std::vector<std::uint32_t> stamp_;
  mutable std::uint32_t current_stamp_ = 0;
};

}  // namespace tutrace::detail
