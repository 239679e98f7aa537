// The masks' side of the motion metrics: every boundary of every cleaned mask, indexed,
// and how far each frame's boundary lies from the next one's.
#include <algorithm>
#include <limits>

#include "support/parallel.h"
#include "support/segment_grid.h"
#include "tutrace/contour.h"
#include "tutrace/motion_metrics.h"

namespace tutrace {

DistanceStats summarizeDistances(std::vector<double>& values) {
  DistanceStats stats;
  const std::size_t n = values.size();
  stats.samples = static_cast<long long>(n);
  if (n == 0) return stats;
  double sum = 0.0;
  for (double v : values) sum += v;
  stats.mean = sum / static_cast<double>(n);
  // Nearest rank: the smallest value with at least p of the samples at or below it.
  auto rank = [n](std::size_t percent) { return std::max<std::size_t>((n * percent + 99) / 100, 1) - 1; };
  const std::size_t k95 = rank(95), k99 = rank(99);
  const auto begin = values.begin();
  std::nth_element(begin, begin + static_cast<std::ptrdiff_t>(k95), values.end());
  stats.p95 = values[k95];
  std::nth_element(begin + static_cast<std::ptrdiff_t>(k95), begin + static_cast<std::ptrdiff_t>(k99), values.end());
  stats.p99 = values[k99];
  stats.max = *std::max_element(begin + static_cast<std::ptrdiff_t>(k99), values.end());
  return stats;
}

// One grid per boundary loop, and its box: a loop whose box is farther than the best
// distance found is not queried (a mask with many components or holes has many loops).
struct MaskBoundaries::Index {
  static constexpr double kCell = 4.0;  // px: a few crack midpoints a cell
  struct Frame {
    std::vector<detail::SegmentGrid> grids;
    std::vector<Box> boxes;
  };
  std::vector<Frame> frames;
};

namespace {

double boxGap(const Box& box, Vec2 p) {
  const double dx = std::max({0.0, box.min_x - p.x, p.x - box.max_x});
  const double dy = std::max({0.0, box.min_y - p.y, p.y - box.max_y});
  return norm({dx, dy});
}

}  // namespace

MaskBoundaries::MaskBoundaries(const MaskSequence& masks) : first_frame_(masks.first_frame) {
  const int frames = masks.frameCount();
  loops_.resize(static_cast<std::size_t>(frames));
  auto index = std::make_unique<Index>();
  index->frames.resize(static_cast<std::size_t>(frames));
  detail::parallelFor(frames, [&](int i) {
    std::vector<Polygon>& loops = loops_[static_cast<std::size_t>(i)];
    loops = traceAllBoundaryMidpoints(masks.cleaned[static_cast<std::size_t>(i)]);
    Index::Frame& frame = index->frames[static_cast<std::size_t>(i)];
    frame.grids.reserve(loops.size());  // the grids point into `loops`, which no longer moves
    for (const Polygon& loop : loops) {
      frame.grids.emplace_back(loop, Index::kCell);
      frame.boxes.push_back(boundingBox(loop));
    }
  });
  index_ = std::move(index);
  pairs_.resize(static_cast<std::size_t>(std::max(frames - 1, 0)));
  detail::parallelFor(frames - 1, [&](int i) {
    if (empty(i) || empty(i + 1)) return;
    std::vector<double> distances;
    distances.reserve(midpointCount(i) + midpointCount(i + 1));
    for (int from = i; from <= i + 1; ++from)
      for (const Polygon& loop : loops(from))
        for (Vec2 m : loop) distances.push_back(distanceTo(from == i ? i + 1 : i, m));
    const DistanceStats stats = summarizeDistances(distances);
    pairs_[static_cast<std::size_t>(i)] = {stats.mean, stats.p99};
  });
}

MaskBoundaries::~MaskBoundaries() = default;

std::size_t MaskBoundaries::midpointCount(int i) const {
  std::size_t count = 0;
  for (const Polygon& loop : loops(i)) count += loop.size();
  return count;
}

double MaskBoundaries::distanceTo(int i, Vec2 p) const {
  const Index::Frame& frame = index_->frames[static_cast<std::size_t>(i)];
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < frame.grids.size(); ++j)
    if (boxGap(frame.boxes[j], p) < best) best = std::min(best, frame.grids[j].distanceTo(p));
  return best;
}

}  // namespace tutrace
