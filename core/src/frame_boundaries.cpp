#include "tutrace/frame_boundaries.h"

#include "parallel.h"
#include "segment_grid.h"

namespace tutrace {

FrameBoundaries::FrameBoundaries(std::vector<Polygon> boundaries, const ForEachFrame& for_each)
    : owned_(std::move(boundaries)) {
  polygons_.reserve(owned_.size());
  for (const Polygon& p : owned_) polygons_.push_back(&p);
  buildIndex(for_each);
}

FrameBoundaries::FrameBoundaries(std::shared_ptr<const void> owner, std::vector<const Polygon*> boundaries,
                                 const ForEachFrame& for_each)
    : owner_(std::move(owner)), polygons_(std::move(boundaries)) {
  buildIndex(for_each);
}

void FrameBoundaries::buildIndex(const ForEachFrame& for_each) {
  auto index = std::make_unique<Index>();
  index->grids.resize(polygons_.size());
  const std::function<void(int)> build = [&](int f) { index->grids[f] = detail::SegmentGrid(*polygons_[f], Index::kCell); };
  if (for_each) {
    for_each(frameCount(), build);
  } else {
    detail::parallelFor(frameCount(), build);
  }
  index_ = std::move(index);
}

FrameBoundaries::~FrameBoundaries() = default;

}  // namespace tutrace
