// Vertex re-placement after spatial pruning: a polygon through a subset of boundary
// points cuts every convex bulge by a chord (and bridges every concave one), a bias
// that grows with the edge length. On each frame, each kept edge is replaced by the
// least-squares line of the traced boundary span it stands for, and each vertex moves
// to the intersection of its two edges' lines (clamped to `max_shift`), so the polygon
// straddles the boundary instead of lying inside it.
#pragma once

#include <vector>

#include "tutrace/complex.h"
#include "tutrace/frame_boundaries.h"
#include "tutrace/progress.h"

namespace tutrace {

struct RefitParams {
  bool enabled = false;  // not in the paper: productDefaults() turns it on
  double max_shift = 2.0;  // px: farthest a vertex may move from its position on the contour
  bool operator==(const RefitParams&) const = default;
};

struct RefitResult {
  AnimatedPolygon polygon;
  int frames_reverted = 0;  // frames left as they were because the refit crossed itself
};

// `boundaries`: the traced boundary (crack midpoints) of each frame. Coincident
// vertices move together. A frame whose refit would cross itself keeps its input.
// Frames are re-placed in parallel.
RefitResult refitToBoundary(const AnimatedPolygon& polygon, const FrameBoundaries& boundaries,
                            const RefitParams& params, const Progress& progress = {});

}  // namespace tutrace
