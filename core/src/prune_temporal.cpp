#include "tutrace/prune_temporal.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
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
      // interpolation adds to it counts. Filled on first use (NaN until then): bounds
      // settle most samples without it.
      own_.assign(static_cast<std::size_t>(polygon.frame_count) * 2 * polygon.vertex_count,
                  std::numeric_limits<double>::quiet_NaN());
      // Bounds every coordinate and own distance (a sample is no farther from the
      // boundary than from its first vertex), which scales the rounding margin of below().
      for (int f = 0; f < polygon.frame_count; ++f) {
        double extent = 0.0;
        for (int v = 0; v < polygon.vertex_count; ++v)
          extent = std::max({extent, std::abs(polygon.at(v, f).x), std::abs(polygon.at(v, f).y)});
        if (!(*boundaries)[f].empty()) extent += std::abs((*boundaries)[f][0].x) + std::abs((*boundaries)[f][0].y);
        scale_ = std::max(scale_, extent);
      }
    }
  }

  // Sample k of frame f: vertex k/2 for even k, the midpoint of the edge after it for odd k.
  Vec2 sample(int f, int k) const { return sampleOf(polygon_.at(k / 2, f), polygon_.at((k / 2 + 1) % polygon_.vertex_count, f), k); }
  static Vec2 sampleOf(Vec2 vertex, Vec2 next, int k) { return k % 2 == 0 ? vertex : lerp(vertex, next, 0.5); }

  // Deviation at frame f of the interpolation between keys a < f < b. Not const: it
  // fills frame f's own distances, so calls for one frame must not overlap (each
  // parallel pass below measures a frame at most once).
  double at(int a, int b, int f) {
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
      raise(p, own(f, 2 * v));
      raise(lerp(p, q, 0.5), own(f, 2 * v + 1));
    }
    return worst;
  }

  // True when at(a, b, f) is surely below `limit`, usually far cheaper than at(): each
  // sample is settled by the first of these that shows its distance beyond its own one
  // stays under the limit (less a margin): the triangle inequality from its own
  // position, the grid's O(1) bound, a query with that floor. Only for the boundary
  // error (the others cost little); same calling rule as at().
  bool below(int a, int b, int f, double limit) {
    if (mode_ != TemporalError::Boundary) return false;
    // at() is not the exact maximum: its running maximum can creep up by an ulp of
    // (worst + own) per sample, and every distance carries a few ulps of the
    // coordinates. The margin is about 10^4 times both.
    const int n = polygon_.vertex_count;
    const double margin = 1e-12 * (2.0 * n + 64.0) * (1.0 + std::abs(limit) + scale_);
    const double c = limit - margin;
    if (!(c > 0.0)) return false;  // at() is never negative
    const double t = static_cast<double>(f - a) / (b - a);
    const detail::SegmentGrid& grid = (*grids_)[f];
    auto within = [&](Vec2 s, Vec2 own_position, int k) {
      if (squaredNorm(s - own_position) <= c * c) return true;
      const double bound = grid.distanceBound(s);
      if (bound <= c) return true;
      const double floor = own(f, k) + c;
      return bound <= floor || grid.distanceTo(s, floor) <= floor;
    };
    for (int v = 0; v < n; ++v) {
      const int w = v + 1 < n ? v + 1 : 0;
      const Vec2 p = lerp(polygon_.at(v, a), polygon_.at(v, b), t);
      const Vec2 q = lerp(polygon_.at(w, a), polygon_.at(w, b), t);
      const Vec2 p_own = polygon_.at(v, f);
      if (!within(p, p_own, 2 * v) || !within(lerp(p, q, 0.5), lerp(p_own, polygon_.at(w, f), 0.5), 2 * v + 1)) return false;
    }
    return true;
  }

 private:
  double own(int f, int k) {
    double& d = own_[static_cast<std::size_t>(f) * 2 * polygon_.vertex_count + k];
    if (std::isnan(d)) d = (*grids_)[f].distanceTo(sample(f, k));
    return d;
  }

  const AnimatedPolygon& polygon_;
  TemporalError mode_;
  const std::vector<detail::SegmentGrid>* grids_ = nullptr;
  std::vector<double> own_;  // [F * 2N] boundary distance of each sample on its own frame, NaN until needed
  double scale_ = 0.0;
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

