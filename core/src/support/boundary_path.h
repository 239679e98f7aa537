// Private helper: nearest points on a closed traced boundary, for stages that move
// points along it (tracking slides vertices, the transform fit aligns to it). Searches
// are by edge index, so a point that moved a little is found again among the few edges
// around where it was.
#pragma once

#include <vector>

#include "support/segment_grid.h"
#include "tutrace/geometry.h"

namespace tutrace::detail {

struct BoundaryHit {
  int edge = 0;      // joins boundary point edge to edge + 1
  Vec2 point;        // the nearest point
  Vec2 tangent{1.0, 0.0};  // the edge's unit direction
  double squared_distance = 0.0;
};

class BoundaryPath {
 public:
  // The polygon must outlive the path.
  explicit BoundaryPath(const Polygon& boundary);
  int size() const { return static_cast<int>(polygon_->size()); }
  bool empty() const { return polygon_->size() < 2; }
  // The nearest point to p on edges first .. first + count - 1 (any integers, taken
  // modulo the size).
  BoundaryHit nearestOnEdges(Vec2 p, long first, int count) const;
  // The nearest point to p on the whole boundary.
  BoundaryHit nearest(const SegmentGrid& grid, Vec2 p) const;

 private:
  void consider(Vec2 p, int edge, BoundaryHit& best) const;
  Vec2 direction(int edge) const;  // unit, zero for a zero-length edge
  // Nothing but the polygon: paths are made per query batch, and allocations here would
  // page in fresh memory for every frame.
  const Polygon* polygon_;
};

// Index of the boundary vertex nearest to p (ties to the lower index).
int nearestBoundaryIndex(const SegmentGrid& grid, const Polygon& boundary, Vec2 p);

}  // namespace tutrace::detail
