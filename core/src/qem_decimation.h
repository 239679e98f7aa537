// Private to the contour stage: constrained 2-D QEM edge collapse (Garland-Heckbert
// 1997 adapted to closed polylines), see qem_decimation.cpp for the constraints.
#pragma once

#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {

// Decimates the closed polygon `boundary` (the crack midpoints of a trace, positive
// signedArea, simple) by edge collapse while every edge stays <= d_max, every boundary
// point stays within err_max of the result, the result stays simple with positive area
// and has at least 3 vertices. Deterministic. A boundary with fewer than 4 points is
// returned unchanged.
Polygon decimateBoundaryQem(const Polygon& boundary, double d_max, double err_max);

// The decimation's linear pre-pass: indices (increasing, the first 0) of the boundary
// points that end greedy straight runs. Every boundary point lies within `tolerance` of
// the chord of the run that skips it; chords are at most max_length long, except that a
// run always reaches the next point. tolerance 0 keeps all but exactly collinear points.
std::vector<int> straightRunVertices(const Polygon& boundary, double tolerance, double max_length);

}  // namespace tutrace
