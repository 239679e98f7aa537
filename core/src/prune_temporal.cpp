#include "tutrace/prune_temporal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "parallel.h"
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
      // The samples' own distance to the boundary on their own frame: only what the
      // interpolation adds to it counts.
      const int n = polygon.vertex_count;
      own_.resize(static_cast<std::size_t>(polygon.frame_count) * 2 * n);
      for (int f = 0; f < polygon.frame_count; ++f)
        for (int k = 0; k < 2 * n; ++k) own_[static_cast<std::size_t>(f) * 2 * n + k] = grids_[f].distanceTo(sample(f, k));
    }
  }

  // Sample k of frame f: vertex k/2 for even k, the midpoint of the edge after it for odd k.
  Vec2 sample(int f, int k) const { return sampleOf(polygon_.at(k / 2, f), polygon_.at((k / 2 + 1) % polygon_.vertex_count, f), k); }
  static Vec2 sampleOf(Vec2 vertex, Vec2 next, int k) { return k % 2 == 0 ? vertex : lerp(vertex, next, 0.5); }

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
    if (mode_ == TemporalError::Position) {
      for (int v = 0; v < n; ++v) worst = std::max(worst, distance(lerp(polygon_.at(v, a), polygon_.at(v, b), t), polygon_.at(v, f)));
      return worst;
    }
    // Boundary: vertices and edge midpoints, so an edge that cuts across a concavity
    // while its vertices slide along the walls is caught too.
    const double* own = own_.data() + static_cast<std::size_t>(f) * 2 * n;
    for (int k = 0; k < 2 * n; ++k) {
      const int v = k / 2, w = (v + 1) % n;
      const Vec2 p = sampleOf(lerp(polygon_.at(v, a), polygon_.at(v, b), t), lerp(polygon_.at(w, a), polygon_.at(w, b), t), k);
      worst = std::max(worst, grids_[f].distanceTo(p, worst + own[k]) - own[k]);
    }
    return worst;
  }

 private:
  const AnimatedPolygon& polygon_;
  TemporalError mode_;
  std::vector<detail::SegmentGrid> grids_;
  std::vector<double> own_;  // [F * 2N] boundary distance of each sample on its own frame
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
  for (int f : params.forced_keyframes)
    if (f >= 0 && f < frames) is_key[f] = 1;
  // RDP runs inside each span between consecutive forced keys.
  std::vector<std::pair<int, int>> stack;
  for (int a = 0, b = 1; b < frames; ++b)
    if (is_key[b]) { stack.push_back({a, b}); a = b; }
  int visited = 0;
  while (!stack.empty()) {
    // Plain ints, not a structured binding: clang 14 (the sanitizer/fuzz compiler)
    // cannot capture a binding in the lambda below.
    const int a = stack.back().first, b = stack.back().second;
    stack.pop_back();
    if (b - a < 2) continue;
    if (progress.cancelled()) throw Cancelled{};
    std::vector<double> deviation(b - a - 1);
    detail::parallelFor(b - a - 1, [&](int k) { deviation[k] = measure.at(a, b, a + 1 + k); });
    const int worst_frame = a + 1 + static_cast<int>(std::max_element(deviation.begin(), deviation.end()) - deviation.begin());
    const double worst = deviation[worst_frame - a - 1];
    visited += b - a - 1;
    progress.report(std::min(0.8, 0.8 * visited / (frames * 4.0)));
    if (worst > params.theta_kf) {
      is_key[worst_frame] = 1;
      stack.push_back({worst_frame, b});
      stack.push_back({a, worst_frame});
    }
  }
  // Interpolation may cross on an in-between frame even when both keys are simple:
  // make the worst such frame a key until none crosses. Crossing counts are cached per
  // frame; a new key only changes the frames of the segment it splits.
  std::vector<std::size_t> crossings(frames, 0);
  auto recount = [&](int a, int b) {
    detail::parallelFor(b - a - 1, [&](int k) {
      crossings[a + 1 + k] = findProperCrossings(interpolatedFrame(polygon, a, b, a + 1 + k)).size();
    });
  };
  for (int a = 0, b = 1; b < frames; ++b)
    if (is_key[b]) { recount(a, b); a = b; }
  for (;;) {
    if (progress.cancelled()) throw Cancelled{};
    const int worst_frame = static_cast<int>(std::max_element(crossings.begin(), crossings.end()) - crossings.begin());
    if (crossings[worst_frame] == 0) break;
    int a = worst_frame, b = worst_frame;
    while (!is_key[a]) --a;
    while (!is_key[b]) ++b;
    is_key[worst_frame] = 1;
    crossings[worst_frame] = 0;
    result.added_for_crossing.push_back(worst_frame);
    recount(a, worst_frame);
    recount(worst_frame, b);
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
