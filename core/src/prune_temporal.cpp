#include "tutrace/prune_temporal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "segment_grid.h"

namespace tutrace {

namespace {

class DeviationMeasure {
 public:
  DeviationMeasure(const AnimatedPolygon& polygon, const std::vector<Polygon>& boundaries, TemporalError mode)
      : polygon_(polygon), mode_(mode) {
    if (mode == TemporalError::Boundary) {
      if (static_cast<int>(boundaries.size()) != polygon.frame_count)
        throw std::logic_error("pruneTemporal: one boundary per frame is needed for the boundary error");
      grids_.reserve(boundaries.size());
      for (const Polygon& b : boundaries) grids_.emplace_back(b, 4.0);
    }
  }

  // Deviation at frame f of the interpolation between keys a < f < b.
  double at(int a, int b, int f) const {
    const double t = static_cast<double>(f - a) / (b - a);
    const int n = polygon_.vertex_count;
    double worst = 0.0;
    if (mode_ == TemporalError::PaperR2N) {
      // Perpendicular distance of X_f from the line X_a X_b in R^2N.
      double dd = 0.0, wd = 0.0, ww = 0.0;
      for (int v = 0; v < n; ++v) {
        const Vec2 d = polygon_.at(v, b) - polygon_.at(v, a), w = polygon_.at(v, f) - polygon_.at(v, a);
        dd += dot(d, d); wd += dot(w, d); ww += dot(w, w);
      }
      return std::sqrt(std::max(0.0, dd > 0.0 ? ww - wd * wd / dd : ww));
    }
    for (int v = 0; v < n; ++v) {
      const Vec2 p = lerp(polygon_.at(v, a), polygon_.at(v, b), t);
      const double e = mode_ == TemporalError::Boundary ? grids_[f].distanceTo(p) : distance(p, polygon_.at(v, f));
      worst = std::max(worst, e);
    }
    return worst;
  }

 private:
  const AnimatedPolygon& polygon_;
  TemporalError mode_;
  std::vector<detail::SegmentGrid> grids_;
};

Polygon interpolatedFrame(const AnimatedPolygon& polygon, int a, int b, int f) {
  const double t = static_cast<double>(f - a) / (b - a);
  Polygon shape(polygon.vertex_count);
  for (int v = 0; v < polygon.vertex_count; ++v) shape[v] = lerp(polygon.at(v, a), polygon.at(v, b), t);
  return shape;
}

}  // namespace

TemporalPruneResult pruneTemporal(const AnimatedPolygon& polygon, const std::vector<Polygon>& boundaries,
                                  const TemporalPruneParams& params, const Progress& progress) {
  const int frames = polygon.frame_count;
  TemporalPruneResult result;
  if (frames <= 2) {
    for (int f = 0; f < frames; ++f) result.keyframes.push_back(f);
    return result;
  }
  const DeviationMeasure measure(polygon, boundaries, params.error);
  std::vector<char> is_key(frames, 0);
  is_key[0] = is_key[frames - 1] = 1;
  std::vector<std::pair<int, int>> stack{{0, frames - 1}};
  int visited = 0;
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    if (b - a < 2) continue;
    if (progress.cancelled()) throw Cancelled{};
    int worst_frame = -1;
    double worst = -1.0;
    for (int f = a + 1; f < b; ++f) {
      const double d = measure.at(a, b, f);
      if (d > worst) { worst = d; worst_frame = f; }
    }
    visited += b - a - 1;
    progress.report(std::min(0.8, 0.8 * visited / (frames * 4.0)));
    if (worst > params.theta_kf) {
      is_key[worst_frame] = 1;
      stack.push_back({worst_frame, b});
      stack.push_back({a, worst_frame});
    }
  }
  // Interpolation may cross on an in-between frame even when both keys are simple:
  // make the worst such frame a key until none crosses.
  for (;;) {
    if (progress.cancelled()) throw Cancelled{};
    int worst_frame = -1;
    std::size_t worst_count = 0;
    int a = 0;
    for (int f = 1; f < frames; ++f) {
      if (is_key[f]) { a = f; continue; }
      int b = f + 1;
      while (!is_key[b]) ++b;
      const std::size_t count = findProperCrossings(interpolatedFrame(polygon, a, b, f)).size();
      if (count > worst_count) { worst_count = count; worst_frame = f; }
    }
    if (worst_frame < 0) break;
    is_key[worst_frame] = 1;
    result.added_for_crossing.push_back(worst_frame);
  }
  for (int f = 0; f < frames; ++f)
    if (is_key[f]) result.keyframes.push_back(f);
  for (std::size_t k = 0; k + 1 < result.keyframes.size(); ++k)
    for (int f = result.keyframes[k] + 1; f < result.keyframes[k + 1]; ++f)
      result.max_deviation = std::max(result.max_deviation, measure.at(result.keyframes[k], result.keyframes[k + 1], f));
  progress.report(1.0);
  return result;
}

}  // namespace tutrace
