// The shape's side of the motion metrics (motion_metrics.h): every figure evaluates the
// shape through AnimatedShape::evaluate, so a transform track counts as it is drawn.
#include "tutrace/motion_metrics.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "support/parallel.h"
#include "support/segment_grid.h"

namespace tutrace {

namespace {

constexpr double kSampleStep = 0.5;          // px between outline samples, at most
constexpr double kMaxSamplesPerEdge = 1e6;   // a corrupt shape's huge edge stays affordable

bool alive(const AnimatedShape& shape, int frame) {
  return !shape.keyframes.empty() && shape.vertexCount() > 0 && frame >= shape.first_frame && frame <= shape.last_frame;
}

// Calls fn(p) for points every <= kSampleStep px along each edge of the closed outline,
// each edge from its first vertex on (its last is the next edge's first).
template <class Fn>
void forEachOutlineSample(const Polygon& outline, Fn&& fn) {
  const std::size_t n = outline.size();
  for (std::size_t e = 0; e < n; ++e) {
    const Vec2 a = outline[e], b = outline[(e + 1) % n];
    const double length = distance(a, b);
    const double steps = std::isfinite(length) ? std::clamp(std::ceil(length / kSampleStep), 1.0, kMaxSamplesPerEdge) : 1.0;
    const int count = static_cast<int>(steps);
    for (int k = 0; k < count; ++k) fn(lerp(a, b, k / steps));
  }
}

// The pairs f -> f + 1 (frame index i of `boundaries` to i + 1) with both frames in the
// shape's lifetime, and with both masks non-empty when `need_masks`.
std::vector<int> framePairs(const AnimatedShape& shape, const MaskBoundaries& boundaries, bool need_masks) {
  std::vector<int> pairs;
  for (int i = 0; i + 1 < boundaries.frameCount(); ++i) {
    const int frame = boundaries.firstFrame() + i;
    if (!alive(shape, frame) || !alive(shape, frame + 1)) continue;
    if (need_masks && (boundaries.empty(i) || boundaries.empty(i + 1))) continue;
    pairs.push_back(i);
  }
  return pairs;
}

}  // namespace

namespace {

// The edge distance of whatever `outlines(frame)` draws (none: no shape on that frame).
template <class Outlines>
EdgeDistance edgeDistanceOf(Outlines&& outlines, const MaskBoundaries& boundaries, const Progress& progress) {
  enum class Outcome { Skipped, Measured, WithoutShape, WithoutMask };
  const int frames = boundaries.frameCount();
  std::vector<std::vector<double>> samples(static_cast<std::size_t>(frames));
  std::vector<Outcome> outcome(static_cast<std::size_t>(frames), Outcome::Skipped);
  std::vector<DistanceStats> stats(static_cast<std::size_t>(frames));
  detail::parallelFor(frames, [&](int i) {
    if (progress.cancelled()) throw Cancelled{};
    const std::size_t slot = static_cast<std::size_t>(i);
    const int frame = boundaries.firstFrame() + i;
    const std::vector<Polygon> drawn = outlines(frame);
    if (drawn.empty()) {
      if (!boundaries.empty(i)) outcome[slot] = Outcome::WithoutShape;
      return;
    }
    if (boundaries.empty(i)) {
      outcome[slot] = Outcome::WithoutMask;
      return;
    }
    std::vector<detail::SegmentGrid> grids;
    grids.reserve(drawn.size());  // the grids point into `drawn`, which no longer moves
    std::size_t expected = boundaries.midpointCount(i);
    for (const Polygon& outline : drawn) {
      grids.emplace_back(outline);
      expected += static_cast<std::size_t>(perimeter(outline) / kSampleStep) + outline.size();
    }
    std::vector<double>& d = samples[slot];
    d.reserve(expected);
    for (const Polygon& loop : boundaries.loops(i))
      for (Vec2 m : loop) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const detail::SegmentGrid& grid : grids) nearest = std::min(nearest, grid.distanceTo(m));
        d.push_back(nearest);
      }
    for (const Polygon& outline : drawn) forEachOutlineSample(outline, [&](Vec2 p) { d.push_back(boundaries.distanceTo(i, p)); });
    stats[slot] = summarizeDistances(d);
    outcome[slot] = Outcome::Measured;
  });
  EdgeDistance result;
  std::vector<double> pooled;
  for (int i = 0; i < frames; ++i) {
    const std::size_t slot = static_cast<std::size_t>(i);
    if (outcome[slot] == Outcome::WithoutShape) ++result.frames_without_shape;
    if (outcome[slot] == Outcome::WithoutMask) ++result.frames_without_mask;
    if (outcome[slot] != Outcome::Measured) continue;
    result.frames.push_back({boundaries.firstFrame() + i, stats[slot]});
    pooled.insert(pooled.end(), samples[slot].begin(), samples[slot].end());
    samples[slot] = {};
  }
  result.shot = summarizeDistances(pooled);
  return result;
}

}  // namespace

