// Private helper: a uniform grid over the edges of one closed polygon, for local
// crossing queries and point-to-polygon distances in O(1) typical time.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "tutrace/frame_boundaries.h"
#include "tutrace/geometry.h"
#include "support/uniform_grid.h"

namespace tutrace::detail {

// Queries are const and keep no state, so one grid may serve any number of threads
// (the pipeline caches one per frame and shares it between stages).
class SegmentGrid {
 public:
  SegmentGrid() = default;
  // `cell` <= 0 picks twice the mean edge length. The polygon must outlive the grid.
  explicit SegmentGrid(const Polygon& polygon, double cell = 0.0);

  // Calls fn(e) once for each edge index e (joining vertex e to e+1) whose cells meet
  // the box of [a, b], in the order of the first such cell (row-major), until fn
  // returns true. An edge is reported from the top-left cell it shares with the box,
  // which de-duplicates it without per-query state.
  template <typename Fn>
  void forEachCandidate(Vec2 a, Vec2 b, Fn&& fn) const;
  // The same edges, collected.
  void candidates(Vec2 a, Vec2 b, std::vector<int>& r_edges) const;
  // True when [a, b] properly crosses an edge outside the circular edge range
  // [skip_first, skip_first + skip_count).
  bool crossesOutside(Vec2 a, Vec2 b, int skip_first, int skip_count) const;
  // The same for the fan of chords from vertex u to u + s, s = 2..max_step, each
  // skipping the edges it replaces (u..u+s-1): sets r_crosses[s - 2] when crossesOutside(
  // vertex u, vertex u + s, u, s), from one pass over the cells of their joint box. A
  // chord whose entry is already set is not tested (nor counted in the box).
  void fanCrossesOutside(int u, int max_step, char* r_crosses) const;
  // Distance from p to the polygon's boundary (infinity for an empty polygon). With
  // `floor`, stops at the first edge found within `floor` and returns that edge's
  // distance: the exact distance whenever it is above `floor`, at most `floor`
  // otherwise (a running maximum needs nothing more, and most queries then stop in
  // the first cell).
  double distanceTo(Vec2 p, double floor = -1.0) const;
  // An upper bound on distanceTo(p), in O(1), with enough slack that distanceTo(p, d)
  // surely stops within d for any d at or above it (infinity outside the grid or far
  // from the boundary). Lets a caller that only needs "within d" skip the query.
  double distanceBound(Vec2 p) const;


 private:
  static constexpr double kMaxCellsPerSide = 4096.0;
  struct CellRange {
    std::int16_t x0, y0, x1, y1;  // inclusive
  };
  static_assert(kMaxCellsPerSide + 1 <= std::numeric_limits<std::int16_t>::max(), "cell indices must fit CellRange");
  // Squared distance from p to edge e, exactly as pointSegmentDistanceSquared. Computed
  // from the polygon at each query rather than stored: a stored copy would double the
  // memory the pipeline's per-frame boundary indexes take (and page in).
  double squaredDistance(Vec2 p, int e) const;
  void computeDistanceBounds(const std::vector<std::int32_t>& vertex_cell);

  const Polygon* polygon_ = nullptr;
  GridLayout grid_;  // no cells for an empty polygon
  Vec2 reach_{0.0, 0.0};             // longest edge extent in x and in y, plus a rounding margin
  CellBuckets cells_;                // the edges of each cell, ascending
  std::vector<CellRange> edge_cells_;  // [n]: the cells each edge's bounding box covers
  // Row-major over blocks of kBoundBlock x kBoundBlock cells: an upper bound on the
  // distance from any point of each block to the boundary.
  static constexpr int kBoundBlock = 2;
  std::size_t bound_columns_ = 0;
  std::vector<float> bound_;
};

// Inline: called once per sample in temporal pruning. Inside the grid the block's bound
// holds for p up to rounding far below its slack; outside it no block's bound applies.
inline double SegmentGrid::distanceBound(Vec2 p) const {
  const double qx = (p.x - grid_.min_x) / grid_.cell, qy = (p.y - grid_.min_y) / grid_.cell;
  if (!(qx >= 0.0 && qx < static_cast<double>(grid_.columns) && qy >= 0.0 &&
        qy < static_cast<double>(grid_.rows)))
    return std::numeric_limits<double>::infinity();  // also for an empty polygon (no cells)
  return bound_[static_cast<std::size_t>(qy) / kBoundBlock * bound_columns_ + static_cast<std::size_t>(qx) / kBoundBlock];
}

template <typename Fn>
void SegmentGrid::forEachCandidate(Vec2 a, Vec2 b, Fn&& fn) const {
  if (edge_cells_.empty()) return;
  const std::int64_t x0 = grid_.column(std::min(a.x, b.x)), x1 = grid_.column(std::max(a.x, b.x));
  const std::int64_t y0 = grid_.row(std::min(a.y, b.y)), y1 = grid_.row(std::max(a.y, b.y));
  const std::int64_t columns = grid_.columns;
  for (std::int64_t cy = y0; cy <= y1; ++cy)
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      const std::int64_t c = cy * columns + cx;
      for (int k = cells_.start[c]; k < cells_.start[c + 1]; ++k) {
        const int e = cells_.items[k];
        // The top-left cell shared by the edge's cells and the box's.
        if (std::max<std::int64_t>(edge_cells_[e].x0, x0) == cx && std::max<std::int64_t>(edge_cells_[e].y0, y0) == cy)
          if (fn(e)) return;
      }
    }
}

}  // namespace tutrace::detail

namespace tutrace {

// One grid per frame, with the cell size both boundary stages were tuned with (the
// floored distance queries return the first edge found, so the cell size is part of
// their results).
struct FrameBoundaries::Index {
  static constexpr double kCell = 4.0;  // px
  std::vector<detail::SegmentGrid> grids;
};

}  // namespace tutrace
