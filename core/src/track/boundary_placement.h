// Private to tracking: where on a frame's traced boundary the carried vertices stand.
// Each vertex may take any boundary point within `window` points of its untangled
// position (so the coverage untangling chose is kept) or of where the object's motion
// carried it; the choice minimises, over the
// whole cycle at once (dynamic programming along the cycle), the polygon's fit to the
// boundary (each edge's summed squared distance of the boundary points it spans) plus
// `material_weight` times each vertex's squared distance from where the object's
// motion carried it. Where a feature (a corner, a tip) anchors a vertex the fit term
// is sharp and wins; along smooth stretches it is flat and the vertex follows the
// material. Vertices keep their cyclic order.
#pragma once

#include <vector>

#include "tutrace/geometry.h"


namespace tutrace::detail {

// Summed squared distances of boundary points to chords, in O(1) from prefix sums.
class ChordCost {
 public:
  ChordCost() = default;
  explicit ChordCost(const Polygon& boundary) { assign(boundary); }
  // Re-indexes another boundary, keeping the buffers (one object serves every frame).
  void assign(const Polygon& boundary);
  int size() const { return m_; }
  // Boundary point of unwrapped index k (any integer).
  Vec2 point(long k) const;
  // Sum over the boundary points strictly between unwrapped indices u <= v (v - u < size)
  // of the squared distance to the line through points u and v.
  double cost(long u, long v) const;

 private:
  long wrap(long k) const;  // k modulo the size
  int m_ = 0;
  Vec2 origin_;                 // the points relative to it, for precision
  std::vector<Vec2> points_;    // [m] relative
  struct Sums {
    double x, y, xx, xy, yy;
  };
  std::vector<Sums> sums_;  // [2m + 1] prefix sums over two turns
};

// anchors: unwrapped boundary indices of the untangled vertices, in cyclic order
// (non-decreasing after this call's own clamp, within one turn); centres: the boundary
// points nearest to where the motion carried each vertex, unwrapped alike (null: none);
// predictions: those carried positions (null: fit only). Returns unwrapped indices.
// released[i] != 0 drops vertex i's pull to its carried position (may be null).
std::vector<long> placeOnBoundary(const ChordCost& chords, std::vector<long> anchors, const std::vector<long>* centres,
                                  int window, const Vec2* predictions, double material_weight,
                                  const std::vector<char>* released = nullptr);

// The largest distance of a boundary point between unwrapped indices u <= v from the
// chord joining them.
double chordStray(const Polygon& boundary, long u, long v);

}  // namespace tutrace::detail
