#include "segment_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tutrace::detail {

SegmentGrid::SegmentGrid(const Polygon& polygon, double cell) : polygon_(&polygon) {
  const int n = static_cast<int>(polygon.size());
  stamp_.assign(n, 0);
  if (n == 0) return;
  double max_x = polygon[0].x, max_y = polygon[0].y;
  min_x_ = max_x;
  min_y_ = max_y;
  for (Vec2 p : polygon) {
    min_x_ = std::min(min_x_, p.x); max_x = std::max(max_x, p.x);
    min_y_ = std::min(min_y_, p.y); max_y = std::max(max_y, p.y);
  }
  cell_ = cell > 0.0 ? cell : 2.0 * perimeter(polygon) / n;
  // Keep the grid at most ~4096 cells a side whatever the spread.
  cell_ = std::max({cell_, (max_x - min_x_) / 4096.0, (max_y - min_y_) / 4096.0, 1e-6});
  // Not cellX/cellY: they clamp to the grid, whose size is what is computed here.
  columns_ = static_cast<std::int64_t>(std::floor((max_x - min_x_) / cell_)) + 1;
  rows_ = static_cast<std::int64_t>(std::floor((max_y - min_y_) / cell_)) + 1;
  std::vector<int> count(static_cast<std::size_t>(columns_ * rows_) + 1, 0);
  auto forCells = [&](int i, auto&& fn) {
    Vec2 a = polygon[i], b = polygon[(i + 1) % n];
    for (std::int64_t cy = cellY(std::min(a.y, b.y)); cy <= cellY(std::max(a.y, b.y)); ++cy)
      for (std::int64_t cx = cellX(std::min(a.x, b.x)); cx <= cellX(std::max(a.x, b.x)); ++cx) fn(cy * columns_ + cx);
  };
  for (int i = 0; i < n; ++i) forCells(i, [&](std::int64_t c) { ++count[c + 1]; });
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  cell_start_ = count;
  cell_edges_.resize(count.back());
  for (int i = 0; i < n; ++i) forCells(i, [&](std::int64_t c) { cell_edges_[count[c]++] = i; });
}

std::int64_t SegmentGrid::cellX(double x) const {
  return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x - min_x_) / cell_)), 0,
                                  std::max<std::int64_t>(columns_ - 1, 0));
}
std::int64_t SegmentGrid::cellY(double y) const {
  return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((y - min_y_) / cell_)), 0,
                                  std::max<std::int64_t>(rows_ - 1, 0));
}

void SegmentGrid::candidates(Vec2 a, Vec2 b, std::vector<int>& r_edges) const {
  r_edges.clear();
  if (!polygon_ || polygon_->empty()) return;
  if (++current_stamp_ == 0) { std::fill(stamp_.begin(), stamp_.end(), 0); current_stamp_ = 1; }
  for (std::int64_t cy = cellY(std::min(a.y, b.y)); cy <= cellY(std::max(a.y, b.y)); ++cy)
    for (std::int64_t cx = cellX(std::min(a.x, b.x)); cx <= cellX(std::max(a.x, b.x)); ++cx) {
      const std::int64_t c = cy * columns_ + cx;
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const int e = cell_edges_[k];
        if (stamp_[e] != current_stamp_) { stamp_[e] = current_stamp_; r_edges.push_back(e); }
      }
    }
}

bool SegmentGrid::crossesOutside(Vec2 a, Vec2 b, int skip_first, int skip_count) const {
  thread_local std::vector<int> edges;
  candidates(a, b, edges);
  const int n = static_cast<int>(polygon_->size());
  for (int e : edges) {
    if (((e - skip_first) % n + n) % n < skip_count) continue;
    if (segmentsCrossProperly(a, b, (*polygon_)[e], (*polygon_)[(e + 1) % n])) return true;
  }
  return false;
}

double SegmentGrid::distanceTo(Vec2 p, double floor) const {
  double best = std::numeric_limits<double>::infinity();  // squared until the end
  if (!polygon_ || polygon_->empty()) return best;
  const double floor2 = floor < 0.0 ? -1.0 : floor * floor;
  const int n = static_cast<int>(polygon_->size());
  const std::int64_t px = cellX(p.x), py = cellY(p.y);
  // Outside the grid, p's cell is clamped into it; clamping only moves p's cell towards
  // every grid cell, so the ring bound below stays a lower bound on the distance.
  for (std::int64_t r = 0; r <= std::max(columns_, rows_); ++r) {
    // Cells at Chebyshev ring r hold points at least (r - 1) * cell_ away.
    const double ring = std::max(0.0, (static_cast<double>(r) - 1.0) * cell_);
    if (best <= ring * ring) break;
    for (std::int64_t cy = py - r; cy <= py + r; ++cy) {
      if (cy < 0 || cy >= rows_) continue;
      const bool edge_row = (cy == py - r || cy == py + r);
      for (std::int64_t cx = px - r; cx <= px + r; cx += (edge_row ? 1 : std::max<std::int64_t>(2 * r, 1))) {
        if (cx < 0 || cx >= columns_) continue;
        const std::int64_t c = cy * columns_ + cx;
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const int e = cell_edges_[k];
          best = std::min(best, pointSegmentDistanceSquared(p, (*polygon_)[e], (*polygon_)[(e + 1) % n]));
          if (best <= floor2) return std::sqrt(best);
        }
      }
    }
  }
  return std::sqrt(best);
}

}  // namespace tutrace::detail
