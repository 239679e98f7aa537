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
  DeviationMeasure(const AnimatedPolygon& polygon, const FrameBoundaries* boundaries, TemporalError mode)
      : polygon_(polygon), mode_(mode) {
    if (mode == TemporalError::Boundary) {
      if (!boundaries || boundaries->frameCount() != polygon.frame_count)
        throw std::logic_error("pruneTemporal: one boundary per frame is needed for the boundary error");
      grids_ = &boundaries->index().grids;
      // The samples' own distance to the boundary on their own frame: only what the
      // interpolation adds to it counts.
      const int n = polygon.vertex_count;
      own_.resize(static_cast<std::size_t>(polygon.frame_count) * 2 * n);
      detail::parallelFor(polygon.frame_count, [&](int f) {
        for (int k = 0; k < 2 * n; ++k) own_[static_cast<std::size_t>(f) * 2 * n + k] = (*grids_)[f].distanceTo(sample(f, k));
      });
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
    // while its vertices slide along the walls is caught too. The running maximum is
    // the floor of each query: most stop at the first edge they meet.
    const detail::SegmentGrid& grid = (*grids_)[f];
    const double* own = own_.data() + static_cast<std::size_t>(f) * 2 * n;
    auto raise = [&](Vec2 s, double own_distance) {
      const double floor = worst + own_distance;
      // A query that stops within the floor returns at most the floor, and leaves the
      // maximum as it is whenever floor - own rounds to at most worst (rounding is
      // monotone, so every smaller distance does too): then the grid's bound suffices.
      if (floor - own_distance <= worst && grid.distanceBound(s) <= floor) return;
      worst = std::max(worst, grid.distanceTo(s, floor) - own_distance);
    };
    for (int v = 0; v < n; ++v) {
      const int w = v + 1 < n ? v + 1 : 0;
      const Vec2 p = lerp(polygon_.at(v, a), polygon_.at(v, b), t);
      const Vec2 q = lerp(polygon_.at(w, a), polygon_.at(w, b), t);
      raise(p, own[2 * v]);
      raise(lerp(p, q, 0.5), own[2 * v + 1]);
    }
    return worst;
  }

 private:
  const AnimatedPolygon& polygon_;
  TemporalError mode_;
  const std::vector<detail::SegmentGrid>* grids_ = nullptr;
  std::vector<double> own_;  // [F * 2N] boundary distance of each sample on its own frame
};

Polygon interpolatedFrame(const AnimatedPolygon& polygon, int a, int b, int f) {
  const double t = static_cast<double>(f - a) / (b - a);
  Polygon shape(polygon.vertex_count);
  for (int v = 0; v < polygon.vertex_count; ++v) shape[v] = lerp(polygon.at(v, a), polygon.at(v, b), t);
  return shape;
}

struct Span {
  int a, b;  // consecutive keys
};

// Every in-between frame of the given spans, with its span, flattened so that one
// parallelFor covers all of them (a thread start per span costs more than a short span's work).
void spanFrames(const std::vector<Span>& spans, std::vector<Span>& r_span_of, std::vector<int>& r_frames) {
  r_span_of.clear();
  r_frames.clear();
  for (const Span& s : spans)
    for (int f = s.a + 1; f < s.b; ++f) {
      r_span_of.push_back(s);
      r_frames.push_back(f);
    }
}

}  // namespace

TemporalPruneResult pruneTemporal(const AnimatedPolygon& polygon, const FrameBoundaries* boundaries,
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
  // RDP inside each span between consecutive forced keys, one level of the recursion
  // at a time: the spans of a level are independent, so their frames are measured in
  // one parallel pass, and the keys found do not depend on the order of the spans.
  std::vector<Span> level, next;
  for (int a = 0, b = 1; b < frames; ++b)
    if (is_key[b]) { level.push_back({a, b}); a = b; }
  // Each frame's deviation under the span that accepted it, for max_deviation.
  std::vector<double> deviation(frames, 0.0);
  std::vector<Span> measured_in(frames, Span{0, 0});
  std::vector<Span> span_of;
  std::vector<int> todo;
  int visited = 0;
  while (!level.empty()) {
    if (progress.cancelled()) throw Cancelled{};
    spanFrames(level, span_of, todo);
    detail::parallelFor(static_cast<int>(todo.size()), [&](int i) {
      deviation[todo[i]] = measure.at(span_of[i].a, span_of[i].b, todo[i]);
    });
    next.clear();
    for (const Span& s : level) {
      if (s.b - s.a < 2) continue;
      // The first frame of largest deviation, as std::max_element.
      int worst_frame = s.a + 1;
      for (int f = s.a + 2; f < s.b; ++f)
        if (deviation[worst_frame] < deviation[f]) worst_frame = f;
      visited += s.b - s.a - 1;
      if (deviation[worst_frame] > params.theta_kf) {
        is_key[worst_frame] = 1;
        next.push_back({s.a, worst_frame});
        next.push_back({worst_frame, s.b});
      } else {
        for (int f = s.a + 1; f < s.b; ++f) measured_in[f] = s;
      }
    }
    progress.report(std::min(0.8, 0.8 * visited / (frames * 4.0)));
    std::swap(level, next);
  }
  // Interpolation may cross on an in-between frame even when both keys are simple:
  // make the worst such frame a key until none crosses. Crossing counts are cached per
  // frame; a new key only changes the frames of the span it splits.
  std::vector<std::size_t> crossings(frames, 0);
  auto recount = [&](const std::vector<Span>& spans) {
    spanFrames(spans, span_of, todo);
    detail::parallelFor(static_cast<int>(todo.size()), [&](int i) {
      crossings[todo[i]] = findProperCrossings(interpolatedFrame(polygon, span_of[i].a, span_of[i].b, todo[i])).size();
    });
  };
  std::vector<Span> spans;
  for (int a = 0, b = 1; b < frames; ++b)
    if (is_key[b]) { spans.push_back({a, b}); a = b; }
  recount(spans);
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
    recount({{a, worst_frame}, {worst_frame, b}});
  }
  for (int f = 0; f < frames; ++f)
    if (is_key[f]) result.keyframes.push_back(f);
  // The largest deviation left: RDP measured every in-between frame under its final
  // span, except in the spans that crossing keys split since.
  spans.clear();
  for (std::size_t k = 0; k + 1 < result.keyframes.size(); ++k) {
    const Span s{result.keyframes[k], result.keyframes[k + 1]};
    if (s.b - s.a >= 2 && (measured_in[s.a + 1].a != s.a || measured_in[s.a + 1].b != s.b)) spans.push_back(s);
  }
  spanFrames(spans, span_of, todo);
  detail::parallelFor(static_cast<int>(todo.size()), [&](int i) {
    deviation[todo[i]] = measure.at(span_of[i].a, span_of[i].b, todo[i]);
  });
  for (std::size_t k = 0; k + 1 < result.keyframes.size(); ++k)
    for (int f = result.keyframes[k] + 1; f < result.keyframes[k + 1]; ++f)
      result.max_deviation = std::max(result.max_deviation, deviation[f]);
  progress.report(1.0);
  return result;
}

TemporalPruneResult pruneTemporal(const AnimatedPolygon& polygon, const std::vector<Polygon>& boundaries,
                                  const TemporalPruneParams& params, const Progress& progress) {
  if (params.error != TemporalError::Boundary || polygon.frame_count <= 2)
    return pruneTemporal(polygon, nullptr, params, progress);
  const FrameBoundaries indexed(boundaries);  // DeviationMeasure checks one boundary per frame
  return pruneTemporal(polygon, &indexed, params, progress);
}

}  // namespace tutrace
