// Private to the contour stage: the decimation's linear pre-pass (paper section 4.2,
// before the edge collapse), which keeps the ends of the boundary's straight runs.
#pragma once

#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {

// The indices (increasing, the first 0) of the boundary points that end greedy straight
// runs. Every boundary point lies within `tolerance` of the chord of the run that skips
// it; chords are at most max_length long, except that a run always reaches the next
// point. tolerance 0 keeps all but exactly collinear points.
std::vector<int> straightRunVertices(const Polygon& boundary, double tolerance, double max_length);

}  // namespace tutrace