// Every in-between frame of the given spans, with its span's index, flattened so that one
// parallelFor covers all of them (a thread start per span costs more than a short span's work).
void spanFrames(const std::vector<Span>& spans, std::vector<int>& r_span_of, std::vector<int>& r_frames) {
  r_span_of.clear();
  r_frames.clear();
  for (int i = 0; i < static_cast<int>(spans.size()); ++i)
    for (int f = spans[i].a + 1; f < spans[i].b; ++f) {
      r_span_of.push_back(i);
      r_frames.push_back(f);
    }
}

// m = max(m, v) for any number of threads (relaxed: m is only ever a floor for
// below(), which any value m took is valid as).
void raiseTo(std::atomic<double>& m, double v) {
  double current = m.load(std::memory_order_relaxed);
  while (v > current && !m.compare_exchange_weak(current, v, std::memory_order_relaxed)) {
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
  DeviationMeasure measure(polygon, boundaries, params.error);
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
  // Each frame's deviation under its latest span: exact, or (exact[f] == 0) a bound it
  // is surely below. measured_in: the span that accepted the frame, for max_deviation.
  std::vector<double> deviation(frames, 0.0);
  std::vector<char> exact(frames, 0);
  std::vector<Span> measured_in(frames, Span{0, 0});
  std::vector<int> span_of, todo;
  int visited = 0;
  while (!level.empty()) {
    if (progress.cancelled()) throw Cancelled{};
    spanFrames(level, span_of, todo);
    // RDP needs a span's largest deviation exactly only when it is above theta_kf, and
    // then only from its first frame reaching it: a frame surely below theta_kf or below
    // a value another frame of its span reached is neither. Each span's floor is the
    // larger of theta_kf and its running maximum; which frames are measured exactly
    // depends on the threads' timing, the keys do not.
    std::vector<std::atomic<double>> floors(level.size());
    for (std::atomic<double>& floor : floors) floor.store(params.theta_kf, std::memory_order_relaxed);
    detail::parallelFor(static_cast<int>(todo.size()), [&](int i) {
      const Span s = level[span_of[i]];
      const int f = todo[i];
      const double limit = floors[span_of[i]].load(std::memory_order_relaxed);
      exact[f] = !measure.below(s.a, s.b, f, limit);
      deviation[f] = exact[f] ? measure.at(s.a, s.b, f) : limit;
      if (exact[f]) raiseTo(floors[span_of[i]], deviation[f]);
    });
    next.clear();
    for (const Span& s : level) {
      if (s.b - s.a < 2) continue;
      // The first frame of largest deviation, as std::max_element, among those measured
      // exactly (if it is above theta_kf, every other frame is surely below it).
      int worst_frame = -1;
      for (int f = s.a + 1; f < s.b; ++f)
        if (exact[f] && (worst_frame < 0 || deviation[worst_frame] < deviation[f])) worst_frame = f;
      visited += s.b - s.a - 1;
      if (worst_frame >= 0 && deviation[worst_frame] > params.theta_kf) {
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
      const Span s = spans[span_of[i]];
      crossings[todo[i]] = findProperCrossings(interpolatedFrame(polygon, s.a, s.b, todo[i])).size();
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
  // The largest deviation left over every in-between frame under its final span. RDP
  // measured each under its final span unless a crossing key split that span since;
  // only a frame not surely below the largest exact value so far is measured (again).
  double largest = 0.0;
  spans.clear();
  todo.clear();
  for (std::size_t k = 0; k + 1 < result.keyframes.size(); ++k) {
    const Span s{result.keyframes[k], result.keyframes[k + 1]};
    const bool measured = s.b - s.a >= 2 && measured_in[s.a + 1].a == s.a && measured_in[s.a + 1].b == s.b;
    for (int f = s.a + 1; f < s.b; ++f) {
      if (!measured) exact[f] = 0, deviation[f] = std::numeric_limits<double>::infinity();
      if (exact[f]) {
        largest = std::max(largest, deviation[f]);
      } else {
        todo.push_back(f);
        spans.push_back(s);
      }
    }
  }
  std::atomic<double> running(largest);
  detail::parallelFor(static_cast<int>(todo.size()), [&](int i) {
    const int f = todo[i];
    const double limit = running.load(std::memory_order_relaxed);
    if (deviation[f] <= limit || measure.below(spans[i].a, spans[i].b, f, limit)) return;
    raiseTo(running, measure.at(spans[i].a, spans[i].b, f));
  });
  result.max_deviation = running.load();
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