EdgeDistance measureEdgeDistance(const AnimatedShape& shape, const MaskBoundaries& boundaries, const Progress& progress) {
  return edgeDistanceOf(
      [&](int frame) { return alive(shape, frame) ? std::vector<Polygon>{shape.outline(frame)} : std::vector<Polygon>{}; },
      boundaries, progress);
}

EdgeDistance measureEdgeDistance(const ShapeSet& set, const MaskBoundaries& boundaries, const Progress& progress) {
  return edgeDistanceOf(
      [&](int frame) {
        std::vector<Polygon> drawn;
        for (const AnimatedShape& shape : set.shapes)
          if (alive(shape, frame)) drawn.push_back(shape.outline(frame));
        return drawn;
      },
      boundaries, progress);
}

KeyCounts countKeys(const AnimatedShape& shape, int frames) {
  KeyCounts keys;
  keys.vertices = shape.vertexCount();
  keys.point_keys = shape.keyframeCount();
  keys.frames = frames;
  keys.keys_per_frame = frames > 0 ? static_cast<double>(keys.point_keys) / frames : 0.0;
  keys.transform_keys = shape.transform.isIdentity() ? 0 : static_cast<int>(shape.transform.keyframes.size());
  keys.complexity = static_cast<long long>(keys.vertices) * keys.point_keys + 4LL * keys.transform_keys;
  for (const Keyframe& key : shape.keyframes) {
    const Polygon points = shape.evaluate(key.frame);
    long long stacked = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (distance(points[i], points[(i + 1) % points.size()]) < kStackedPointPx) ++stacked;
    keys.stacked_points += stacked;
    if (stacked > 0) keys.stacked_frames.push_back(key.frame);
  }
  return keys;
}

VertexMotion measureVertexMotion(const AnimatedShape& shape, const std::vector<RigidTransform>& rigid,
                                 int rigid_first_frame) {
  VertexMotion result;
  if (!alive(shape, shape.first_frame)) return result;
  const std::size_t n = static_cast<std::size_t>(shape.vertexCount());
  double slide = 0.0, swim = 0.0;
  long long slide_samples = 0, swim_samples = 0;
  Polygon from = shape.evaluate(shape.first_frame);
  for (int f = shape.first_frame; f < shape.last_frame; ++f) {
    Polygon to = shape.evaluate(f + 1);
    const long long j = static_cast<long long>(f) - rigid_first_frame;
    const PreparedTransform motion(j >= 0 && j < static_cast<long long>(rigid.size()) ? rigid[static_cast<std::size_t>(j)]
                                                                                     : RigidTransform{});
    for (std::size_t v = 0; v < n; ++v) {
      const Vec2 moved = to[v] - motion.apply(from[v]);
      swim += norm(moved);
      ++swim_samples;
      const Vec2 tangent = to[(v + 1) % n] - to[(v + n - 1) % n];
      const double length = norm(tangent);
      if (length <= 0.0) continue;
      slide += std::abs(dot(moved, tangent)) / length;
      ++slide_samples;
    }
    from = std::move(to);
  }
  result.slide_px = slide_samples ? slide / static_cast<double>(slide_samples) : 0.0;
  result.swim_px = swim_samples ? swim / static_cast<double>(swim_samples) : 0.0;
  return result;
}

std::vector<RigidTransform> rigidMotions(const std::vector<FrameMatch>& matches) {
  std::vector<RigidTransform> motions;
  motions.reserve(matches.size());
  for (const FrameMatch& m : matches) motions.push_back(m.transform);
  return motions;
}

