#include "editor/point_edits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tutrace::app {

namespace {

bool bezierKey(const Keyframe& key) {
  return !key.points.empty() && key.in.size() == key.points.size() && key.out.size() == key.points.size();
}

Vec2 cubicAt(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double t) {
  const double s = 1.0 - t;
  return (s * s * s) * p0 + (3.0 * s * s * t) * p1 + (3.0 * s * t * t) * p2 + (t * t * t) * p3;
}

Vec2 unit(Vec2 v) {
  const double length = norm(v);
  return length > 0.0 ? (1.0 / length) * v : Vec2{};
}

// The handles (offsets from `a` and from `b`) of the cubic from a to b that best fits
// `samples` (in order from a to b, a and b excluded), each along its given direction:
// Schneider's least squares over the two lengths, from chord-length parameters refined
// by Newton steps towards each sample's nearest point. Directions of zero length take
// the chord's; lengths that come out non-positive fall back to a third of the chord.
std::pair<Vec2, Vec2> fitHandles(Vec2 a, Vec2 b, Vec2 out_direction, Vec2 in_direction, const std::vector<Vec2>& samples) {
  const double chord = distance(a, b);
  const Vec2 t1 = norm(out_direction) > 0.0 ? unit(out_direction) : unit(b - a);
  const Vec2 t2 = norm(in_direction) > 0.0 ? unit(in_direction) : unit(a - b);
  std::vector<double> u(samples.size());
  double total = 0.0;
  Vec2 previous = a;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    total += distance(previous, samples[k]);
    u[k] = total;
    previous = samples[k];
  }
  total += distance(previous, b);
  if (total <= 0.0) return {Vec2{}, Vec2{}};
  for (double& t : u) t /= total;
  double alpha = chord / 3.0, beta = chord / 3.0;
  constexpr int kRounds = 6;
  for (int round = 0; round < kRounds; ++round) {
    double c11 = 0.0, c12 = 0.0, c22 = 0.0, x1 = 0.0, x2 = 0.0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const double t = u[k], s = 1.0 - t;
      const Vec2 a1 = (3.0 * s * s * t) * t1, a2 = (3.0 * s * t * t) * t2;
      const Vec2 rest = samples[k] - ((s * s * s + 3.0 * s * s * t) * a + (3.0 * s * t * t + t * t * t) * b);
      c11 += dot(a1, a1), c12 += dot(a1, a2), c22 += dot(a2, a2);
      x1 += dot(rest, a1), x2 += dot(rest, a2);
    }
    const double det = c11 * c22 - c12 * c12;
    if (!(std::abs(det) > 1e-12 * std::max(1.0, c11 * c22))) break;
    const double fitted_alpha = (x1 * c22 - c12 * x2) / det, fitted_beta = (c11 * x2 - c12 * x1) / det;
    if (!(fitted_alpha > 1e-6 * chord && fitted_beta > 1e-6 * chord)) break;
    alpha = fitted_alpha, beta = fitted_beta;
    // Each sample's parameter one Newton step nearer its nearest point on the curve.
    const Vec2 p1 = a + alpha * t1, p2 = b + beta * t2;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const double t = u[k], s = 1.0 - t;
      const Vec2 d = cubicAt(a, p1, p2, b, t) - samples[k];
      const Vec2 d1 = (3.0 * s * s) * (p1 - a) + (6.0 * s * t) * (p2 - p1) + (3.0 * t * t) * (b - p2);
      const Vec2 d2 = (6.0 * s) * (p2 - 2.0 * p1 + a) + (6.0 * t) * (b - 2.0 * p2 + p1);
      const double denominator = dot(d1, d1) + dot(d, d2);
      if (denominator > 0.0) u[k] = std::clamp(t - dot(d, d1) / denominator, 0.0, 1.0);
    }
  }
  return {alpha * t1, beta * t2};
}

