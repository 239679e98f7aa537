// Private to tracking: keeps consecutive vertices of a frame apart. Two vertices closer
// than a pixel look like one point to an artist, who cannot pull them apart in the
// host; the vertex count is fixed for the whole shot, so they are spread along the
// outline rather than retired.
#pragma once

#include "tutrace/geometry.h"

namespace tutrace::detail {

// Where consecutive vertices stand closer than `min_gap`, slides them along the
// frame's own outline, in order, as little as possible (least squares along the
// outline), until every gap reaches `min_gap`; vertices with room keep their places.
// A frame whose outline is too short for its vertices stays as it is (the outline needs
// them there), and so does one that spreading would make cross itself. Returns whether
// any vertex moved.
bool spreadStackedPoints(Polygon& frame, double min_gap);

}  // namespace tutrace::detail
