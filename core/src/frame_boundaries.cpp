#include "tutrace/frame_boundaries.h"

#include "parallel.h"
#include "segment_grid.h"

namespace tutrace {

FrameBoundaries::FrameBoundaries(std::vector<Polygon> boundaries, bool parallel) : polygons_(std::move(boundaries)) {
  auto index = std::make_unique<Index>();
  index->grids.resize(polygons_.size());
  auto build = [&](int f) { index->grids[f] = detail::SegmentGrid(polygons_[f], Index::kCell); };
  if (parallel) {
    detail::parallelFor(frameCount(), build);
  } else {
    for (int f = 0; f < frameCount(); ++f) build(f);
  }
  index_ = std::move(index);
}

FrameBoundaries::~FrameBoundaries() = default;

}  // namespace tutrace
