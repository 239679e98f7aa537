#include "support/boundary_path.h"

#include <algorithm>
#include <cmath>

namespace tutrace::detail {

BoundaryPath::BoundaryPath(const Polygon& boundary) : polygon_(&boundary) {
  const std::size_t n = boundary.size();
  cumulative_.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    cumulative_[i + 1] = cumulative_[i] + distance(boundary[i], boundary[i + 1 < n ? i + 1 : 0]);
}

double BoundaryPath::wrap(double s) const {
  const double l = length();
  s = std::fmod(s, l);
  return s < 0.0 ? s + l : s;
}

int BoundaryPath::edgeAt(double wrapped) const {
  const int n = static_cast<int>(polygon_->size());
  const int e = static_cast<int>(std::upper_bound(cumulative_.begin(), cumulative_.end(), wrapped) - cumulative_.begin()) - 1;
  return std::clamp(e, 0, n - 1);
}

double BoundaryPath::arcAt(int edge, double t) const {
  return cumulative_[edge] + t * (cumulative_[edge + 1] - cumulative_[edge]);
}

Vec2 BoundaryPath::pointAt(double s) const {
  const double w = wrap(s);
  const int e = edgeAt(w);
  const Polygon& b = *polygon_;
  const double len = cumulative_[e + 1] - cumulative_[e];
  const Vec2 a = b[e], c = b[e + 1 < static_cast<int>(b.size()) ? e + 1 : 0];
  return len > 0.0 ? lerp(a, c, std::clamp((w - cumulative_[e]) / len, 0.0, 1.0)) : a;
}

Vec2 BoundaryPath::tangentAt(double s) const {
  const Polygon& b = *polygon_;
  const int n = static_cast<int>(b.size());
  int e = edgeAt(wrap(s));
  // A zero-length edge has no direction: take the next one that has.
  for (int tries = 0; tries < n; ++tries, e = (e + 1) % n) {
    const Vec2 d = b[(e + 1) % n] - b[e];
    const double len = norm(d);
    if (len > 0.0) return (1.0 / len) * d;
  }
  return {1.0, 0.0};
}

double BoundaryPath::nearestInStretch(Vec2 p, double s0, double s1) const {
  const Polygon& b = *polygon_;
  const int n = static_cast<int>(b.size());
  const double l = length();
  // Walk the edges the stretch covers, clamping each to the stretch.
  const double base = s0 - wrap(s0);  // multiple of the length below s0
  int e = edgeAt(wrap(s0));
  double edge_start = base + cumulative_[e];
  double best_s = s0, best_d2 = squaredNorm(pointAt(s0) - p);
  for (int steps = 0; steps <= n && edge_start <= s1; ++steps) {
    const double edge_length = cumulative_[e + 1] - cumulative_[e];
    if (edge_length > 0.0) {
      const Vec2 a = b[e], ab = b[e + 1 < n ? e + 1 : 0] - a;
      const double lo = std::max(0.0, (s0 - edge_start) / edge_length), hi = std::min(1.0, (s1 - edge_start) / edge_length);
      const double t = std::clamp(dot(p - a, ab) / (edge_length * edge_length), lo, hi);
      const double d2 = squaredNorm(p - (a + t * ab));
      if (d2 < best_d2) {
        best_d2 = d2;
        best_s = edge_start + t * edge_length;
      }
    }
    edge_start += edge_length;
    if (++e == n) e = 0;
  }
  (void)l;
  return best_s;
}

double BoundaryPath::nearestArc(const SegmentGrid& grid, Vec2 p) const {
  const Polygon& b = *polygon_;
  const int n = static_cast<int>(b.size());
  const double d = grid.distanceTo(p) + 1e-9;
  double best_d2 = 1e300, best_s = 0.0;
  grid.forEachCandidate(p - Vec2{d, d}, p + Vec2{d, d}, [&](int e) {
    const Vec2 a = b[e], ab = b[e + 1 < n ? e + 1 : 0] - a;
    const double len2 = squaredNorm(ab);
    const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = squaredNorm(p - (a + t * ab));
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = arcAt(e, t);
    }
    return false;
  });
  return best_s;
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
