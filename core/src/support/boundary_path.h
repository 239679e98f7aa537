// Private helper: a closed traced boundary walked by arc length, for stages that move
// points along it (re-placement finds spans, tracking slides vertices).
#pragma once

#include <vector>

#include "support/segment_grid.h"
#include "tutrace/geometry.h"

namespace tutrace::detail {

class BoundaryPath {
 public:
  // The polygon must outlive the path.
  explicit BoundaryPath(const Polygon& boundary);
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  int vertexCount() const { return static_cast<int>(polygon_->size()); }
  bool empty() const { return polygon_->size() < 2 || !(length() > 0.0); }
  // Arc length of point t in [0, 1] along edge e (vertex e to e + 1).
  double arcAt(int edge, double t) const;
  // The point and the unit tangent at arc length s, taken modulo the length.
  Vec2 pointAt(double s) const;
  Vec2 tangentAt(double s) const;
  // Arc length (in [s0, s1], s1 - s0 below the length) of the point of the stretch
  // [s0, s1] nearest to p.
  double nearestInStretch(Vec2 p, double s0, double s1) const;
  // Arc length in [0, length) of the point of the whole boundary nearest to p.
  double nearestArc(const SegmentGrid& grid, Vec2 p) const;

 private:
  int edgeAt(double wrapped) const;
  double wrap(double s) const;
  const Polygon* polygon_;
  std::vector<double> cumulative_;  // [n + 1] arc length at each vertex, the last the whole length
};

// Index of the boundary vertex nearest to p (ties to the lower index).
int nearestBoundaryIndex(const SegmentGrid& grid, const Polygon& boundary, Vec2 p);

}  // namespace tutrace::detail
