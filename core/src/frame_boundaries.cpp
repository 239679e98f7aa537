#include "tutrace/frame_boundaries.h"

#include "parallel.h"
#include "segment_grid.h"

namespace tutrace {

FrameBoundaries::FrameBoundaries(std::vector<Polygon> boundaries, const ForEachFrame& for_each)
    : polygons_(std::move(boundaries)) {
  auto index = std::make_unique<Index>();
  index->grids.resize(polygons_.size());
  const std::function<void(int)> build = [&](int f) { index->grids[f] = detail::SegmentGrid(polygons_[f], Index::kCell); };
  if (for_each) {
    for_each(frameCount(), build);
  } else {
    detail::parallelFor(frameCount(), build);
  }
  index_ = std::move(index);
}

FrameBoundaries::~FrameBoundaries() = default;

}  // namespace tutrace
