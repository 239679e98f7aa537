// KnnIndex2: uniform-grid buckets with an exact, index-tie-broken k-nearest search.
#include "knn.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tutrace {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool closer(const Neighbor& a, const Neighbor& b) {
  return a.squared_distance < b.squared_distance ||
         (a.squared_distance == b.squared_distance && a.index < b.index);
}

// The `capacity` smallest neighbours offered, sorted (an insertion into a short array).
struct NearestSet {
  Neighbor* out;
  int capacity;
  int count;
  double bound() const { return count < capacity ? kInfinity : out[count - 1].squared_distance; }
  void offer(Neighbor candidate) {
    if (count == capacity && !closer(candidate, out[count - 1])) return;
    int i = count < capacity ? count++ : count - 1;
    for (; i > 0 && closer(candidate, out[i - 1]); --i) out[i] = out[i - 1];
    out[i] = candidate;
  }
};

}  // namespace

KnnIndex2::KnnIndex2(const std::vector<Vec2>& points, bool many_hinted_queries) : points_(points) {
  const int n = size();
  if (n == 0) return;
  const Box box = boundingBox(points_);
  x0_ = box.min_x;
  y0_ = box.min_y;
  const double w = box.max_x - x0_, h = box.max_y - y0_;
  // Cells about as wide as the spacing of consecutive points (a contour's sampling
  // step), or of one point per cell over the bounding box if that is finer.
  double spacing = 0.0;
  for (int i = 0; i < n; ++i) spacing += distance(points_[i], points_[(i + 1) % n]);
  spacing /= n;
  if (w > 0.0 && h > 0.0) cell_ = std::sqrt(w * h / n);
  else if (w > 0.0 || h > 0.0) cell_ = std::max(w, h) / n;
  if (spacing > 0.0) cell_ = std::min(cell_, 2.0 * spacing);
  if (!(cell_ > 0.0) || !std::isfinite(cell_)) cell_ = 1.0;
  auto cells = [&](double extent) { return static_cast<long long>(std::floor(extent / cell_)) + 1; };
  while (cells(w) * cells(h) > 16LL * n + 64) cell_ *= 1.5;  // bounded memory
  nx_ = static_cast<int>(cells(w));
  ny_ = static_cast<int>(cells(h));
  // Far more than the rounding of any coordinate or cell boundary, far below any gap that matters.
  slack_ = 1e-9 * (cell_ + std::abs(x0_) + std::abs(y0_) + w + h);

  // Counting sort by cell; within a cell, by index.
  std::vector<int> cell_of(n);
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int cx = std::min(nx_ - 1, static_cast<int>((points_[i].x - x0_) / cell_));
    const int cy = std::min(ny_ - 1, static_cast<int>((points_[i].y - y0_) / cell_));
    cell_of[i] = cy * nx_ + cx;
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  order_.resize(n);
  sorted_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int at = fill[cell_of[i]]++;
    order_[at] = i;
    sorted_[at] = points_[i];
  }

  // A query closer to point i than half the distance c_i from i to any other point is
  // nearer to i than to any other (triangle inequality): a hinted query that close to
  // its hint is answered at once. Likewise within half the distance from i to any point
  // but its neighbours in index order, if nearer than both of them (apart_): on a
  // contour, about twice as far. Kept a little inside those radii, the margin dwarfs
  // any rounding of the distances compared.
  solo_.assign(n, 0.0);
  apart_.assign(n, 0.0);
  if (n < 2 || !many_hinted_queries) return;
  // Every pair of points in the same or adjacent cells but neighbours in index order,
  // each distance computed once for both points (squaredNorm(a - b) is squaredNorm(b - a)
  // bit for bit). Any point beyond the adjacent cells lies farther than a cell side less
  // the rounding allowance (`conclusive`): a nearer one found is the nearest.
  std::vector<double> apart2(n, kInfinity);  // by position in sorted_
  const Vec2* const at = sorted_.data();
  const int* const index = order_.data();
  double* const found = apart2.data();
  auto pairWith = [&](int k, int from, int to) {
    const int i = index[k];
    for (int l = from; l < to; ++l) {
      if (const int gap = std::abs(index[l] - i); gap == 1 || gap == n - 1) continue;
      const double d2 = squaredNorm(at[l] - at[k]);
      found[k] = std::min(found[k], d2);
      found[l] = std::min(found[l], d2);
    }
  };
  for (int k = 0; k < n; ++k) {
    const int cell = cell_of[index[k]], cx = cell % nx_, cy = cell / nx_;
    pairWith(k, k + 1, cell_start_[cell + 1]);
    // The cells after this one in row order among its neighbours: each pair once.
    if (cx + 1 < nx_) pairWith(k, cell_start_[cell + 1], cell_start_[cell + 2]);
    if (cy + 1 < ny_) {
      const int below = cell + nx_;
      pairWith(k, cell_start_[cx > 0 ? below - 1 : below], cell_start_[cx + 1 < nx_ ? below + 2 : below + 1]);
    }
  }
  const double conclusive = cell_ - slack_;
  const double conclusive2 = conclusive > 0.0 ? conclusive * conclusive : 0.0;
  Neighbor two[2];
  for (int k = 0; k < n; ++k) {
    const int i = index[k];
    const Vec2 p = points_[i];
    const double beside2 = std::min(squaredNorm(points_[i > 0 ? i - 1 : n - 1] - p),
                                    squaredNorm(points_[i + 1 < n ? i + 1 : 0] - p));
    double c2 = std::min(apart2[k], beside2);
    if (!(c2 < conclusive2)) {
      // The nearer neighbour along a contour bounds the search: the disk through it holds
      // i and the point nearest to i.
      int count = 0;
      search(p, beside2, two, 2, &count);
      c2 = two[0].index != i ? two[0].squared_distance : two[1].squared_distance;
    }
    solo_[i] = 0.25 * c2 * (1.0 - 1e-6);
    // On a contour the next point but one is often beyond the adjacent cells: the bound
    // at hand serves rather than a search.
    apart_[i] = 0.25 * std::min(apart2[k], conclusive2) * (1.0 - 1e-6);
  }
}

