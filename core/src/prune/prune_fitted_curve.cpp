// Keys of a Bezier shape: the control polygon's entries are keyed like a tracked
// polygon's vertices (prune_fitted.cpp), so anchors and handles share every key.
#include <cmath>

#include "curve/bezier_fit.h"
#include "curve/curve_crossings.h"
#include "prune/key_fit.h"
#include "support/parallel.h"
#include "support/segment_grid.h"
#include "tutrace/curve.h"
#include "tutrace/prune_temporal.h"

namespace tutrace {

namespace {

// Where a segment is sampled for the bound: its anchor and three points inside, so a
// handle that bends the segment away from the boundary counts, not just its ends.
constexpr double kSampleAt[] = {0.0, 0.25, 0.5, 0.75};
constexpr int kSamplesPerSegment = 4;

Vec2 segmentSample(const Polygon& controls, int i, double t) {
  const int count = static_cast<int>(controls.size());
  const Vec2 p0 = controls[3 * i + 1], p1 = controls[3 * i + 2];
  return detail::segmentPoint(p0, p1, controls[(3 * i + 3) % count], controls[(3 * i + 4) % count], t);
}

// The control polygon hosts draw at `frame` (AnimatedShape::evaluateCurve, so the
// same bits) for keys `from` at frame `from_key` and `to` at `to_key` (the same key
// where one is held), control polygons of `count` entries in shape coordinates.
Polygon drawnControls(int from_key, const Vec2* from, int to_key, const Vec2* to, int count,
                      const TransformTrack& transform, double frame) {
  AnimatedShape shape;
  shape.curve = CurveKind::Bezier;
  shape.transform = transform;
  for (const auto& [key, values] : {std::pair{from_key, from}, std::pair{to_key, to}}) {
    if (!shape.keyframes.empty() && shape.keyframes.back().frame == key) continue;
    CurveFrame curve = curveFromControls(Polygon(values, values + count));
    shape.keyframes.push_back({key, std::move(curve.points), std::move(curve.in), std::move(curve.out)});
  }
  return controlPolygon(shape.evaluateCurve(frame));
}

// The frames' own control polygons `local` as a key locked to its frame holds them:
// the handles shortened of each segment that crosses, as hosts draw it, on its frame
// or between two consecutive frames both keys. The curves were kept simple in the
// image, one frame at a time, and the map to shape coordinates and back may round a
// touch into a crossing. Where even the anchors cross nothing is done here.
AnimatedPolygon ownShapes(const AnimatedPolygon& fitted, const TransformTrack& transform) {
  const int count = fitted.vertex_count, m = count / 3, frames = fitted.frame_count;
  AnimatedPolygon local = fitted;
  std::vector<int> halvings(static_cast<std::size_t>(frames) * m, 0);
  std::vector<std::vector<int>> own(frames), between(frames);
  std::vector<char> changed(frames, 1);
  // Each check sees only a few segments move from one round to the next.
  std::vector<detail::CrossingCheck> own_check(frames), between_check(frames);
  // Each round halves every crossing segment's handles once; rounds end when none
  // crosses or all that do have no handles left.
  for (bool any = true; any;) {
    detail::parallelFor(frames, [&](int f) {
      const Vec2* shape = &local.points[static_cast<std::size_t>(f) * count];
      if (changed[f])
        own[f] = detail::crossingSegments(drawnControls(f, shape, f, shape, count, transform, f), own_check[f]);
      if (f + 1 < frames && (changed[f] || changed[f + 1]))
        between[f] = detail::crossingSegments(drawnControls(f, shape, f + 1, shape + count, count, transform, f + 0.5),
                                              between_check[f]);
    });
    std::vector<char> shorten(static_cast<std::size_t>(frames) * m, 0);
    for (int f = 0; f < frames; ++f) {
      for (int i : own[f]) shorten[static_cast<std::size_t>(f) * m + i] = 1;
      for (int i : between[f]) shorten[static_cast<std::size_t>(f) * m + i] = shorten[static_cast<std::size_t>(f + 1) * m + i] = 1;
    }
    any = false;
    std::fill(changed.begin(), changed.end(), 0);
    for (int f = 0; f < frames; ++f)
      for (int i = 0; i < m; ++i) {
        const std::size_t at = static_cast<std::size_t>(f) * m + i;
        if (!shorten[at] || halvings[at] == detail::kHandleHalvings) continue;
        any = true;
        changed[f] = 1;
        const double keep = ++halvings[at] == detail::kHandleHalvings ? 0.0 : std::ldexp(1.0, -halvings[at]);
        // Segment i's handles: anchor i's out, anchor i + 1's in.
        for (const auto& [handle, anchor] : {std::pair{3 * i + 2, 3 * i + 1}, std::pair{(3 * i + 3) % count, (3 * i + 4) % count}}) {
          const Vec2 p = fitted.at(anchor, f);
          local.at(handle, f) = p + keep * (fitted.at(handle, f) - p);
        }
      }
  }
  return local;
}

// A smooth anchor's handles opposite again after a fit that moved each on its own:
// along their mean direction, each keeping its length.
void alignSmoothHandles(Vec2* controls, const std::vector<char>& corner) {
  for (std::size_t i = 0; i < corner.size(); ++i) {
    if (corner[i]) continue;
    Vec2& in = controls[3 * i];
    const Vec2 p = controls[3 * i + 1];
    Vec2& out = controls[3 * i + 2];
    const double in_length = distance(in, p), out_length = distance(out, p);
    if (in_length == 0.0 || out_length == 0.0) continue;  // one handle: nothing to align
    Vec2 direction = (1.0 / out_length) * (out - p) - (1.0 / in_length) * (in - p);
    const double length = norm(direction);
    if (length == 0.0) continue;
    direction = (1.0 / length) * direction;
    in = p - in_length * direction;
    out = p + out_length * direction;
  }
}

}  // namespace

FittedKeyResult pruneTemporalCurve(const CurveResult& curve, const TransformTrack& transform,
                                   const FrameBoundaries& boundaries, const TemporalPruneParams& params,
                                   const Progress& progress) {
  std::vector<Affine2> frame_transform;
  if (!transform.isIdentity())
    for (int f = 0; f < curve.local.frame_count; ++f) frame_transform.push_back(transform.at(f));
  detail::KeyFitProblem problem = detail::KeyFitProblem::make(curve.local, curve.image, frame_transform);
  problem.center = transform.center;
  // A handle's error bends its segment whichever way it goes: it weighs fully in every
  // direction (the tangential discount is for points sliding along the outline).
  for (int f = 0; f < problem.frames(); ++f) {
    const Affine2 m = frame_transform.empty() ? Affine2{} : frame_transform[f];
    for (int i = 0; i < problem.vertices(); ++i) {
      if (i % 3 == 1) continue;
      double* w = &problem.weight[(static_cast<std::size_t>(f) * problem.vertices() + i) * 3];
      w[0] = m.a * m.a + m.b * m.b, w[1] = m.a * m.c + m.b * m.d, w[2] = m.c * m.c + m.d * m.d;
    }
  }
  problem.own = ownShapes(curve.local, transform);
  problem.constrain = [&curve](Vec2* values) { alignSmoothHandles(values, curve.corner); };
  // The control polygon and the curve, each simple as drawn.
  const int count = curve.local.vertex_count;
  problem.drawn_crossings = [&](int from_key, const Vec2* from, int to_key, const Vec2* to, double frame) {
    return detail::crossingSegments(drawnControls(from_key, from, to_key, to, count, transform, frame)).size();
  };
  const int m = static_cast<int>(curve.anchors.size()), frames = problem.frames();
  const int samples = kSamplesPerSegment * m;
  const auto& grids = boundaries.index().grids;
  // Only what the interpolation adds to each sample's own distance counts.
  std::vector<double> own(static_cast<std::size_t>(frames) * samples);
  detail::parallelFor(frames, [&](int f) {
    const Polygon controls = curve.image.frame(f);
    for (int k = 0; k < samples; ++k)
      own[static_cast<std::size_t>(f) * samples + k] =
          grids[f].distanceTo(segmentSample(controls, k / kSamplesPerSegment, kSampleAt[k % kSamplesPerSegment]));
  });
  const detail::FrameDeviation deviation = [&](int f, const Polygon& controls) {
    return detail::pairedStray(samples, [&](int k, double floor) {
      const Vec2 sample = segmentSample(controls, k / kSamplesPerSegment, kSampleAt[k % kSamplesPerSegment]);
      const double o = own[static_cast<std::size_t>(f) * samples + k];
      return grids[f].distanceTo(sample, floor + o) - o;
    });
  };
  return detail::selectFittedKeys(problem, deviation, params, progress);
}

}  // namespace tutrace
