// Private to the curve stage: a spline whose segments' control polygons keep apart.
//
// A cubic segment lies inside the convex hull of its control polygon (anchor, anchor +
// out, next anchor + in, next anchor), so hulls that share no point keep segments from
// crossing or touching, in any host's flattening and under any affine map. Hosts and
// checkers ask for it: non-adjacent segments' hulls disjoint, adjacent ones meeting only
// at their shared anchor. Shortening a segment's handles on a frame shrinks its hull
// there (each handle end slides towards its anchor), down to the chord at zero.
#pragma once

#include <vector>

#include "tutrace/geometry.h"
#include "tutrace/prune_temporal.h"

namespace tutrace::detail {

// Two segments (segment i runs from anchor i to i + 1) whose hulls overlap: a < b, and
// whether their chords alone (no handles) still do, which no shortening parts.
struct HullOverlap {
  int a = 0, b = 0;
  bool chords_overlap = false;
};

// Every pair of segments whose hulls meet: non-adjacent ones anywhere, neighbours
// beyond their shared anchor. `controls`: in, anchor, out per anchor
// (tutrace::controlPolygon).
std::vector<HullOverlap> overlappingControlHulls(const Polygon& controls);

// Shortens handles at the keys of a Bezier shape (key_points: control polygons, linear
// between keys, held outside them) until on every frame and half frame of `frames` no
// two segments' hulls overlap: each round halves, at the keys bracketing a frame, the
// handles of the segments that overlap there; after kHandleHalvings rounds they are
// dropped. A segment whose chord meets another's on some frame keeps its handles (the
// anchors themselves overlap there), and so does any segment overlapping a kept one.
// Returns how many keys' handles were shortened.
int separateControlHulls(FittedKeyResult& keys, int frames);

}  // namespace tutrace::detail