void KnnIndex2::search(Vec2 query, double radius2, Neighbor* out, int capacity, int* count) const {
  NearestSet set{out, capacity, *count};
  if (!(radius2 <= kInfinity)) radius2 = kInfinity;  // NaN (a NaN query): no bound
  // Points farther than radius2 cannot be answers: skipped before the sorted insertion.
  auto visit = [&](int cx, int cy) {
    const int cell = cy * nx_ + cx;
    for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
      if (const double d2 = squaredNorm(sorted_[k] - query); d2 <= radius2) set.offer({order_[k], d2});
  };
  // Given a radius that holds all the answers (from a hint), read just the cells the
  // disk touches.
  if (radius2 < kInfinity) {
    const double r = std::sqrt(radius2) + slack_;
    auto firstCell = [&](double offset, int cells) {
      const double t = offset / cell_;
      return t <= 0.0 ? 0 : t >= cells - 1 ? cells - 1 : static_cast<int>(t);
    };
    const int xa = firstCell(query.x - r - x0_, nx_), xb = firstCell(query.x + r - x0_, nx_);
    const int ya = firstCell(query.y - r - y0_, ny_), yb = firstCell(query.y + r - y0_, ny_);
    if (std::isfinite(r) && std::isfinite(query.x) && std::isfinite(query.y)) {
      for (int cy = ya; cy <= yb; ++cy)
        for (int cx = xa; cx <= xb; ++cx) visit(cx, cy);
      *count = set.count;
      return;
    }
  }
  // The query's cell, clamped to one ring outside the grid: farther queries still get
  // the exact answer (the ring bound below just never stops them early).
  double fx = std::floor((query.x - x0_) / cell_), fy = std::floor((query.y - y0_) / cell_);
  if (!(std::isfinite(fx) && std::isfinite(fy))) fx = fy = -1.0;  // NaN query: visit everything
  const int qx = static_cast<int>(std::clamp(fx, -1.0, static_cast<double>(nx_)));
  const int qy = static_cast<int>(std::clamp(fy, -1.0, static_cast<double>(ny_)));
  for (int ring = 0;; ++ring) {
    const int xa = qx - ring, xb = qx + ring, ya = qy - ring, yb = qy + ring;
    if (ring > 0) {
      // Cells of this ring and beyond lie outside the block of cells [xa+1, xb-1] x
      // [ya+1, yb-1], whose border is at least `gap` away from the query.
      const double gap = std::min({query.x - (x0_ + (xa + 1) * cell_), x0_ + xb * cell_ - query.x,
                                   query.y - (y0_ + (ya + 1) * cell_), y0_ + yb * cell_ - query.y}) -
                         slack_;
      if (gap > 0.0 && gap * gap > set.bound()) break;
    }
    for (int cy = std::max(ya, 0); cy <= std::min(yb, ny_ - 1); ++cy) {
      if (cy == ya || cy == yb) {
        for (int cx = std::max(xa, 0); cx <= std::min(xb, nx_ - 1); ++cx) visit(cx, cy);
      } else {
        if (xa >= 0) visit(xa, cy);
        if (xb < nx_) visit(xb, cy);
      }
    }
    if (xa <= 0 && ya <= 0 && xb >= nx_ - 1 && yb >= ny_ - 1) break;  // every cell visited
  }
  *count = set.count;
}

