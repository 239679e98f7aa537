// Rasterization of polygons, for metrics and QC: even-odd fill sampled at pixel
// centres (pixel (i, j) is inside when (i + 0.5, j + 0.5) is).
#pragma once

#include "tutrace/bitmask.h"
#include "tutrace/geometry.h"

namespace tutrace {

BitMask rasterizePolygon(const Polygon& polygon, int width, int height);

}  // namespace tutrace
