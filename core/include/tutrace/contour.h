// Stage 1, dense contour (paper section 4): trace the content's boundary on pixel
// corners, then decimate it by constrained 2-D QEM edge collapse.
// Input: one cleaned mask (one 8-connected component, no holes). Output: a closed
// polygon with positive signedArea (the same orientation on every frame).
#pragma once

#include <vector>

#include "tutrace/bitmask.h"
#include "tutrace/geometry.h"

namespace tutrace {

struct ContourParams {
  double d_max = 20.0;   // px: no edge of the result is longer
  double err_max = 2.0;  // px: no collapse whose new edges stray farther from the traced
                         // boundary points they replace (a distance, not the quadric sum)
  bool operator==(const ContourParams&) const = default;
};

struct DenseContour {
  Polygon boundary;  // crack midpoints of the boundary trace: the "traced boundary" the error is measured against
  Polygon vertices;  // the decimated dense contour
};

// Traces the outer boundary of the mask's foreground on pixel corners, with
// positive signedArea, starting at the top-left-most corner. A corner the boundary
// visits twice (8-connected diagonal contact) is handled by stopping on the
// (corner, direction) pair. Empty mask -> empty polygon.
Polygon traceBoundaryCorners(const BitMask& mask);

// Crack midpoints of a corner trace, in the same order (one per crack).
Polygon crackMidpoints(const Polygon& corners);

// crackMidpoints(traceBoundaryCorners(mask)) in one walk, without the corners.
Polygon traceBoundaryMidpoints(const BitMask& mask);

// The crack midpoints of every boundary of the mask: each 8-connected component's
// outer boundary (positive signedArea) and each hole's (negative), one closed polygon
// each, in raster order of their top-left-most crack. Empty mask -> none.
std::vector<Polygon> traceAllBoundaryMidpoints(const BitMask& mask);

// Full stage 1 for one frame. Deterministic. Never returns a self-crossing polygon.
DenseContour extractDenseContour(const BitMask& cleaned, const ContourParams& params);

}  // namespace tutrace
