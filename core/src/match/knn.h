// Private k-nearest-neighbour index over 2-D points (a uniform grid of buckets).
// Lives in core/src: only the matching stage uses it.
#pragma once

#include <cmath>
#include <vector>

#include "tutrace/geometry.h"
#include "support/uniform_grid.h"

namespace tutrace {

struct Neighbor {
  int index = -1;
  double squared_distance = 0.0;
};

// What a hinted nearest() query learnt beyond its answer, kept for the next query of
// the same moving point (an ICP source vertex): every point but `answer` lies at
// least `others` (a distance, not squared) from `query`.
struct NearestMemo {
  Vec2 query;
  int answer = -1;      // -1: nothing known yet
  double others = 0.0;
};

// Static index over a copy of the points. Queries are exact and deterministic:
// neighbours come sorted by (squared distance, index), so equal distances are
// resolved towards the lower index whatever the layout. Squared distances are
// squaredNorm(point - query), bit for bit.
//
// The points are bucketed in a grid of about one cell per point over their bounding
// box; a query visits rings of cells around its own, nearest first, and stops once
// the next ring lies farther than the k-th neighbour found. On contours (points
// along a curve) a query reads a handful of cells, several times cheaper than a
// kd-tree descent at the few hundred points a contour has.
class KnnIndex2 {
 public:
  // many_hinted_queries: also find each point's clearances (one sweep over the pairs of
  // points in neighbouring cells, a search for the few it leaves open), which answer
  // hinted nearest() queries close to their hint at once (ICP).
  explicit KnnIndex2(const std::vector<Vec2>& points, bool many_hinted_queries = false);

  int size() const { return static_cast<int>(points_.size()); }

  // The min(k, size()) nearest points to `query`, written to `out` (cleared first).
  // Same result with a `hint` (a valid index, or -1 for none), faster when the
  // points around it in index order are near the query (the previous answer on a
  // contour): their distances bound the search from the start.
  void kNearest(Vec2 query, int k, std::vector<Neighbor>& out, int hint = -1) const;

  // The nearest point; index -1 when the index is empty.
  Neighbor nearest(Vec2 query) const;
  // Same result, faster when `hint` (a valid index) is already close to the answer:
  // its distance bounds the search from the start (e.g. the previous ICP match).
  // The common early answer is inline: a call would cost about as much as its test.
  Neighbor nearest(Vec2 query, int hint) const {
    const double d2 = squaredNorm(points_[hint] - query);
    if (d2 < solo_[hint] || alone(query, hint, d2)) return {hint, d2};  // no other point can be as near
    return nearestBeyond(query, {hint, d2});
  }
  // Same result again, for a point that moves a little between queries: `memo` holds
  // what this point's previous query learnt (default-constructed at first) and is
  // updated. Pass the previous answer as `hint` (at first, any valid index): if it is
  // still nearer than `memo`'s bound on the other points, minus the distance moved
  // (triangle inequality), it is answered at once. The bound is kept a little inside
  // the true one, so the rounding of the distances compared cannot make another point
  // tie or win.
  Neighbor nearest(Vec2 query, int hint, NearestMemo& memo) const {
    const double d2 = squaredNorm(points_[hint] - query);
    if (d2 < solo_[hint] || alone(query, hint, d2) ||
        (memo.answer == hint && std::sqrt(d2) + norm(query - memo.query) < memo.others))
      return {hint, d2};
    return nearestTwo(query, {hint, d2}, memo);
  }

 private:
  // Whether point i, at squared distance d2 from `query`, is surely the nearest by its
  // clearance beyond its neighbours in index order (apart_), nearer than both of them
  // outright (a tie goes to the general search, which breaks it by index).
  bool alone(Vec2 query, int i, double d2) const {
    if (!(d2 < apart_[i])) return false;
    const int n = size();
    return d2 < squaredNorm(points_[i > 0 ? i - 1 : n - 1] - query) &&
           d2 < squaredNorm(points_[i + 1 < n ? i + 1 : 0] - query);
  }
  // Offers to out[0 .. *count) (sorted, at most `capacity`) the points of the cells
  // that may hold an answer: those the disk of squared radius `radius2` touches when
  // it is finite (it must hold every answer), otherwise rings of cells around
  // `query`, nearest ring first, until the next ring lies farther than the
  // capacity-th neighbour held.
  void search(Vec2 query, double radius2, Neighbor* out, int capacity, int* count) const;
  // The nearest point, searched within the distance of `hint` (a point and its distance).
  Neighbor nearestBeyond(Vec2 query, Neighbor hint) const;
  // The nearest point, with the second nearest, which fills `memo`. The hint is often a
  // contour neighbour's answer (ICP's first pass), a vertex or so away: downhill from
  // it along the contour, the point reached may be answered at once (solo_, apart_), and
  // otherwise bounds the search more tightly.
  Neighbor nearestTwo(Vec2 query, Neighbor hint, NearestMemo& memo) const;

  std::vector<Vec2> points_;     // as given
  detail::GridLayout grid_;      // over the bounding box
  double slack_ = 0.0;           // rounding allowance on ring distances
  detail::CellBuckets cells_;    // the point indices of each cell, ascending
  std::vector<Vec2> sorted_;     // points_[cells_.items[k]]
  std::vector<double> solo_;     // [n] squared radius around point i where i is surely the nearest (or 0)
  std::vector<double> apart_;    // [n] the same, if i is nearer than points i - 1 and i + 1 (or 0)
};

}  // namespace tutrace
