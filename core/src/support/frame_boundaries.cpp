#include "tutrace/frame_boundaries.h"

#include "support/parallel.h"
#include "support/segment_grid.h"

namespace tutrace {

namespace {

std::vector<const Polygon*> pointersTo(const std::vector<Polygon>& polygons) {
  std::vector<const Polygon*> pointers;
  pointers.reserve(polygons.size());
  for (const Polygon& p : polygons) pointers.push_back(&p);
  return pointers;
}

}  // namespace

FrameBoundaries::FrameBoundaries(std::vector<Polygon> boundaries, const ForEachFrame& for_each)
    : FrameBoundaries(std::make_shared<const std::vector<Polygon>>(std::move(boundaries)), for_each) {}

FrameBoundaries::FrameBoundaries(std::shared_ptr<const std::vector<Polygon>> copies, const ForEachFrame& for_each)
    : FrameBoundaries(copies, pointersTo(*copies), for_each) {}

FrameBoundaries::FrameBoundaries(std::shared_ptr<const void> owner, std::vector<const Polygon*> boundaries,
                                 const ForEachFrame& for_each)
    : owner_(std::move(owner)), polygons_(std::move(boundaries)) {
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
