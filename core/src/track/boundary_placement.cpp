#include "track/boundary_placement.h"

#include <algorithm>
#include <limits>

namespace tutrace::detail {

ChordCost::ChordCost(const Polygon& boundary) : m_(static_cast<int>(boundary.size())) {
  for (Vec2 p : boundary) origin_ = origin_ + p;
  if (m_ > 0) origin_ = (1.0 / m_) * origin_;
  points_.reserve(boundary.size());
  for (Vec2 p : boundary) points_.push_back(p - origin_);
  const std::size_t total = 2 * static_cast<std::size_t>(m_) + 1;
  sx_.assign(total, 0.0), sy_.assign(total, 0.0), sxx_.assign(total, 0.0), sxy_.assign(total, 0.0), syy_.assign(total, 0.0);
  for (std::size_t k = 0; k + 1 < total; ++k) {
    const Vec2 p = points_[k % static_cast<std::size_t>(m_)];
    sx_[k + 1] = sx_[k] + p.x, sy_[k + 1] = sy_[k] + p.y;
    sxx_[k + 1] = sxx_[k] + p.x * p.x, sxy_[k + 1] = sxy_[k] + p.x * p.y, syy_[k + 1] = syy_[k] + p.y * p.y;
  }
}

Vec2 ChordCost::point(long k) const {
  const long m = m_;
  return points_[static_cast<std::size_t>(((k % m) + m) % m)] + origin_;
}

double ChordCost::cost(long u, long v) const {
  if (v - u < 2) return 0.0;
  const long m = m_;
  const long base = ((u % m) + m) % m;
  const std::size_t lo = static_cast<std::size_t>(base + 1), hi = static_cast<std::size_t>(base + (v - u));  // [lo, hi)
  const double count = static_cast<double>(hi - lo);
  const Vec2 a = points_[static_cast<std::size_t>(base)], b = points_[static_cast<std::size_t>(((v % m) + m) % m)];
  const Vec2 d = b - a;
  const double length = norm(d);
  const double sx = sx_[hi] - sx_[lo], sy = sy_[hi] - sy_[lo];
  const double sxx = sxx_[hi] - sxx_[lo], sxy = sxy_[hi] - sxy_[lo], syy = syy_[hi] - syy_[lo];
  // Scatter about a: sum (p - a)(p - a)^T.
  const double cxx = sxx - 2.0 * a.x * sx + count * a.x * a.x;
  const double cxy = sxy - a.x * sy - a.y * sx + count * a.x * a.y;
  const double cyy = syy - 2.0 * a.y * sy + count * a.y * a.y;
  if (!(length > 0.0)) return std::max(0.0, cxx + cyy);  // a closed loop: distances to the point
  const double nx = -d.y / length, ny = d.x / length;
  return std::max(0.0, nx * nx * cxx + 2.0 * nx * ny * cxy + ny * ny * cyy);
}

std::vector<long> placeOnBoundary(const ChordCost& chords, std::vector<long> anchors, int window,
                                  const Vec2* predictions, double material_weight) {
  const int n = static_cast<int>(anchors.size());
  const long m = chords.size();
  if (n == 0 || m < 3) return anchors;
  for (int i = 1; i < n; ++i) anchors[i] = std::max(anchors[i], anchors[i - 1]);
  for (int i = 0; i < n; ++i) anchors[i] = std::min(anchors[i], anchors[0] + m - 1);
  const int width = 2 * window + 1;
  auto candidate = [&](int i, int c) { return anchors[i] - window + c; };
  auto unary = [&](int i, long k) {
    return predictions ? material_weight * squaredNorm(chords.point(k) - predictions[i]) : 0.0;
  };
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<double> cost(static_cast<std::size_t>(n) * width);
  std::vector<int> from(static_cast<std::size_t>(n) * width, -1);
  // One pass along the chain 0..n-1, vertex 0 free or fixed at `first`: fills cost and from.
  auto pass = [&](bool fixed, long first) {
    for (int c = 0; c < width; ++c) {
      const long k = candidate(0, c);
      cost[c] = fixed && k != first ? kInfinity : unary(0, k);
    }
    for (int i = 1; i < n; ++i) {
      for (int c = 0; c < width; ++c) {
        const long k = candidate(i, c);
        double best = kInfinity;
        int best_from = -1;
        for (int p = 0; p < width; ++p) {
          const double before = cost[static_cast<std::size_t>(i - 1) * width + p];
          const long q = candidate(i - 1, p);
          if (before == kInfinity || q > k || k - q >= m) continue;
          const double total = before + chords.cost(q, k);
          if (total < best) best = total, best_from = p;
        }
        cost[static_cast<std::size_t>(i) * width + c] = best == kInfinity ? kInfinity : best + unary(i, k);
        from[static_cast<std::size_t>(i) * width + c] = best_from;
      }
    }
  };
  auto backtrack = [&](int last) {
    std::vector<long> placed(n);
    for (int i = n - 1, c = last; i >= 0; --i) {
      placed[i] = candidate(i, c);
      if (i > 0) c = from[static_cast<std::size_t>(i) * width + c];
    }
    return placed;
  };
  // First the open chain, to choose vertex 0; then the cycle closed through it.
  pass(false, 0);
  int last = -1;
  double best = kInfinity;
  for (int c = 0; c < width; ++c)
    if (cost[static_cast<std::size_t>(n - 1) * width + c] < best) best = cost[static_cast<std::size_t>(n - 1) * width + c], last = c;
  if (last < 0) return anchors;
  const long first = backtrack(last)[0];
  pass(true, first);
  last = -1;
  best = kInfinity;
  for (int c = 0; c < width; ++c) {
    const double before = cost[static_cast<std::size_t>(n - 1) * width + c];
    const long k = candidate(n - 1, c);
    if (before == kInfinity || k > first + m) continue;
    const double total = before + chords.cost(k, first + m);
    if (total < best) best = total, last = c;
  }
  return last < 0 ? anchors : backtrack(last);
}

}  // namespace tutrace::detail
