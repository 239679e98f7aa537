// Private to the curve stage and its keying: where a cubic spline crosses itself, by
// segment, so that the segments' handles can be shortened until it does not.
#pragma once

#include <vector>

#include "tutrace/animated_shape.h"

namespace tutrace::detail {

// The segments (segment i runs from anchor i to i + 1) whose control polygon edges
// cross another, or whose flattened curve crosses another's, ascending (both: where
// the anchors alone cross, shortening handles elsewhere still helps). `controls`: in,
// anchor, out per anchor (tutrace::controlPolygon); the curve is flattened as
// AnimatedShape::outline draws it. A segment with handles that touches another (a
// spike folded back along itself) counts too: rounded otherwise, it may cross. Without
// handles it is a straight edge, which touches as the polygon's edges may.
std::vector<int> crossingSegments(const Polygon& controls);

// Two segments whose flattened pieces cross or touch, and which of them that counts
// against (a touch counts against a segment with handles only).
struct SegmentContact {
  int a = 0, b = 0;
  bool flags_a = false, flags_b = false;
};

// One curve's last crossing check, kept so that checking it again after a few of its
// segments moved tests only the pairs of pieces those take part in: every other pair
// stands as found.
struct CrossingCheck {
  Polygon controls;
  std::vector<SegmentContact> contacts;
  std::vector<int> segments;
  bool reusable = false;
};

// crossingSegments(controls), reusing and updating `last`.
std::vector<int> crossingSegments(const Polygon& controls, CrossingCheck& last);

// Times a crossing segment's handles are halved, the last dropping them (a segment
// without handles is an edge of the anchors' polygon).
constexpr int kHandleHalvings = 8;

}  // namespace tutrace::detail
