#include "tutrace/prune_temporal.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "prune/key_hold.h"
#include "support/parallel.h"
#include "support/segment_grid.h"

namespace tutrace {

namespace {

// A sample that bounds did not settle: where it is, and the most it may add beyond
// its own distance.
struct OpenSample {
  Vec2 s;
  double most;
  int k;
};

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
      // The largest coordinate magnitude of the vertices plus the largest of each
      // boundary's first vertex: no sample is farther than 1.5 scale from any boundary
      // (nor from its first vertex), which sets the rounding margins.
      double vertex_extent = 0.0, boundary_extent = 0.0;
      for (Vec2 p : polygon.points) vertex_extent = std::max({vertex_extent, std::abs(p.x), std::abs(p.y)});
      for (int f = 0; f < polygon.frame_count; ++f)
        if (!(*boundaries)[f].empty())
          boundary_extent = std::max(boundary_extent, std::abs((*boundaries)[f][0].x) + std::abs((*boundaries)[f][0].y));
      const double scale = vertex_extent + boundary_extent;
      slack_ = 1e-13 * (2.0 * polygon.vertex_count + 1.0) * (1.0 + scale);
      triangle_margin_ = 1e-9 * (1.0 + scale);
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

  // Bounds on at(a, b, f), far cheaper to get. at() is within `slack()` above the ideal
  // maximum I = max(0, max over samples of (distance - own distance)), whatever the
  // order of the samples: its running maximum only ever takes such a value, or creeps
  // up by an ulp of (worst + own) when a query stops within its floor. I itself is
  // computed exactly here above a given floor, at no risk of creep: a sample counts
  // only with an exact distance, the others are shown not to raise the maximum.
  // Returns max(floor, I). For the boundary error only; same calling rule as at().
  double ideal(int a, int b, int f, double floor) {
    const double t = static_cast<double>(f - a) / (b - a);
    const int n = polygon_.vertex_count;
    const detail::SegmentGrid& grid = (*grids_)[f];
    double worst = std::max(0.0, floor);
    // A sample adds nothing beyond worst when its distance is at most its own one plus
    // the way from its own position (the rounding of both distances is far below the
    // margin), or at most the grid's bound. First pass: the samples these do not settle
    // at the starting floor, with the smaller of the two as what each may add at most.
    thread_local std::vector<OpenSample> open;
    open.clear();
    const double reach = worst - triangle_margin_, reach2 = reach > 0.0 ? reach * reach : -1.0;
    // A sample the triangle inequality did not settle (away2: its squared way from its own position).
    auto consider = [&](Vec2 s, double away2, int k) {
      const double bound = grid.distanceBound(s);
      if (bound <= worst) return;
      open.push_back({s, std::min(bound, std::sqrt(away2) + triangle_margin_), k});
    };
    const Vec2* at_a = &polygon_.points[static_cast<std::size_t>(a) * n];
    const Vec2* at_b = &polygon_.points[static_cast<std::size_t>(b) * n];
    const Vec2* at_f = &polygon_.points[static_cast<std::size_t>(f) * n];
    Vec2 p = lerp(at_a[0], at_b[0], t);
    double p_away2 = squaredNorm(p - at_f[0]);
    for (int v = 0; v < n; ++v) {
      const int w = v + 1 < n ? v + 1 : 0;
      const Vec2 q = lerp(at_a[w], at_b[w], t);
      const double q_away2 = squaredNorm(q - at_f[w]);
      if (p_away2 > reach2) consider(p, p_away2, 2 * v);
      // A midpoint is no farther from its own position than the farther of its ends is.
      if (std::max(p_away2, q_away2) > reach2) {
        const Vec2 middle = lerp(p, q, 0.5);
        const double away2 = squaredNorm(middle - lerp(at_f[v], at_f[w], 0.5));
        if (away2 > reach2) consider(middle, away2, 2 * v + 1);
      }
      p = q, p_away2 = q_away2;
    }
    // Second pass. A query has worst as its floor, before the own distance (at least 0)
    // is known: a distance within worst adds nothing, a larger one is exact. The sample
    // that may add the most goes first: its exact distance often settles the rest.
    auto settle = [&](const OpenSample& o) {
      if (o.most <= worst) return;
      const double d = grid.distanceTo(o.s, worst);
      if (d > worst) worst = std::max(worst, d - own(f, o.k));
    };
    if (open.empty()) return worst;
    std::iter_swap(open.begin(), std::max_element(open.begin(), open.end(), [](const OpenSample& x, const OpenSample& y) {
      return x.most < y.most;
    }));
    for (const OpenSample& o : open) settle(o);
    return worst;
  }
  bool hasIdeal() const { return mode_ == TemporalError::Boundary; }
  // An upper bound on at() - I, about 200 times the creep of 2N samples (each at most
  // an ulp of worst + own, both below 1.5 scale).
  double slack() const { return slack_; }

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
  double slack_ = 0.0, triangle_margin_ = 0.0;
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
// parallelFor covers all of them (waking the workers once per span costs more than a
// short span's work). The spans' middle frames come first: deviations tend to peak there, and the
// first ones measured set the floors for the rest.
void spanFrames(const std::vector<Span>& spans, std::vector<int>& r_span_of, std::vector<int>& r_frames) {
  r_span_of.clear();
  r_frames.clear();
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < static_cast<int>(spans.size()); ++i)
      for (int f = spans[i].a + 1, middle = (spans[i].a + spans[i].b) / 2; f < spans[i].b; ++f)
        if ((f == middle) == (pass == 0)) {
          r_span_of.push_back(i);
          r_frames.push_back(f);
        }
}

// m = max(m, v) for any number of threads (relaxed: m only sets the floors of bounds,
// which hold whatever floor they were given).
void raiseTo(std::atomic<double>& m, double v) {
  double current = m.load(std::memory_order_relaxed);
  while (v > current && !m.compare_exchange_weak(current, v, std::memory_order_relaxed)) {
  }
}

// What is known of a frame's deviation (at()) under its latest span: lo <= at() <= hi.
struct Bounds {
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  bool exact = false;  // lo == hi == at()
};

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
  const double theta = params.theta_kf, slack = measure.slack();
  // The results are those of at() on every frame, but at() is called only where bounds
  // leave a choice open (near ties, deviations within slack of theta_kf). Bounds above
  // a floor: a frame whose ideal maximum is at most the floor is then only known to be
  // below floor + slack, which is all a floor 2 slack below a reached value needs.
  std::vector<Bounds> known(frames);
  auto bound = [&](const Span& s, int f, double floor) {
    if (!measure.hasIdeal()) {
      const double v = measure.at(s.a, s.b, f);
      known[f] = {v, v, true};
      return;
    }
    const double ideal = measure.ideal(s.a, s.b, f, floor);
    known[f] = ideal > floor ? Bounds{ideal, ideal + slack, false} : Bounds{0.0, floor + slack, false};
  };
  auto measureExactly = [&](const Span& s, int f) {
    const double v = measure.at(s.a, s.b, f);
    known[f] = {v, v, true};
  };
  std::vector<int> candidates;
  // The first frame of largest deviation in s, as std::max_element, if that deviation
  // is above theta_kf; -1 otherwise. Sequential: its exact measures are rare.
  auto splitFrame = [&](const Span& s) {
    if (!measure.hasIdeal()) {  // every frame exact
      int worst_frame = s.a + 1;
      for (int f = s.a + 2; f < s.b; ++f)
        if (known[worst_frame].lo < known[f].lo) worst_frame = f;
      return known[worst_frame].lo > theta ? worst_frame : -1;
    }
    for (;;) {
      double best = 0.0;
      bool below = true;
      for (int f = s.a + 1; f < s.b; ++f) {
        best = std::max(best, known[f].lo);
        below = below && known[f].hi <= theta;
      }
      if (below) return -1;
      // The frames that may reach the largest deviation (the others are surely below
      // `best`); if several, each is measured exactly.
      candidates.clear();
      bool refined = false;
      for (int f = s.a + 1; f < s.b; ++f)
        if (!(known[f].hi < best)) candidates.push_back(f);
      if (candidates.size() > 1)
        for (int f : candidates)
          if (!known[f].exact) measureExactly(s, f), refined = true;
      if (refined) continue;
      int worst_frame = candidates[0];
      for (int f : candidates)
        if (known[worst_frame].lo < known[f].lo) worst_frame = f;
      if (known[worst_frame].lo > theta) return worst_frame;
      if (known[worst_frame].hi <= theta || known[worst_frame].exact) return -1;
      measureExactly(s, worst_frame);
    }
  };
  const detail::KeyHold hold = detail::keyHold(params, frames);
  std::vector<char> is_key = hold.is_key;
  // Held spans (a local re-keying's keys outside its open spans) stay as they are.
  auto keyed_afresh = [&](int a, int b) { return b - a < 2 || hold.open[a + 1]; };
  // RDP inside each span between consecutive forced keys, one level of the recursion
  // at a time: the spans of a level are independent, so their frames are measured in
  // one parallel pass, and the keys found do not depend on the order of the spans.
  std::vector<Span> level, next;
  for (int a = 0, b = 1; b < frames; ++b)
    if (is_key[b]) {
      if (keyed_afresh(a, b)) level.push_back({a, b});
      a = b;
    }
  std::vector<Span> measured_in(frames, Span{0, 0});  // the span that accepted each frame
  std::vector<int> span_of, todo;
  int visited = 0;
  while (!level.empty()) {
    if (progress.cancelled()) throw Cancelled{};
    spanFrames(level, span_of, todo);
    // Each span's floor: 2 slack below theta_kf, raised to 2 slack below each ideal
    // maximum reached. Which frames get exact bounds depends on the threads' timing;
    // what the bounds decide does not.
    std::vector<std::atomic<double>> floors(level.size());
    for (std::atomic<double>& floor : floors) floor.store(theta - 2.0 * slack, std::memory_order_relaxed);
    detail::parallelFor(static_cast<int>(todo.size()), [&](int i) {
      std::atomic<double>& floor = floors[span_of[i]];
      const double limit = floor.load(std::memory_order_relaxed);
      bound(level[span_of[i]], todo[i], limit);
      if (known[todo[i]].lo > limit) raiseTo(floor, known[todo[i]].lo - 2.0 * slack);
    });
    next.clear();
    for (const Span& s : level) {
      if (s.b - s.a < 2) continue;
      const int worst_frame = splitFrame(s);
      visited += s.b - s.a - 1;
      if (worst_frame >= 0) {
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
    if (is_key[b]) {
      if (keyed_afresh(a, b)) spans.push_back({a, b});
      a = b;
    }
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
  // The largest deviation left, over every in-between frame under its final span. RDP
  // bounded each under its final span unless a crossing key split that span since.
  // Frames known only to be below a floor are bounded (again) above the largest ideal
  // maximum reached, then every frame that may reach the largest is measured exactly.
  std::vector<Span> final_span_of(frames, Span{0, 0});
  std::vector<int> in_between;
  spans.clear();
  todo.clear();
  std::atomic<double> reached(0.0);
  for (std::size_t k = 0; k + 1 < result.keyframes.size(); ++k) {
    const Span s{result.keyframes[k], result.keyframes[k + 1]};
    const bool measured = s.b - s.a >= 2 && measured_in[s.a + 1].a == s.a && measured_in[s.a + 1].b == s.b;
    for (int f = s.a + 1; f < s.b; ++f) {
      if (!measured) known[f] = Bounds{};
      final_span_of[f] = s;
      in_between.push_back(f);
      raiseTo(reached, known[f].lo);
      if (known[f].lo == 0.0 && !known[f].exact) todo.push_back(f);
    }
  }
  detail::parallelFor(static_cast<int>(todo.size()), [&](int i) {
    const int f = todo[i];
    const double limit = reached.load(std::memory_order_relaxed);
    if (known[f].hi < limit) return;  // surely below a deviation reached
    bound(final_span_of[f], f, limit - 2.0 * slack);
    raiseTo(reached, known[f].lo);
  });
  for (bool refined = true; refined;) {
    double best = 0.0;
    for (int f : in_between) best = std::max(best, known[f].lo);
    refined = false;
    for (int f : in_between)
      if (!(known[f].hi < best) && !known[f].exact) measureExactly(final_span_of[f], f), refined = true;
    result.max_deviation = best;
  }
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
