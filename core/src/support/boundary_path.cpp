#include "support/boundary_path.h"

#include <algorithm>
#include <cmath>

namespace tutrace::detail {

BoundaryPath::BoundaryPath(const Polygon& boundary) : polygon_(&boundary) {}

Vec2 BoundaryPath::direction(int edge) const {
  const Polygon& b = *polygon_;
  const Vec2 d = b[edge + 1 < size() ? edge + 1 : 0] - b[edge];
  const double length = norm(d);
  return length > 0.0 ? (1.0 / length) * d : Vec2{0.0, 0.0};
}

void BoundaryPath::consider(Vec2 p, int edge, BoundaryHit& best) const {
  const Polygon& b = *polygon_;
  const Vec2 a = b[edge], ab = b[edge + 1 < size() ? edge + 1 : 0] - a;
  const double d2 = segmentDistanceSquared(p, a, ab, squaredNorm(ab));
  if (d2 < best.squared_distance) {
    best.edge = edge;
    best.squared_distance = d2;
  }
}

BoundaryHit BoundaryPath::nearestOnEdges(Vec2 p, long first, int count) const {
  BoundaryHit best;
  best.squared_distance = 1e300;
  const long n = size();
  if (n == 0) return best;
  long e = ((first % n) + n) % n;
  for (int k = 0; k < count && k < n; ++k) {
    consider(p, static_cast<int>(e), best);
    if (++e == n) e = 0;
  }
  const Polygon& b = *polygon_;
  const Vec2 a = b[best.edge], ab = b[best.edge + 1 < n ? best.edge + 1 : 0] - a;
  const double len2 = squaredNorm(ab);
  best.point = len2 > 0.0 ? a + std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) * ab : a;
  best.tangent = direction(best.edge);
  // A zero-length edge has no direction: take the next one that has.
  for (long k = 1; k < n && best.tangent == Vec2{0.0, 0.0}; ++k) best.tangent = direction(static_cast<int>((best.edge + k) % n));
  return best;
}

BoundaryHit BoundaryPath::nearest(const SegmentGrid& grid, Vec2 p) const {
  BoundaryHit best;
  best.squared_distance = 1e300;
  if (empty()) return best;
  const double d = grid.distanceTo(p) + 1e-9;
  grid.forEachCandidate(p - Vec2{d, d}, p + Vec2{d, d}, [&](int e) {
    consider(p, e, best);
    return false;
  });
  return nearestOnEdges(p, best.edge, 1);
}

int nearestBoundaryIndex(const SegmentGrid& grid, const Polygon& boundary, Vec2 p) {
  // The grid answers distances; the index comes from the candidates of a box that
  // surely holds the nearest edge. Ties go to the lower index, so the order of the
  // candidates does not matter.
  const double d = grid.distanceTo(p);
  int best = 0;
  double best_d = 1e300;
  const int n = static_cast<int>(boundary.size());
  grid.forEachCandidate(p - Vec2{d + 1e-9, d + 1e-9}, p + Vec2{d + 1e-9, d + 1e-9}, [&](int e) {
    for (int k : {e, e + 1 < n ? e + 1 : 0}) {
      const double dk = squaredNorm(boundary[k] - p);
      if (dk < best_d || (dk == best_d && k < best)) { best_d = dk; best = k; }
    }
    return false;
  });
  return best;
}

}  // namespace tutrace::detail
