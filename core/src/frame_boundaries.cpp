#include "tutrace/frame_boundaries.h"

#include "parallel.h"
#include "segment_grid.h"

namespace tutrace {

FrameBoundaries::FrameBoundaries(std::vector<Polygon> boundaries) : polygons_(std::move(boundaries)) {
  auto index = std::make_unique<Index>();
  index->grids.resize(polygons_.size());
  detail::parallelFor(frameCount(), [&](int f) { index->grids[f] = detail::SegmentGrid(polygons_[f], Index::kCell); });
  index_ = std::move(index);
}

FrameBoundaries::~FrameBoundaries() = default;

}  // namespace tutrace
