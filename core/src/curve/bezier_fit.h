// Private to the curve stage: one cubic segment fitted to a run of boundary points
// with fixed ends and fixed tangent directions (Schneider, "An algorithm for
// automatically fitting digitized curves", Graphics Gems 1990): only the two handle
// lengths are free, so a smooth anchor shared by two segments stays G1 whatever each
// segment fits.
#pragma once

#include <vector>

#include "tutrace/geometry.h"

namespace tutrace::detail {

struct SegmentFit {
  double out_length = 0.0;  // handle length along the start's direction
  double in_length = 0.0;   // along the end's (backward) direction
  double max_error = 0.0;   // px: farthest data point from the curve at its parameter
  double squared_error = 0.0;  // summed over the data points
};

// `points` run from the segment's start (points.front()) to its end (points.back()),
// about a pixel apart; `start_direction` leaves the start along the curve and
// `end_direction` leaves the end backwards (both unit). Handle lengths are kept in
// [0, max_handle x chord]; a run too short or degenerate gets a third of the chord.
SegmentFit fitSegment(const std::vector<Vec2>& points, Vec2 start_direction, Vec2 end_direction,
                      double max_handle = 1.0);

// The chord-length parameters a fit of `points` starts from, one a point from 0 to 1.
void chordParameters(const std::vector<Vec2>& points, std::vector<double>& r_parameters);
// The same fit from `parameters` = chordParameters(points) (computed when null): a
// caller fitting the same points many times computes them once.
SegmentFit fitSegment(const std::vector<Vec2>& points, const std::vector<double>* parameters, Vec2 start_direction,
                      Vec2 end_direction, double max_handle = 1.0);

// The cubic's Bernstein weights at t.
struct Bernstein {
  double b0, b1, b2, b3;
  explicit Bernstein(double t) {
    const double u = 1.0 - t;
    b0 = u * u * u, b1 = 3.0 * u * u * t, b2 = 3.0 * u * t * t, b3 = t * t * t;
  }
};

// The cubic at t of the segment fitted this way. Inline: temporal pruning samples the
// segments of every candidate key this way.
inline Vec2 segmentPoint(Vec2 start, Vec2 start_handle, Vec2 end_handle, Vec2 end, double t) {
  const Bernstein b(t);
  return b.b0 * start + b.b1 * start_handle + b.b2 * end_handle + b.b3 * end;
}

// Least-squares unit direction of `points` (principal axis), oriented from the first
// point towards the last; zero when they coincide.
Vec2 principalDirection(const Vec2* points, int count);

}  // namespace tutrace::detail
