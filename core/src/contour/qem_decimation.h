// Private to the contour stage: constrained 2-D QEM edge collapse (Garland-Heckbert
// 1997 adapted to closed polylines), see qem_decimation.cpp for the constraints.
#pragma once

#include "tutrace/geometry.h"

namespace tutrace {

// Decimates the closed polygon `boundary` (the crack midpoints of a trace, positive
// signedArea, simple) by edge collapse while every edge stays <= d_max, every boundary
// point stays within err_max of the result, the result stays simple with positive area
// and has at least 3 vertices. Deterministic. A boundary with fewer than 4 points is
// returned unchanged.
Polygon decimateBoundaryQem(const Polygon& boundary, double d_max, double err_max);

}  // namespace tutrace
