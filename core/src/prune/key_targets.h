// Private to temporal pruning: fitted keys aimed at each frame's traced boundary rather
// than at the tracked positions. An in-between is good when it lies on its frame's
// outline, wherever along it, so each outline entry's target is the boundary point
// nearest its in-between, moved off the boundary by as much as the tracked position
// stands off it (vertex re-placement puts corners outside the traced points on
// purpose); across the outline it weighs fully, along it only the tracked position's
// light pull remains.
#pragma once

#include <vector>

#include "prune/key_fit.h"
#include "tutrace/frame_boundaries.h"

namespace tutrace::detail {

// `image`: the tracked entries in image coordinates [N x F]. `follows[i]` is -1 for an
// entry on the outline (a vertex, an anchor), else the outline entry whose retargeting
// moves it along (a handle keeps its offset from its anchor). Sets problem.retarget;
// the problem and the boundaries must outlive its use.
void aimAtBoundaries(KeyFitProblem& problem, const AnimatedPolygon& image, const FrameBoundaries& boundaries,
                     std::vector<int> follows);

}  // namespace tutrace::detail