TruthSwim measureTruthSwim(const AnimatedShape& shape, const MaskBoundaries& boundaries, const TruthFlow& flow) {
  const std::vector<int> pairs = framePairs(shape, boundaries, false);
  struct Sums {
    double swim = 0.0, object = 0.0;
    long long swim_samples = 0, object_samples = 0;
  };
  std::vector<Sums> sums(pairs.size());
  detail::parallelFor(static_cast<int>(pairs.size()), [&](int k) {
    const int i = pairs[static_cast<std::size_t>(k)], frame = boundaries.firstFrame() + i;
    Sums& s = sums[static_cast<std::size_t>(k)];
    const Polygon from = shape.evaluate(frame), to = shape.evaluate(frame + 1);
    for (std::size_t v = 0; v < from.size(); ++v) s.swim += distance(to[v], flow(frame, from[v]));
    s.swim_samples = static_cast<long long>(from.size());
    for (const Polygon& loop : boundaries.loops(i))
      for (Vec2 m : loop) {
        s.object += distance(flow(frame, m), m);
        ++s.object_samples;
      }
  });
  Sums total;
  for (const Sums& s : sums) {
    total.swim += s.swim;
    total.object += s.object;
    total.swim_samples += s.swim_samples;
    total.object_samples += s.object_samples;
  }
  TruthSwim result;
  if (total.swim_samples > 0) result.swim_px = total.swim / static_cast<double>(total.swim_samples);
  if (total.object_samples > 0) result.object_motion_px = total.object / static_cast<double>(total.object_samples);
  if (result.object_motion_px > 0.0) result.percent = 100.0 * result.swim_px / result.object_motion_px;
  return result;
}

double jumpThreshold(const MaskBoundaries::PairMotion& motion) { return 2.0 * motion.p99 + 3.0; }

Jumps findJumps(const AnimatedShape& shape, const MaskBoundaries& boundaries) {
  Jumps result;
  for (int i : framePairs(shape, boundaries, true)) {
    const int frame = boundaries.firstFrame() + i;
    const Polygon from = shape.evaluate(frame), to = shape.evaluate(frame + 1);
    const double threshold = jumpThreshold(boundaries.pairMotion(i));
    long long jumps = 0;
    for (std::size_t v = 0; v < from.size(); ++v) {
      const double ratio = distance(from[v], to[v]) / threshold;
      result.worst_ratio = std::max(result.worst_ratio, ratio);
      if (ratio > 1.0) ++jumps;
    }
    result.count += jumps;
    if (jumps > 0) result.frames.push_back(frame);
  }
  return result;
}

HalfFrames measureHalfFrames(const AnimatedShape& shape, const MaskBoundaries& boundaries, const Progress& progress) {
  const std::vector<int> pairs = framePairs(shape, boundaries, true);
  struct Half {
    bool crossing = false;
    double excess = 0.0;  // mean distance - allowance
  };
  std::vector<Half> halves(pairs.size());
  detail::parallelFor(static_cast<int>(pairs.size()), [&](int k) {
    if (progress.cancelled()) throw Cancelled{};
    const int i = pairs[static_cast<std::size_t>(k)];
    const Polygon outline = shape.outline(boundaries.firstFrame() + i + 0.5);
    Half& half = halves[static_cast<std::size_t>(k)];
    half.crossing = !findProperCrossings(outline).empty();
    double sum = 0.0;
    long long samples = 0;
    forEachOutlineSample(outline, [&](Vec2 p) {
      sum += std::min(boundaries.distanceTo(i, p), boundaries.distanceTo(i + 1, p));
      ++samples;
    });
    const double allowance = 1.0 + 0.5 * boundaries.pairMotion(i).mean;
    half.excess = (samples ? sum / static_cast<double>(samples) : 0.0) - allowance;
  });
  HalfFrames result;
  result.measured = static_cast<int>(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const int frame = boundaries.firstFrame() + pairs[k];
    if (halves[k].crossing) result.crossing_frames.push_back(frame);
    if (halves[k].excess > 0.0) {
      result.astray_frames.push_back(frame);
      result.worst_excess_px = std::max(result.worst_excess_px, halves[k].excess);
    }
  }
  return result;
}

std::vector<int> HalfFrames::failedFrames() const {
  std::vector<int> failed;
  std::set_union(crossing_frames.begin(), crossing_frames.end(), astray_frames.begin(), astray_frames.end(),
                 std::back_inserter(failed));
  return failed;
}

MotionMetrics measureMotion(const AnimatedShape& shape, const MaskBoundaries& boundaries, const MotionOptions& options,
                            const Progress& progress) {
  // Fractions by the parts' typical cost: the edge distance and the half frames.
  auto done = [&](double fraction) {
    if (progress.cancelled()) throw Cancelled{};
    progress.report(fraction);
  };
  MotionMetrics metrics;
  metrics.edge = measureEdgeDistance(shape, boundaries, progress);
  done(0.5);
  metrics.keys = countKeys(shape, boundaries.frameCount());
  metrics.motion = measureVertexMotion(shape, options.rigid, boundaries.firstFrame());
  if (options.truth) {
    metrics.has_truth = true;
    metrics.truth = measureTruthSwim(shape, boundaries, options.truth);
  }
  metrics.jumps = findJumps(shape, boundaries);
  done(0.55);
  metrics.half_frames = measureHalfFrames(shape, boundaries, progress);
  done(1.0);
  return metrics;
}

}  // namespace tutrace
