// What a frame-by-frame tracer gives for one frame: several closed paths (outer
// boundaries, holes, other components), filled together with the even-odd rule, in
// Tutrace's coordinates (pixels, origin top-left, y down).
#pragma once

#include <vector>

#include "tutrace/bitmask.h"
#include "tutrace/geometry.h"

namespace tutrace::baselines {

using PathSet = std::vector<Polygon>;

// Sum of the vertex counts of all paths.
long long vertexCount(const PathSet& paths);

// Pixels where `mask` differs from the even-odd fill of `paths`, each path rasterized by
// the core rasterizer (rasterizePolygon): even-odd over several paths is the XOR of each
// path's own even-odd raster, since crossing parities add.
long long evenOddDifference(const PathSet& paths, const BitMask& mask);

}  // namespace tutrace::baselines
