// The selection's transform box as geometry and arithmetic (no drawing, no input): its
// bounds, the transform a drag of one of its parts makes, and the selected points moved
// by a transform. The viewport's box and Editor::transformSelection share the last.
#pragma once

#include <set>
#include <vector>

#include "editor/edit_model.h"
#include "editor/views.h"

namespace tutrace::app {

// The bounding box (image px) of the points of `selection` that `points` has; empty when none.
struct ImageBox {
  Vec2 min, max;
  bool empty = true;
  Vec2 centre() const { return 0.5 * (min + max); }
};
ImageBox selectionBounds(const Polygon& points, const std::set<int>& selection);

// The transform a drag of `part` from `press` to `mouse` (image px) makes about `pivot`:
// Move moves by mouse - press; Corner scales by the ratio of their distances from the
// pivot, EdgeX (EdgeY) by the ratio of their x (y) distances from it, uniformly either
// way (SelectionTransform has one scale), never below kMinBoxScale; Rotate turns by the
// angle from press to mouse about the pivot. Pivot and None make no change.
constexpr double kMinBoxScale = 0.01;
SelectionTransform boxDragTransform(BoxPart part, Vec2 pivot, Vec2 press, Vec2 mouse);

// The points of `selection` that `points` has moved by `transform` about `pivot`, with
// their tangents (`in`, `out`) rotated and scaled when `tangents`.
std::vector<PointMove> transformedMoves(const Polygon& points, const Polygon& in, const Polygon& out, bool tangents,
                                        const std::set<int>& selection, const SelectionTransform& transform, Vec2 pivot);

}  // namespace tutrace::app