// How far `samples` are from the cubic a, a + out, b + in, b: the sum of their squared
// distances to the nearest of its points at 64 parameters.
double fitError(Vec2 a, Vec2 out, Vec2 in, Vec2 b, const std::vector<Vec2>& samples) {
  constexpr int kSteps = 64;
  std::vector<Vec2> curve;
  for (int q = 0; q <= kSteps; ++q) curve.push_back(cubicAt(a, a + out, b + in, b, static_cast<double>(q) / kSteps));
  double sum = 0.0;
  for (const Vec2& s : samples) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec2& c : curve) nearest = std::min(nearest, squaredNorm(c - s));
    sum += nearest;
  }
  return sum;
}

}  // namespace

void insertOnEdge(Keyframe& key, int edge, const std::vector<double>& ts) {
  const int n = static_cast<int>(key.points.size());
  if (edge < 0 || edge >= n || ts.empty()) return;
  const int next = (edge + 1) % n;
  std::vector<Vec2> points, in, out;
  if (!bezierKey(key)) {
    for (double t : ts) points.push_back(lerp(key.points[edge], key.points[next], t));
  } else {
    // The part of the segment not yet split, from parameter `done` of the whole one.
    Vec2 p0 = key.points[edge], p1 = p0 + key.out[edge], p3 = key.points[next], p2 = p3 + key.in[next];
    double done = 0.0;
    for (double u : ts) {
      const double t = (u - done) / (1.0 - done);
      const Vec2 a = lerp(p0, p1, t), b = lerp(p1, p2, t), c = lerp(p2, p3, t);
      const Vec2 d = lerp(a, b, t), e = lerp(b, c, t), s = lerp(d, e, t);
      (out.empty() ? key.out[edge] : out.back()) = a - p0;
      points.push_back(s);
      in.push_back(d - s);
      out.push_back(e - s);
      p0 = s, p1 = e, p2 = c, done = u;
    }
    key.in[next] = p2 - p3;
  }
  const auto at = [&](std::vector<Vec2>& list) { return list.begin() + edge + 1; };
  key.points.insert(at(key.points), points.begin(), points.end());
  if (!in.empty()) {
    key.in.insert(at(key.in), in.begin(), in.end());
    key.out.insert(at(key.out), out.begin(), out.end());
  }
}

void removePoints(Keyframe& key, const std::vector<int>& removed) {
  const int n = static_cast<int>(key.points.size());
  std::vector<char> gone(static_cast<std::size_t>(n), 0);
  for (int i : removed)
    if (i >= 0 && i < n) gone[i] = 1;
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
    if (!gone[i]) kept.push_back(i);
  if (kept.empty()) return;
  if (bezierKey(key)) {
    // Every new handle from the curve as it was: fitted first, set after.
    constexpr int kSamplesPerSegment = 16;
    std::vector<Vec2> out = key.out, in = key.in;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const int a = kept[k], b = kept[(k + 1) % kept.size()];
      if ((b - a + n) % n == 1 || (kept.size() == 1)) continue;
      std::vector<Vec2> samples;
      for (int i = a; i != b; i = (i + 1) % n) {
        const int j = (i + 1) % n;
        if (i != a) samples.push_back(key.points[i]);
        for (int s = 1; s < kSamplesPerSegment; ++s)
          samples.push_back(cubicAt(key.points[i], key.points[i] + key.out[i], key.points[j] + key.in[j], key.points[j],
                                    static_cast<double>(s) / kSamplesPerSegment));
      }
      // The fit, unless the handles as they were (directions and lengths) stay nearer.
      const auto [fitted_out, fitted_in] = fitHandles(key.points[a], key.points[b], key.out[a], key.in[b], samples);
      if (fitError(key.points[a], fitted_out, fitted_in, key.points[b], samples) <
          fitError(key.points[a], key.out[a], key.in[b], key.points[b], samples)) {
        out[a] = fitted_out;
        in[b] = fitted_in;
      }
    }
    key.out = std::move(out);
    key.in = std::move(in);
  }
  auto keep = [&](std::vector<Vec2>& list) {
    if (static_cast<int>(list.size()) != n) return;
    std::vector<Vec2> left;
    for (int i : kept) left.push_back(list[i]);
    list = std::move(left);
  };
  keep(key.points);
  keep(key.in);
  keep(key.out);
}

}  // namespace tutrace::app
