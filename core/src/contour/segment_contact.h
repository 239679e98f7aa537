// Private to the decimation: the exact contact predicates behind its simplicity
// constraint (paper section 4.2, constraint (c)) and its no-spike rule: closed segment
// contact (TouchTest, stricter than geometry.h's proper crossing, so a decimated
// polygon never even touches itself) and folded edge pairs (foldsBack).
#pragma once

#include <algorithm>

#include "tutrace/geometry.h"

namespace tutrace::detail {

inline int orientation(Vec2 a, Vec2 b, Vec2 c) {
  double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

inline bool onSegment(Vec2 p, Vec2 a, Vec2 b) {  // p collinear with [a, b]: inside its box?
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segment intersection with [a, b]: any contact counts (stricter than a proper
// crossing, so the decimated polygon never even touches itself). b - a is computed once
// for the many segments tested against one new edge.
class TouchTest {
 public:
  TouchTest(Vec2 a, Vec2 b) : a_(a), b_(b), ab_(b - a) {}
  // The contact tests are those of the symmetric form (o1 * o2 < 0 && o3 * o4 < 0, or
  // an endpoint with orientation 0 inside the other segment's box), evaluated lazily:
  // most pairs from a grid cell fail on o1, o2 and a box test.
  bool touches(Vec2 c, Vec2 d) const {
    const int o1 = side(c), o2 = side(d);  // orientation(a, b, c), orientation(a, b, d)
    if (o1 * o2 < 0) {  // c, d strictly on both sides of ab; o1, o2 nonzero
      const int o3 = orientation(c, d, a_), o4 = orientation(c, d, b_);
      return o3 * o4 < 0 || (o3 == 0 && onSegment(a_, c, d)) || (o4 == 0 && onSegment(b_, c, d));
    }
    return (o1 == 0 && onSegment(c, a_, b_)) || (o2 == 0 && onSegment(d, a_, b_)) ||
           (onSegment(a_, c, d) && orientation(c, d, a_) == 0) || (onSegment(b_, c, d) && orientation(c, d, b_) == 0);
  }

 private:
  int side(Vec2 c) const {
    const double v = cross(ab_, c - a_);
    return (v > 0.0) - (v < 0.0);
  }
  Vec2 a_, b_, ab_;
};


// Edges (s, u) and (s, w) sharing s fold onto each other (a zero-width spike).
inline bool foldsBack(Vec2 s, Vec2 u, Vec2 w) {
  Vec2 du = u - s, dw = w - s;
  const double scale2 = squaredNorm(du) * squaredNorm(dw);
  if (scale2 <= 0.0) return true;
  if (!(dot(du, dw) > 0.0)) return false;  // tested first: the cheaper, usually failing half
  const double c = cross(du, dw);
  return c * c <= 1e-24 * scale2;  // angle below ~1e-12 rad
}

}  // namespace tutrace::detail
