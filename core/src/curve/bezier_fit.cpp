#include "curve/bezier_fit.h"

#include <algorithm>
#include <cmath>

namespace tutrace::detail {

namespace {

// Newton steps on each point's parameter (towards the nearest point of the curve)
// between the handle solves: two are enough for data a pixel apart.
constexpr int kReparameterizations = 2;

}  // namespace

Vec2 principalDirection(const Vec2* points, int count) {
  if (count < 2) return {};
  Vec2 mean;
  for (int k = 0; k < count; ++k) mean = mean + points[k];
  mean = (1.0 / count) * mean;
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (int k = 0; k < count; ++k) {
    const Vec2 d = points[k] - mean;
    xx += d.x * d.x, xy += d.x * d.y, yy += d.y * d.y;
  }
  // The larger eigenvector of [[xx, xy], [xy, yy]].
  const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
  Vec2 axis{std::cos(angle), std::sin(angle)};
  const Vec2 along = points[count - 1] - points[0];
  if (squaredNorm(along) == 0.0) return {};
  if (dot(axis, along) < 0.0) axis = -1.0 * axis;
  return axis;
}

void chordParameters(const std::vector<Vec2>& points, std::vector<double>& r_parameters) {
  const int m = static_cast<int>(points.size());
  std::vector<double>& u = r_parameters;
  u.assign(static_cast<std::size_t>(m), 0.0);
  if (m == 0) return;
  for (int k = 1; k < m; ++k) u[k] = u[k - 1] + distance(points[k - 1], points[k]);
  const double total = u.back();
  for (int k = 1; k < m; ++k) u[k] = total > 0.0 ? u[k] / total : static_cast<double>(k) / (m - 1);
}

SegmentFit fitSegment(const std::vector<Vec2>& points, Vec2 start_direction, Vec2 end_direction, double max_handle) {
  return fitSegment(points, nullptr, start_direction, end_direction, max_handle);
}

SegmentFit fitSegment(const std::vector<Vec2>& points, const std::vector<double>* parameters, Vec2 start_direction,
                      Vec2 end_direction, double max_handle) {
  SegmentFit fit;
  const int m = static_cast<int>(points.size());
  const Vec2 p0 = points.front(), p3 = points.back();
  const double chord = distance(p0, p3);
  fit.out_length = fit.in_length = chord / 3.0;
  if (m < 3 || chord <= 1e-9) {
    for (const Vec2& q : points) {
      const double d = std::min(distance(q, p0), distance(q, p3));
      fit.max_error = std::max(fit.max_error, d);
      fit.squared_error += d * d;
    }
    return fit;
  }
  // The parameters, from chord lengths, in a buffer kept per thread: fits come by the
  // million and most are short, so an allocation each would weigh.
  thread_local std::vector<double> working;
  std::vector<double>& u = working;
  if (parameters) u.assign(parameters->begin(), parameters->end());
  else chordParameters(points, u);
  const double longest = max_handle * chord;
  auto solveLengths = [&] {
    double c11 = 0.0, c12 = 0.0, c22 = 0.0, x1 = 0.0, x2 = 0.0;
    for (int k = 0; k < m; ++k) {
      const Bernstein b(u[k]);
      const Vec2 a1 = b.b1 * start_direction, a2 = b.b2 * end_direction;
      const Vec2 rest = points[k] - (b.b0 + b.b1) * p0 - (b.b2 + b.b3) * p3;
      c11 += dot(a1, a1), c12 += dot(a1, a2), c22 += dot(a2, a2);
      x1 += dot(rest, a1), x2 += dot(rest, a2);
    }
    const double det = c11 * c22 - c12 * c12;
    double l1 = chord / 3.0, l2 = chord / 3.0;
    if (std::abs(det) > 1e-12 * std::max(1.0, c11 * c22)) {
      l1 = (x1 * c22 - x2 * c12) / det;
      l2 = (c11 * x2 - c12 * x1) / det;
    }
    // A negative length is a handle pointing backwards: clamp it and solve the other alone.
    if (l1 < 0.0 && c22 > 0.0) l1 = 0.0, l2 = x2 / c22;
    if (l2 < 0.0 && c11 > 0.0) l2 = 0.0, l1 = std::max(0.0, x1 / c11);
    fit.out_length = std::clamp(l1, 0.0, longest);
    fit.in_length = std::clamp(l2, 0.0, longest);
  };
  auto controls = [&](Vec2& p1, Vec2& p2) {
    p1 = p0 + fit.out_length * start_direction;
    p2 = p3 + fit.in_length * end_direction;
  };
  for (int pass = 0; pass <= kReparameterizations; ++pass) {
    solveLengths();
    if (pass == kReparameterizations) break;
    Vec2 p1, p2;
    controls(p1, p2);
    // Derivative control points of B' (quadratic) and B'' (linear).
    const Vec2 d0 = 3.0 * (p1 - p0), d1 = 3.0 * (p2 - p1), d2 = 3.0 * (p3 - p2);
    const Vec2 e0 = 2.0 * (d1 - d0), e1 = 2.0 * (d2 - d1);
    for (int k = 1; k + 1 < m; ++k) {
      const double t = u[k], s = 1.0 - t;
      const Vec2 q = segmentPoint(p0, p1, p2, p3, t) - points[k];
      const Vec2 first = s * s * d0 + 2.0 * s * t * d1 + t * t * d2;
      const Vec2 second = s * e0 + t * e1;
      const double denominator = dot(first, first) + dot(q, second);
      if (denominator > 1e-12) u[k] = std::clamp(t - dot(q, first) / denominator, 0.0, 1.0);
    }
  }
  Vec2 p1, p2;
  controls(p1, p2);
  for (int k = 0; k < m; ++k) {
    const double d2 = squaredNorm(segmentPoint(p0, p1, p2, p3, u[k]) - points[k]);
    fit.squared_error += d2;
    fit.max_error = std::max(fit.max_error, d2);
  }
  fit.max_error = std::sqrt(fit.max_error);
  return fit;
}

}  // namespace tutrace::detail
