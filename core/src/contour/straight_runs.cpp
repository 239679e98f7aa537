// Greedy straight runs of a closed polyline in linear time (the pre-pass of the
// decimation, paper section 4.2): each run grows while a cone of chord directions from
// its start still passes within the tolerance of every point it skips.
#include "contour/straight_runs.h"

#include <algorithm>

#include "support/simd.h"

namespace tutrace {

namespace {

// straightRunVertices' cone of chord directions from the run's start: its clockwise and
// counterclockwise limits cw and ccw. Each test involves both limits the same way, so
// with SSE2 the limits are kept lane-wise as [cw.x, ccw.y] and [cw.y, ccw.x] and each
// test is one packed operation, with the scalar form's arithmetic in every lane.
class Cone {
 public:
#if TUTRACE_SSE2
  struct Direction {  // d = p - s, also swapped, and |d|^2
    __m128d d, swapped;
    double r2;
    Direction(Vec2 p, Vec2 s) : d(_mm_sub_pd(_mm_loadu_pd(&p.x), _mm_loadu_pd(&s.x))), swapped(_mm_shuffle_pd(d, d, 1)) {
      const __m128d squares = _mm_mul_pd(d, d);
      r2 = _mm_cvtsd_f64(_mm_add_sd(squares, _mm_unpackhi_pd(squares, squares)));  // squaredNorm(d)
    }
  };
#else
  struct Direction {
    Vec2 d;
    double r2;
    Direction(Vec2 p, Vec2 s) : d(p - s), r2(squaredNorm(d)) {}
  };
#endif
  // Limits from direction d turned clockwise and counterclockwise by angle a.
  void start(const Direction& d, double cos_a, double sin_a) { turn(d, cos_a, sin_a, first_, second_); }
  // cross(cw, d) >= 0 && cross(d, ccw) >= 0.
  bool contains(const Direction& d) const {
#if TUTRACE_SSE2
    const __m128d c = _mm_sub_pd(_mm_mul_pd(first_, d.swapped), _mm_mul_pd(second_, d.d));
    return _mm_movemask_pd(_mm_cmpge_pd(c, _mm_setzero_pd())) == 3;
#else
    return cross(first_, d.d) >= 0.0 && cross(d.d, second_) >= 0.0;
#endif
  }
  // Each limit moves to d's turned one if that is inside (cross(cw, cw') > 0,
  // cross(ccw', ccw) > 0); false if neither moves.
  bool narrow(const Direction& d, double cos_a, double sin_a) {
    Limits first, second;
    turn(d, cos_a, sin_a, first, second);
#if TUTRACE_SSE2
    const __m128d inside = _mm_cmpgt_pd(_mm_sub_pd(_mm_mul_pd(first_, second), _mm_mul_pd(second_, first)), _mm_setzero_pd());
    if (_mm_movemask_pd(inside) == 0) return false;
    first_ = _mm_or_pd(_mm_and_pd(inside, first), _mm_andnot_pd(inside, first_));
    second_ = _mm_or_pd(_mm_and_pd(inside, second), _mm_andnot_pd(inside, second_));
    return true;
#else
    const bool narrower_cw = cross(first_, first) > 0.0, narrower_ccw = cross(second, second_) > 0.0;
    if (narrower_cw) first_ = first;
    if (narrower_ccw) second_ = second;
    return narrower_cw || narrower_ccw;
#endif
  }
  // cross(cw, ccw) < 0.
  bool empty() const {
#if TUTRACE_SSE2
    const __m128d products = _mm_mul_pd(_mm_unpacklo_pd(first_, second_), _mm_unpackhi_pd(first_, second_));
    return _mm_cvtsd_f64(_mm_sub_sd(products, _mm_unpackhi_pd(products, products))) < 0.0;
#else
    return cross(first_, second_) < 0.0;
#endif
  }

 private:
#if TUTRACE_SSE2
  using Limits = __m128d;  // first: [cw.x, ccw.y], second: [cw.y, ccw.x]
  static void turn(const Direction& d, double cos_a, double sin_a, Limits& first, Limits& second) {
    const __m128d c = _mm_set1_pd(cos_a), s = _mm_set1_pd(sin_a);
    first = _mm_add_pd(_mm_mul_pd(d.d, c), _mm_mul_pd(d.swapped, s));
    second = _mm_sub_pd(_mm_mul_pd(d.swapped, c), _mm_mul_pd(d.d, s));
  }
#else
  using Limits = Vec2;  // first: cw, second: ccw
  static void turn(const Direction& d, double cos_a, double sin_a, Limits& first, Limits& second) {
    first = {d.d.x * cos_a + d.d.y * sin_a, d.d.y * cos_a - d.d.x * sin_a};
    second = {d.d.x * cos_a - d.d.y * sin_a, d.d.y * cos_a + d.d.x * sin_a};
  }
#endif
  Limits first_{}, second_{};
};


}  // namespace

std::vector<int> straightRunVertices(const Polygon& boundary, double tolerance, double max_length) {
  const int n = static_cast<int>(boundary.size());
  std::vector<int> kept;
  if (n == 0) return kept;
  kept.push_back(0);
  const double tolerance2 = tolerance * tolerance, max_length2 = max_length * max_length;
  // Greedy: from each kept point s, the run goes on while some chord from s stays
  // within `tolerance` of every point it skips. Those chords form a cone of directions
  // from s (each point p at distance r allows the directions within asin(tolerance / r)
  // of s -> p), narrowed point by point; the run ends at the last point whose own
  // direction was still inside the cone when it was reached. About linear time: the
  // scan past that point stops when the cone empties or at max_length.
  for (int s = 0;;) {
    const Vec2 ps = boundary[static_cast<std::size_t>(s)];
    Cone cone;
    bool bounded = false;
    double reach2 = 0.0;  // squared distance of the farthest point so far
    int end = s + 1;      // the next point is always reachable
    // Point j in (s, n): moves the end and narrows the cone; false when no chord gets
    // past j. The first point only starts the cone.
    const auto visit = [&](int j, bool first) {
      const Cone::Direction d(boundary[static_cast<std::size_t>(j)], ps);
      const double r2 = d.r2;
      if (!first) {
        if (r2 > max_length2) return false;
        // An end must be the farthest point so far: then every skipped point projects
        // inside the chord (the cone is narrower than 90 degrees each side) and its
        // distance to the chord's line is its distance to the chord.
        if (r2 >= reach2 && (!bounded || cone.contains(d))) end = j;
      }
      reach2 = std::max(reach2, r2);
      if (r2 > tolerance2) {  // nearer points allow every direction
        const double sin_a = tolerance / detail::sqrtNoErrno(r2), cos_a = detail::sqrtNoErrno(1.0 - sin_a * sin_a);
        if (!bounded) {
          cone.start(d, cos_a, sin_a);
          bounded = true;
        } else if (!cone.narrow(d, cos_a, sin_a)) {
          return true;  // an unchanged cone was not empty before either (the test below passed)
        }
        if (cone.empty()) return false;
      }
      return true;
    };
    bool open = s + 1 >= n || visit(s + 1, true);
    for (int j = s + 2; open && j < n; ++j) open = visit(j, false);
    if (open) {  // point n, the start again: a possible end, nothing beyond it
      const Cone::Direction d(boundary[0], ps);
      if (d.r2 <= max_length2 && d.r2 >= reach2 && (!bounded || cone.contains(d))) end = n;
    }
    if (end >= n) break;
    kept.push_back(end);
    s = end;
  }
  return kept;
}

}  // namespace tutrace
