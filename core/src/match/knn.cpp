// KnnIndex2: uniform-grid buckets with an exact, index-tie-broken k-nearest search.
#include "match/knn.h"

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
  const double x0 = box.min_x, y0 = box.min_y;
  const double w = box.max_x - x0, h = box.max_y - y0;
  // Cells about as wide as the spacing of consecutive points (a contour's sampling
  // step), or of one point per cell over the bounding box if that is finer.
  double spacing = 0.0;
  for (int i = 0; i < n; ++i) spacing += distance(points_[i], points_[(i + 1) % n]);
  spacing /= n;
  double cell = 1.0;
  if (w > 0.0 && h > 0.0) cell = std::sqrt(w * h / n);
  else if (w > 0.0 || h > 0.0) cell = std::max(w, h) / n;
  if (spacing > 0.0) cell = std::min(cell, 2.0 * spacing);
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;
  auto cells = [&](double extent) { return static_cast<long long>(std::floor(extent / cell)) + 1; };
  while (cells(w) * cells(h) > 16LL * n + 64) cell *= 1.5;  // bounded memory
  grid_ = detail::GridLayout(x0, y0, box.max_x, box.max_y, cell);
  // Far more than the rounding of any coordinate or cell boundary, far below any gap that matters.
  slack_ = 1e-9 * (cell + std::abs(x0) + std::abs(y0) + w + h);

  // By cell; within a cell, by index.
  std::vector<int> cell_of(n);
  for (int i = 0; i < n; ++i) cell_of[i] = grid_.row(points_[i].y) * grid_.columns + grid_.column(points_[i].x);
  cells_.fill(grid_.cellCount(), n, [&](int i, auto&& add) { add(static_cast<std::size_t>(cell_of[i])); });
  sorted_.resize(n);
  for (int k = 0; k < n; ++k) sorted_[k] = points_[cells_.items[k]];

  // A query closer to point i than half the distance c_i from i to any other point is
  // nearer to i than to any other (triangle inequality): a hinted query that close to
  // its hint is answered at once. Likewise within half the distance from i to any point
  // but its neighbours in index order, if nearer than both of them (apart_): on a
  // contour, about twice as far. Kept a little inside those radii, the margin dwarfs
  // any rounding of the distances compared.
  solo_.assign(n, 0.0);
  apart_.assign(n, 0.0);
  if (n < 2 || !many_hinted_queries) return;
  const int nx = grid_.columns, ny = grid_.rows;
  // Every pair of points in the same or adjacent cells but neighbours in index order,
  // each distance computed once for both points (squaredNorm(a - b) is squaredNorm(b - a)
  // bit for bit). Any point beyond the adjacent cells lies farther than a cell side less
  // the rounding allowance (`conclusive`): a nearer one found is the nearest.
  std::vector<double> apart2(n, kInfinity);  // by position in sorted_
  const Vec2* const at = sorted_.data();
  const int* const index = cells_.items.data();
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
    const int cell = cell_of[index[k]], cx = cell % nx, cy = cell / nx;
    pairWith(k, k + 1, cells_.start[cell + 1]);
    // The cells after this one in row order among its neighbours: each pair once.
    if (cx + 1 < nx) pairWith(k, cells_.start[cell + 1], cells_.start[cell + 2]);
    if (cy + 1 < ny) {
      const int below = cell + nx;
      pairWith(k, cells_.start[cx > 0 ? below - 1 : below], cells_.start[cx + 1 < nx ? below + 2 : below + 1]);
    }
  }
  const double conclusive = grid_.cell - slack_;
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
  const double x0 = grid_.min_x, y0 = grid_.min_y, cell = grid_.cell;
  const int nx = grid_.columns, ny = grid_.rows;
  if (!(radius2 <= kInfinity)) radius2 = kInfinity;  // NaN (a NaN query): no bound
  // Points farther than radius2 cannot be answers: skipped before the sorted insertion.
  auto visit = [&](int cx, int cy) {
    const int cell = cy * nx + cx;
    for (int k = cells_.start[cell]; k < cells_.start[cell + 1]; ++k)
      if (const double d2 = squaredNorm(sorted_[k] - query); d2 <= radius2) set.offer({cells_.items[k], d2});
  };
  // Given a radius that holds all the answers (from a hint), read just the cells the
  // disk touches.
  if (radius2 < kInfinity) {
    const double r = std::sqrt(radius2) + slack_;
    auto firstCell = [&](double offset, int cells) {
      const double t = offset / cell;
      return t <= 0.0 ? 0 : t >= cells - 1 ? cells - 1 : static_cast<int>(t);
    };
    const int xa = firstCell(query.x - r - x0, nx), xb = firstCell(query.x + r - x0, nx);
    const int ya = firstCell(query.y - r - y0, ny), yb = firstCell(query.y + r - y0, ny);
    if (std::isfinite(r) && std::isfinite(query.x) && std::isfinite(query.y)) {
      for (int cy = ya; cy <= yb; ++cy)
        for (int cx = xa; cx <= xb; ++cx) visit(cx, cy);
      *count = set.count;
      return;
    }
  }
  // The query's cell, clamped to one ring outside the grid: farther queries still get
  // the exact answer (the ring bound below just never stops them early).
  double fx = std::floor((query.x - x0) / cell), fy = std::floor((query.y - y0) / cell);
  if (!(std::isfinite(fx) && std::isfinite(fy))) fx = fy = -1.0;  // NaN query: visit everything
  const int qx = static_cast<int>(std::clamp(fx, -1.0, static_cast<double>(nx)));
  const int qy = static_cast<int>(std::clamp(fy, -1.0, static_cast<double>(ny)));
  for (int ring = 0;; ++ring) {
    const int xa = qx - ring, xb = qx + ring, ya = qy - ring, yb = qy + ring;
    if (ring > 0) {
      // Cells of this ring and beyond lie outside the block of cells [xa+1, xb-1] x
      // [ya+1, yb-1], whose border is at least `gap` away from the query.
      const double gap = std::min({query.x - (x0 + (xa + 1) * cell), x0 + xb * cell - query.x,
                                   query.y - (y0 + (ya + 1) * cell), y0 + yb * cell - query.y}) -
                         slack_;
      if (gap > 0.0 && gap * gap > set.bound()) break;
    }
    for (int cy = std::max(ya, 0); cy <= std::min(yb, ny - 1); ++cy) {
      if (cy == ya || cy == yb) {
        for (int cx = std::max(xa, 0); cx <= std::min(xb, nx - 1); ++cx) visit(cx, cy);
      } else {
        if (xa >= 0) visit(xa, cy);
        if (xb < nx) visit(xb, cy);
      }
    }
    if (xa <= 0 && ya <= 0 && xb >= nx - 1 && yb >= ny - 1) break;  // every cell visited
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
