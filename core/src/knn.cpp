// KdTree2: nanoflann kd-tree with an exact, index-tie-broken k-nearest result set.
#include "knn.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <nanoflann.hpp>

namespace tutrace {

namespace {

struct PointCloud {
  std::vector<Vec2> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return dim == 0 ? points[i].x : points[i].y; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
                                                 PointCloud, 2, std::uint32_t>;

bool closer(double d_a, std::uint32_t i_a, double d_b, std::uint32_t i_b) {
  return d_a < d_b || (d_a == d_b && i_a < i_b);
}

// Keeps the k smallest (distance, index) pairs, sorted. nanoflann only offers a leaf
// point when its distance is strictly below worstDist(), and prunes subtrees farther
// than worstDist(); reporting the next double above the current worst lets points at
// exactly the worst distance through, so the tie can be broken here by index.
class TieBreakingKnnSet {
 public:
  using DistanceType = double;
  using IndexType = std::uint32_t;

  TieBreakingKnnSet(std::size_t capacity, Neighbor* out) : capacity_(capacity), out_(out) {}
  // Capacity 1, already holding `seed`: only points at least as close are visited.
  TieBreakingKnnSet(Neighbor* out, Neighbor seed) : capacity_(1), count_(1), out_(out) {
    out_[0] = seed;
    updateBound();
  }

  std::size_t size() const { return count_; }
  bool full() const { return count_ == capacity_; }

  bool addPoint(double dist, std::uint32_t index) {
    if (full() && !closer(dist, index, out_[count_ - 1].squared_distance,
                          static_cast<std::uint32_t>(out_[count_ - 1].index)))
      return true;  // nanoflann caches worstDist per leaf, so re-check here
    std::size_t i = full() ? count_ - 1 : count_++;
    while (i > 0 && closer(dist, index, out_[i - 1].squared_distance,
                           static_cast<std::uint32_t>(out_[i - 1].index))) {
      out_[i] = out_[i - 1];
      --i;
    }
    out_[i] = {static_cast<int>(index), dist};
    updateBound();
    return true;
  }

  // Called at every tree node: cached, not recomputed.
  double worstDist() const { return bound_; }

 private:
  void updateBound() {
    if (full())
      bound_ = std::nextafter(out_[count_ - 1].squared_distance, std::numeric_limits<double>::infinity());
  }

  std::size_t capacity_;
  std::size_t count_ = 0;
  Neighbor* out_;
  double bound_ = std::numeric_limits<double>::max();
};

}  // namespace

struct KdTree2::Impl {
  PointCloud cloud;
  Tree tree;
  explicit Impl(const std::vector<Vec2>& points)
      : cloud{points}, tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
};

KdTree2::KdTree2(const std::vector<Vec2>& points) : impl_(std::make_unique<Impl>(points)) {}
KdTree2::~KdTree2() = default;
KdTree2::KdTree2(KdTree2&&) noexcept = default;
KdTree2& KdTree2::operator=(KdTree2&&) noexcept = default;

int KdTree2::size() const { return static_cast<int>(impl_->cloud.points.size()); }

void KdTree2::kNearest(Vec2 query, int k, std::vector<Neighbor>& out) const {
  out.clear();
  const std::size_t capacity = static_cast<std::size_t>(std::clamp(k, 0, size()));
  if (capacity == 0) return;
  out.resize(capacity);
  TieBreakingKnnSet result(capacity, out.data());
  const double q[2] = {query.x, query.y};
  impl_->tree.findNeighbors(result, q, nanoflann::SearchParams());
  out.resize(result.size());
}

Neighbor KdTree2::nearest(Vec2 query) const {
  if (size() == 0) return {};
  Neighbor best;
  TieBreakingKnnSet result(1, &best);
  const double q[2] = {query.x, query.y};
  impl_->tree.findNeighbors(result, q, nanoflann::SearchParams());
  return best;
}

Neighbor KdTree2::nearest(Vec2 query, int hint) const {
  Neighbor best;
  TieBreakingKnnSet result(&best, {hint, squaredNorm(impl_->cloud.points[hint] - query)});
  const double q[2] = {query.x, query.y};
  impl_->tree.findNeighbors(result, q, nanoflann::SearchParams());
  return best;
}

}  // namespace tutrace
