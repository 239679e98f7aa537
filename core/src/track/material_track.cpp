#include <algorithm>
#include <cmath>
#include <optional>

#include "support/boundary_path.h"
#include "support/parallel.h"
#include "support/segment_grid.h"
#include "track/boundary_placement.h"
#include "track/transform_fit.h"
#include "tutrace/track.h"

namespace tutrace {

namespace {

// Squared px of a vertex's distance from its carried position weigh as much as this
// many squared px of boundary misfit (summed over the boundary points an edge spans).
constexpr double kMaterialWeight = 0.3;
// Every how many traced boundary points of frame 0 the transform is aligned with.
constexpr std::size_t kBoundaryStride = 2;

Affine2 affineOf(const RigidTransform& motion) {
  const double c = motion.scale * std::cos(motion.angle), s = motion.scale * std::sin(motion.angle);
  return {c, s, -s, c, motion.translation};
}

// Boundary indices of the untangled vertices on one frame, unwrapped so that each
// follows the previous one by less than half a turn either way: the cyclic order the
// carried vertices keep.
std::vector<long> untangledAnchors(const AnimatedPolygon& polygon, int f, const Polygon& boundary,
                                   const detail::SegmentGrid& grid) {
  const int n = polygon.vertex_count;
  const long m = static_cast<long>(boundary.size());
  std::vector<long> anchors(n);
  for (int i = 0; i < n; ++i) {
    anchors[i] = detail::nearestBoundaryIndex(grid, boundary, polygon.at(i, f));
    if (i > 0) {
      long step = ((anchors[i] - anchors[i - 1]) % m + m) % m;
      if (step >= m / 2) step -= m;
      anchors[i] = anchors[i - 1] + step;
    }
  }
  return anchors;
}

bool crosses(const AnimatedPolygon& polygon, int f) { return !findProperCrossings(polygon.frame(f)).empty(); }

}  // namespace

TrackResult trackShape(const AnimatedPolygon& polygon, const std::vector<FrameMatch>& matches,
                       const FrameBoundaries& boundaries, const TrackParams& params, const RefitParams& refit,
                       const Progress& progress) {
  const int frames = polygon.frame_count, n = polygon.vertex_count;
  TrackResult result;
  AnimatedPolygon carried = polygon;
  if (params.follow_material && frames > 0 && n >= 3) {
    const auto& grids = boundaries.index().grids;
    std::vector<std::vector<long>> anchors(frames);
    detail::parallelFor(frames, [&](int f) {
      if (progress.cancelled()) throw Cancelled{};
      if (boundaries[f].size() >= 2) anchors[f] = untangledAnchors(polygon, f, boundaries[f], grids[f]);
    });
    detail::ChordCost chords;
    const int window = static_cast<int>(std::lround(params.slide_window));
    std::vector<Vec2> previous(n), settled(n), predicted(n);
    for (int f = 0; f < frames; ++f) {
      if (progress.cancelled()) throw Cancelled{};
      const detail::BoundaryPath path(boundaries[f]);
      if (path.empty()) continue;
      chords.assign(boundaries[f]);
      auto place = [&](const Vec2* predictions) {
        const std::vector<long> at = detail::placeOnBoundary(chords, anchors[f], window, predictions, kMaterialWeight);
        for (int i = 0; i < n; ++i) carried.at(i, f) = chords.point(at[i]);
      };
      if (f == 0) {
        place(nullptr);
        continue;
      }
      for (int i = 0; i < n; ++i) previous[i] = carried.at(i, f - 1);
      // The motion from the previous frame: ICP's first guess, refined on the carried
      // vertices settled on this boundary near their untangled positions.
      Affine2 motion = affineOf(matches[f - 1].transform);
      for (int round = 0; round < 3; ++round) {
        for (int i = 0; i < n; ++i) {
          settled[i] = path.nearestOnEdges(motion.apply(previous[i], {0, 0}), anchors[f][i] - window, 2 * window).point;
        }
        motion = detail::fitTransformRobust(TransformKind::Similarity, previous.data(), settled.data(), n, {0, 0}, 3.0);
      }
      for (int i = 0; i < n; ++i) predicted[i] = motion.apply(previous[i], {0, 0});
      place(predicted.data());
      if (crosses(carried, f)) {
        for (int i = 0; i < n; ++i) carried.at(i, f) = polygon.at(i, f);
        ++result.frames_reverted;
      }
    }
  }
  progress.report(0.5);
  result.image = refit.enabled ? refitToBoundary(carried, boundaries, refit).polygon : carried;
  // The transform of every frame against frame 0, from the carried vertices (points of
  // the object, so a point-to-point fit), then keyed.
  result.frame_transform.assign(frames, Affine2{});
  result.local = result.image;
  if (params.transform != TransformKind::None && frames > 0 && n >= 3) {
    Vec2 center{0, 0};
    for (int i = 0; i < n; ++i) center = center + carried.at(i, 0);
    center = (1.0 / n) * center;
    // First from the carried vertices, then refined on frame 0's whole traced boundary.
    std::vector<Affine2> fitted(frames);
    std::vector<Vec2> source;
    for (std::size_t k = 0; k < boundaries[0].size(); k += kBoundaryStride) source.push_back(boundaries[0][k]);
    const auto& grids = boundaries.index().grids;
    detail::parallelFor(frames, [&](int f) {
      if (progress.cancelled()) throw Cancelled{};
      const Affine2 guess = detail::fitTransformRobust(params.transform, &carried.points[0],
                                                       &carried.points[static_cast<std::size_t>(f) * n], n, center, 3.0);
      const detail::BoundaryPath path(boundaries[f]);
      fitted[f] = f == 0 ? guess : detail::alignToBoundary(params.transform, source, center, path, grids[f], guess, 8, 2.0);
    });
    std::vector<int> reverted_after_transform(frames, 0);
    std::vector<std::vector<Vec2>> local_points(frames);
    for (int f = 0; f < frames; ++f) {
      local_points[f].resize(n);
      for (int i = 0; i < n; ++i) local_points[f][i] = fitted[f].applyInverse(result.image.at(i, f), center);
    }
    result.transform = detail::keyTransformTrack(params.transform, center, fitted, local_points, params.transform_tolerance);
    // A polygon that touches itself (re-placement can fold a vertex back along a
    // straight run) is simple, but rounding through the transform may make the touch
    // a crossing: such a frame falls back to the carried, then the untangled vertices.
    detail::parallelFor(frames, [&](int f) {
      const Affine2& m = result.frame_transform[f] = result.transform.at(f);
      const AnimatedPolygon* sources[] = {&result.image, &carried, &polygon};
      for (const AnimatedPolygon* source : sources) {
        Polygon local(n), back(n);
        for (int i = 0; i < n; ++i) {
          local[i] = m.applyInverse(source->at(i, f), center);
          back[i] = m.apply(local[i], center);
        }
        const bool last = source == &polygon;
        if (last || (findProperCrossings(local).empty() && findProperCrossings(back).empty())) {
          for (int i = 0; i < n; ++i) result.local.at(i, f) = local[i], result.image.at(i, f) = source->at(i, f);
          if (source != &result.image) ++reverted_after_transform[f];
          break;
        }
      }
    });
    for (int f = 0; f < frames; ++f) result.frames_reverted += reverted_after_transform[f];
  }
  progress.report(1.0);
  return result;
}

}  // namespace tutrace
