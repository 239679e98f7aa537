#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "curve/bezier_fit.h"
#include "curve/curve_crossings.h"
#include "curve/curve_spans.h"
#include "support/parallel.h"
#include "support/segment_grid.h"
#include "tutrace/curve.h"
#include "tutrace/error.h"

namespace tutrace {

namespace {

// Boundary points (about a pixel apart) on each side that estimate a smooth anchor's
// direction, per px of tolerance: a looser curve follows the boundary at a coarser
// scale, and the staircase of a digital edge needs a few points to average out.
constexpr double kTangentPointsPerPx = 5.0;
constexpr int kFewestTangentPoints = 3;
// The one-sided directions that decide corners reach half as far again.
constexpr double kCornerReach = 1.5;
// A segment may miss the tolerance on a few frames (a pixel flipping, a frame whose
// vertices strayed), by at most this factor; temporal pruning's bound still holds.
constexpr double kOutlierTolerance = 2.0;
constexpr double kOutlierFrames = 0.1;
// The turns refineDirections tries, in radians (8 degrees halved down to 1/8).
constexpr double kRefineSteps[] = {0.14, 0.07, 0.035, 0.0175, 0.0087, 0.0044, 0.0022};
// The most points of a segment's ends that estimate its directions there.
constexpr int kLongestDirectionRun = 30;

using detail::FrameSpans;

struct EdgeCost {
  bool usable = false;
  double squared_error = 0.0;  // summed over every frame's data
};

// One frame's spline over the chosen anchors.
struct FrameCurve {
  std::vector<double> out_length, in_length;  // [M] segment i's handles at anchor i and at anchor i + 1
  std::vector<Vec2> out_dir, in_dir;          // [M] each anchor's directions on this frame
};

Polygon controlsOf(const FrameSpans& spans, const std::vector<int>& anchors, const FrameCurve& curve) {
  const int m = static_cast<int>(anchors.size());
  Polygon controls(3 * static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    const Vec2 p = spans.vertices[anchors[i]];
    controls[3 * i] = p + curve.in_length[(i + m - 1) % m] * curve.in_dir[i];
    controls[3 * i + 1] = p;
    controls[3 * i + 2] = p + curve.out_length[i] * curve.out_dir[i];
  }
  return controls;
}

// The directions of a segment's data at its start (forwards) and its end (backwards),
// each the principal direction of up to a third of its points there: steadier than a
// local estimate along long straight sides. Zero where the points coincide.
void endDirections(const std::vector<Vec2>& points, std::vector<Vec2>& scratch, Vec2& out, Vec2& in) {
  const int size = static_cast<int>(points.size());
  const int reach = std::min(std::clamp(size / 3, 2, kLongestDirectionRun), size);
  scratch.assign(points.rbegin(), points.rbegin() + reach);
  out = detail::principalDirection(points.data(), reach);
  in = detail::principalDirection(scratch.data(), reach);
}

Vec2 rotated(Vec2 v, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// Each segment's fit by the directions it was fitted with, the last few per segment:
// refineDirections fits a segment again with directions it has just tried (each turn
// starts from where the last one left it), and the handles are fitted once more with
// the directions it keeps.
class SegmentFits {
 public:
  explicit SegmentFits(const std::vector<std::vector<Vec2>>& data)
      : data_(data), kept_(data.size()), next_(data.size(), 0), parameters_(data.size()) {}

  const detail::SegmentFit& fit(int i, Vec2 out, Vec2 in) {
    std::array<Kept, kKept>& kept = kept_[static_cast<std::size_t>(i)];
    for (Kept& k : kept)
      if (k.valid && sameBits(k.out, out) && sameBits(k.in, in)) return k.fit;
    Kept& k = kept[static_cast<std::size_t>(next_[static_cast<std::size_t>(i)])];
    next_[static_cast<std::size_t>(i)] = (next_[static_cast<std::size_t>(i)] + 1) % kKept;
    const std::vector<Vec2>& points = data_[static_cast<std::size_t>(i)];
    std::vector<double>& parameters = parameters_[static_cast<std::size_t>(i)];
    if (parameters.size() != points.size()) detail::chordParameters(points, parameters);
    k = {true, out, in, detail::fitSegment(points, &parameters, out, in)};
    return k.fit;
  }

 private:
  // The same bits, not equal values: a fit through -0 and one through +0 may differ.
  static bool sameBits(Vec2 a, Vec2 b) {
    return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
           std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y);
  }
  // A turn tries two directions after the one it starts from, and a segment's
  // directions come back to ones tried a few turns before.
  static constexpr int kKept = 8;
  struct Kept {
    bool valid = false;
    Vec2 out, in;
    detail::SegmentFit fit;
  };
  const std::vector<std::vector<Vec2>>& data_;
  std::vector<std::array<Kept, kKept>> kept_;
  std::vector<int> next_;
  // Each segment's chord-length parameters, the same for every fit of its data.
  std::vector<std::vector<double>> parameters_;
};

// Each anchor's directions turned, a few degrees at a time, while that lowers the
// squared error of the segments beside it: the estimate from a few boundary points
// is noisy, and with the anchors chosen the fit can look at both whole segments. A
// smooth anchor turns both its handles together, so it stays G1.
void refineDirections(const std::vector<std::vector<Vec2>>& data, const std::vector<int>& anchors,
                      const std::vector<char>& corner, FrameCurve& curve, SegmentFits& fits) {
  const int m = static_cast<int>(anchors.size());
  auto segmentError = [&](int i) { return fits.fit(i, curve.out_dir[i], curve.in_dir[(i + 1) % m]).squared_error; };
  // The summed error of the segments after and before anchor i, once both its sides
  // turned, for a turn that must err less than `bound` to be kept. When the segment
  // fitted first (the one that erred more, the likelier to fail alone) reaches the
  // bound by itself, the turn cannot win (squared errors are never negative), and that
  // segment's error alone is returned without fitting the other.
  auto bothSidesError = [&](int i, int before, bool after_first, double bound) {
    const double first = after_first ? segmentError(i) : segmentError(before);
    if (first >= bound) return first;
    return segmentError(i) + segmentError(before);
  };
  // First the better of the local estimate and the segments' own end directions.
  std::vector<Vec2> scratch;
  for (int i = 0; i < m; ++i) {
    const int before = (i + m - 1) % m;
    Vec2 out, in, unused;
    endDirections(data[i], scratch, out, unused);
    endDirections(data[before], scratch, unused, in);
    if (squaredNorm(out) == 0.0 || squaredNorm(in) == 0.0) continue;
    if (!corner[anchors[i]]) {
      const Vec2 mean = out - in;
      if (squaredNorm(mean) == 0.0) continue;
      out = (1.0 / norm(mean)) * mean;
      in = -1.0 * out;
    }
    const double after_error = segmentError(i), before_error = segmentError(before);
    const double local = after_error + before_error;
    const Vec2 kept_out = curve.out_dir[i], kept_in = curve.in_dir[i];
    curve.out_dir[i] = out, curve.in_dir[i] = in;
    if (!(bothSidesError(i, before, after_error >= before_error, local) < local))
      curve.out_dir[i] = kept_out, curve.in_dir[i] = kept_in;
  }
  for (double step : kRefineSteps) {
    for (int i = 0; i < m; ++i) {
      const int before = (i + m - 1) % m;
      const bool is_corner = corner[anchors[i]];
      // A corner's two sides turn apart; a smooth anchor's together.
      for (int side = 0; side < (is_corner ? 2 : 1); ++side) {
        const bool turns_out = !is_corner || side == 0, turns_in = !is_corner || side == 1;
        // The segments the turn changes: after the anchor for its out side, before it for its in side.
        const double out_error = turns_out ? segmentError(i) : 0.0;
        const double in_error = turns_in ? segmentError(before) : 0.0;
        double best = out_error + in_error;
        auto turnedError = [&] {
          if (turns_out && turns_in) return bothSidesError(i, before, out_error >= in_error, best);
          return turns_out ? segmentError(i) : segmentError(before);
        };
        for (double turn : {step, -step}) {
          const Vec2 out = curve.out_dir[i], in = curve.in_dir[i];
          if (turns_out) curve.out_dir[i] = rotated(out, turn);
          if (turns_in) curve.in_dir[i] = rotated(in, turn);
          const double error = turnedError();
          if (error < best) {
            best = error;
            break;
          }
          curve.out_dir[i] = out, curve.in_dir[i] = in;
        }
      }
    }
  }
}

}  // namespace

CurveResult fitCurves(const AnimatedPolygon& image, const AnimatedPolygon& local,
                      const std::vector<Affine2>& frame_transform, Vec2 center, const FrameBoundaries& boundaries,
                      const CurveParams& params, const Progress& progress) {
  const int n = image.vertex_count, frames = image.frame_count;
  if (boundaries.frameCount() != frames)
    throw Error(ErrorKind::BadUsage, "fitCurves: the boundaries are not the polygon's frames");
  CurveResult result;
  if (n < 3 || frames == 0) return result;
  const double tolerance = params.tolerance;
  const int tangent_points = std::max(kFewestTangentPoints, static_cast<int>(std::lround(kTangentPointsPerPx * tolerance)));
  const int corner_points = static_cast<int>(std::lround(kCornerReach * tangent_points));
  const auto& grids = boundaries.index().grids;
  std::vector<FrameSpans> spans(frames);
  detail::parallelFor(frames, [&](int f) {
    spans[f] = detail::makeFrameSpans(image.frame(f), boundaries[f], grids[f], tangent_points, corner_points);
  });
  if (progress.cancelled()) throw Cancelled{};
  // Corner or smooth, once for the shot: the median turn over the frames.
  std::vector<char> corner(n);
  {
    std::vector<double> turns(frames);
    for (int v = 0; v < n; ++v) {
      for (int f = 0; f < frames; ++f) turns[f] = spans[f].turn[v];
      std::nth_element(turns.begin(), turns.begin() + frames / 2, turns.end());
      corner[v] = turns[frames / 2] > params.corner_angle;
    }
  }
  auto startDirection = [&](int f, int v) { return corner[v] ? spans[f].out[v] : spans[f].smooth[v]; };
  auto endDirection = [&](int f, int v) { return corner[v] ? spans[f].in[v] : -1.0 * spans[f].smooth[v]; };

  // Every segment from vertex a spanning 1 .. longest vertices, usable when it fits on
  // every frame (a single edge always is: nothing can stand in for it).
  const int longest = std::max(1, n / 3);
  std::vector<std::vector<EdgeCost>> edges(n);
  const Progress choosing = progress.sub("anchors", 0.0, 0.8);
  detail::CountedProgress counted(choosing, n);
  detail::parallelFor(n, [&](int a) {
    std::vector<Vec2> points, reversed;
    int failures = 0;
    for (int span = 1; span <= longest; ++span) {
      if (progress.cancelled()) throw Cancelled{};
      const int b = (a + span) % n;
      EdgeCost cost{true, 0.0};
      double worst = 0.0;
      int over = 0;
      for (int f = 0; f < frames; ++f) {
        spans[f].spanPoints(a, a + span, points);
        detail::SegmentFit fit = detail::fitSegment(points, startDirection(f, a), endDirection(f, b));
        if (fit.max_error > tolerance) {
          // The directions from the segment's own ends, which the per-frame fit may
          // turn to, before giving the segment up.
          Vec2 out, in;
          endDirections(points, reversed, out, in);
          if (squaredNorm(out) > 0.0 && squaredNorm(in) > 0.0) {
            const detail::SegmentFit own = detail::fitSegment(points, out, in);
            if (own.max_error < fit.max_error) fit = own;
          }
        }
        cost.squared_error += fit.squared_error;
        worst = std::max(worst, fit.max_error);
        if (span > 1 && (fit.max_error > kOutlierTolerance * tolerance ||
                         (fit.max_error > tolerance && ++over > kOutlierFrames * frames))) {
          cost.usable = false;
          break;
        }
      }
      edges[a].push_back(cost);
      // Longer spans rarely fit again once one misses by far, or twice running.
      if (!cost.usable && (worst > 4.0 * tolerance || ++failures >= 2)) break;
      if (cost.usable) failures = 0;
    }
    counted.itemDone();
  });

  // The cycle of fewest anchors (then least squared error) over every start.
  struct Path {
    int anchors = std::numeric_limits<int>::max();
    double squared_error = 0.0;
    int parent = -1;
    bool operator<(const Path& o) const {
      return anchors != o.anchors ? anchors < o.anchors : squared_error < o.squared_error;
    }
  };
  std::vector<int> best_cycle;
  Path best_total;
  std::vector<Path> path(n + 1);
  for (int start = 0; start < n; ++start) {
    std::fill(path.begin(), path.end(), Path{});
    path[0] = {0, 0.0, -1};
    for (int k = 0; k < n; ++k) {
      if (path[k].anchors == std::numeric_limits<int>::max()) continue;
      const std::vector<EdgeCost>& from = edges[(start + k) % n];
      for (int span = 1; span <= static_cast<int>(from.size()) && k + span <= n; ++span) {
        if (!from[span - 1].usable) continue;
        const Path candidate{path[k].anchors + 1, path[k].squared_error + from[span - 1].squared_error, k};
        if (candidate < path[k + span]) path[k + span] = candidate;
      }
    }
    if (!(path[n] < best_total)) continue;
    best_total = path[n];
    best_cycle.clear();
    for (int k = path[n].parent; k >= 0; k = path[k].parent) best_cycle.push_back((start + k) % n);
  }
  // Forced vertices split the segments that skipped them.
  std::vector<int> anchors = best_cycle;
  for (int v : params.forced_anchors)
    if (v >= 0 && v < n) anchors.push_back(v);
  std::sort(anchors.begin(), anchors.end());
  anchors.erase(std::unique(anchors.begin(), anchors.end()), anchors.end());
  progress.report(0.85);

  // Each frame's handles; crossing handles are shortened, and where the anchors alone
  // cross on some frame, the middle vertex of each crossing span joins them.
  std::vector<Polygon> controls(frames);
  for (;;) {
    if (progress.cancelled()) throw Cancelled{};
    const int m = static_cast<int>(anchors.size());
    std::vector<std::vector<int>> crossing(frames);
    std::vector<int> shortened(frames, 0);
    std::vector<double> worst(frames, 0.0);
    detail::parallelFor(frames, [&](int f) {
      FrameCurve curve;
      curve.out_length.resize(m), curve.in_length.resize(m), curve.out_dir.resize(m), curve.in_dir.resize(m);
      std::vector<Vec2> points;
      std::vector<std::vector<Vec2>> data(m);
      for (int i = 0; i < m; ++i) {
        const int a = anchors[i], b = anchors[(i + 1) % m];
        curve.out_dir[i] = startDirection(f, a);
        curve.in_dir[(i + 1) % m] = endDirection(f, b);
        spans[f].spanPoints(a, b > a ? b : b + n, data[i]);
      }
      SegmentFits fits(data);
      refineDirections(data, anchors, corner, curve, fits);
      for (int i = 0; i < m; ++i) {
        const detail::SegmentFit fit = fits.fit(i, curve.out_dir[i], curve.in_dir[(i + 1) % m]);
        curve.out_length[i] = fit.out_length;
        curve.in_length[i] = fit.in_length;
        worst[f] = std::max(worst[f], fit.max_error);
      }
      for (int round = 0; round <= detail::kHandleHalvings; ++round) {
        controls[f] = controlsOf(spans[f], anchors, curve);
        const std::vector<int> segments = detail::crossingSegments(controls[f]);
        if (segments.empty()) return;
        if (round == detail::kHandleHalvings) {
          crossing[f] = segments;
          return;
        }
        for (int i : segments) {
          const double keep = round + 1 == detail::kHandleHalvings ? 0.0 : 0.5;
          curve.out_length[i] *= keep;
          curve.in_length[i] *= keep;
          ++shortened[f];
        }
      }
    });
    std::vector<int> added;
    for (int f = 0; f < frames; ++f)
      for (int i : crossing[f]) {
        const int a = anchors[i], b = anchors[(i + 1) % m];
        const int span = b > a ? b - a : b + n - a;
        if (span > 1) added.push_back((a + span / 2) % n);
      }
    if (added.empty()) {
      for (int f = 0; f < frames; ++f) {
        result.handles_shortened += shortened[f];
        result.max_fit_error = std::max(result.max_fit_error, worst[f]);
      }
      break;
    }
    result.anchors_added += static_cast<int>(added.size());
    anchors.insert(anchors.end(), added.begin(), added.end());
    std::sort(anchors.begin(), anchors.end());
    anchors.erase(std::unique(anchors.begin(), anchors.end()), anchors.end());
  }
  const int m = static_cast<int>(anchors.size());
  result.anchors = anchors;
  for (int v : anchors) result.corner.push_back(corner[v]);
  result.image.vertex_count = result.local.vertex_count = 3 * m;
  result.image.frame_count = result.local.frame_count = frames;
  for (int f = 0; f < frames; ++f) {
    result.image.points.insert(result.image.points.end(), controls[f].begin(), controls[f].end());
    for (int k = 0; k < 3 * m; ++k) {
      // Anchors keep their own shape coordinates exactly; handles are offsets from them
      // through the inverse of the frame's map.
      const Vec2 anchor = local.at(anchors[k / 3], f);
      if (k % 3 == 1 || frame_transform.empty()) {
        result.local.points.push_back(k % 3 == 1 ? anchor : anchor + (controls[f][k] - controls[f][k - k % 3 + 1]));
        continue;
      }
      const Affine2& map = frame_transform[f];
      result.local.points.push_back(anchor + (map.applyInverse(controls[f][k], center) -
                                              map.applyInverse(controls[f][k - k % 3 + 1], center)));
    }
  }
  progress.report(1.0);
  return result;
}

}  // namespace tutrace
