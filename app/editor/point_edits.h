// A key's points inserted and removed without moving its outline more than it must
// (no GL, no ImGui): the geometry behind the editor's add-point and delete-points.
#pragma once

#include <vector>

#include "tutrace/animated_shape.h"

namespace tutrace::app {

// Points inserted on the edge from point `edge` to the next, at parameters `ts`
// (ascending, each in (0, 1)) of that edge. On a polygon key they lie on the segment;
// on a Bezier key (in and out set) the segment is split with de Casteljau, so the
// curve is unchanged and each new anchor is smooth.
void insertOnEdge(Keyframe& key, int edge, const std::vector<double>& ts);

// Points `removed` (ascending indices) taken out of the key. On a Bezier key the two
// anchors around each run of removed ones get handles re-fitted to the curve the run's
// segments drew (least squares, each handle keeping its direction, so a smooth anchor
// stays smooth); a polygon's outline is the remaining points'.
void removePoints(Keyframe& key, const std::vector<int>& removed);

}  // namespace tutrace::app