void KnnIndex2::kNearest(Vec2 query, int k, std::vector<Neighbor>& out, int hint) const {
  out.clear();
  const int capacity = std::clamp(k, 0, size());
  if (capacity == 0) return;
  // The `capacity` points around the hint in index order (neighbours along a contour)
  // are as many candidates: the farthest of them bounds the answers' distance.
  double radius2 = kInfinity;
  if (hint >= 0) {
    radius2 = 0.0;
    for (int d = 0, i = (hint - capacity / 2 + size()) % size(); d < capacity; ++d, i = (i + 1) % size())
      radius2 = std::max(radius2, squaredNorm(points_[i] - query));
  }
  out.resize(capacity);
  int count = 0;
  search(query, radius2, out.data(), capacity, &count);
  out.resize(count);
}

Neighbor KnnIndex2::nearest(Vec2 query) const {
  Neighbor best;
  if (size() == 0) return best;
  int count = 0;
  search(query, kInfinity, &best, 1, &count);
  return best;
}

Neighbor KnnIndex2::nearestBeyond(Vec2 query, Neighbor hint) const {
  int count = 1;
  search(query, hint.squared_distance, &hint, 1, &count);
  return hint;
}

Neighbor KnnIndex2::nearestTwo(Vec2 query, Neighbor hint, NearestMemo& memo) const {
  // Downhill along the contour from the hint, to the first point no farther than
  // either neighbour.
  const int n = size();
  auto previous = [&](int i) { return i > 0 ? i - 1 : n - 1; };
  auto next = [&](int i) { return i + 1 < n ? i + 1 : 0; };
  Neighbor start = hint;
  double before = squaredNorm(points_[previous(start.index)] - query);
  double after = squaredNorm(points_[next(start.index)] - query);
  while (before < start.squared_distance || after < start.squared_distance) {  // strictly downhill: ends
    if (before < after) {
      after = start.squared_distance;
      start = {previous(start.index), before};
      before = squaredNorm(points_[previous(start.index)] - query);
    } else {
      before = start.squared_distance;
      start = {next(start.index), after};
      after = squaredNorm(points_[next(start.index)] - query);
    }
  }
  if (start.index != hint.index &&
      (start.squared_distance < solo_[start.index] ||
       (start.squared_distance < apart_[start.index] && start.squared_distance < before &&
        start.squared_distance < after)))
    return start;
  // The start and the nearer of its contour neighbours are two points, so the disk
  // through the farther of them holds the two nearest.
  Neighbor two[2];
  int count = 0;
  search(query, std::max(start.squared_distance, std::min(before, after)), two, 2, &count);
  memo.query = query;
  memo.answer = two[0].index;
  // No second point: nothing else to be near (n == 1), or a NaN query (bound nothing).
  // The relative margin is far above the rounding of the distances later compared with it.
  memo.others = count == 2 ? std::sqrt(two[1].squared_distance) * (1.0 - 1e-9) : n == 1 ? kInfinity : 0.0;
  return two[0];
}

}  // namespace tutrace
