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
  // Distance from p to the polygon's boundary (infinity for an empty polygon).
  double distanceTo(Vec2 p) const;

 private:
  std::int64_t cellX(double x) const;
  std::int64_t cellY(double y) const;
  const Polygon* polygon_ = nullptr;
  double cell_ = 1.0;
  double min_x_ = 0.0, min_y_ = 0.0;
  std::int64_t columns_ = 0, rows_ = 0;
  std::vector<int> cell_start_;  // CSR over cells
  std::vector<int> cell_edges_;
  mutable std::vector<std::uint32_t> stamp_;  // per-edge visit stamps for de-duplication
  mutable std::uint32_t current_stamp_ = 0;
};

}  // namespace tutrace::detail
