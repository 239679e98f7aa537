#include <algorithm>
#include <cmath>
#include <optional>

#include "support/boundary_path.h"
#include "support/parallel.h"
#include "support/segment_grid.h"
#include "track/boundary_placement.h"
#include "track/point_spacing.h"
#include "track/transform_fit.h"
#include "tutrace/track.h"

namespace tutrace {

namespace {

// Squared px of a vertex's distance from its carried position weigh as much as this
// many squared px of boundary misfit (summed over the boundary points an edge spans).
constexpr double kMaterialWeight = 1.0;
// An edge farther than this from the boundary it spans frees its vertices from the material.
constexpr double kStrayPx = 3.0;
// Farther than this from the boundary, a carried vertex has lost its part of the object.
constexpr double kLostPx = 8.0;
// Consecutive vertices are kept this far apart: closer than half a pixel they look like
// one point in a host, and the key fit may then move them a little.
constexpr double kPointGapPx = 0.6;
// Every how many traced boundary points of frame 0 the transform is aligned with.
constexpr std::size_t kBoundaryStride = 2;
// Smoothings (Gaussian sigma in frames, 0: each frame's own fit) the transform track is
// chosen among: the one that leaves the points' own trajectories straightest, by at
// least kSmoothingGain of the bending. A rigid object is followed exactly; on a
// deforming one the fit's jitter is smoothed away where it clearly dominates (a
// smoother track lets the keys drift further from each frame's fit, up to the bound).
constexpr double kTransformSmoothings[] = {0.0, 2.0};
constexpr double kSmoothingGain = 0.8;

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

// Where on this frame's boundary each vertex's search is centred: the point nearest to
// where the motion carried it. The untangled vertices slide along the object, so only
// where the carried point is lost (farther than kLostPx from the boundary: the part it
// stood on is gone) or out of the cycle's order against its neighbour by more than
// twice the window (it fell onto another part, across a gap) does the search centre on
// its untangled position instead. Unwrapped like the anchors.
std::vector<long> carriedCentres(const std::vector<Vec2>& predicted, const std::vector<long>& anchors,
                                 const Polygon& boundary, const detail::SegmentGrid& grid, int window) {
  const int n = static_cast<int>(predicted.size());
  const long m = static_cast<long>(boundary.size());
  auto wrapStep = [m](long step) {
    step = ((step % m) + m) % m;
    return step >= m / 2 ? step - m : step;
  };
  std::vector<long> centres(n);
  for (int i = 0; i < n; ++i) {
    const long k = detail::nearestBoundaryIndex(grid, boundary, predicted[i]);
    const bool lost = squaredNorm(boundary[static_cast<std::size_t>(k)] - predicted[i]) > kLostPx * kLostPx;
    centres[i] = lost ? anchors[i] : k;
    if (i > 0) {
      const long step = wrapStep(centres[i] - centres[i - 1]);
      const long expected = anchors[i] - anchors[i - 1];
      centres[i] = std::abs(step - expected) > 2L * window ? centres[i - 1] + expected : centres[i - 1] + step;
    } else {
      centres[0] = anchors[0] + wrapStep(centres[0] - anchors[0]);
    }
  }
  return centres;
}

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
      auto place = [&](const std::vector<long>* centres, const Vec2* predictions) {
        std::vector<long> at = detail::placeOnBoundary(chords, anchors[f], centres, window, predictions, kMaterialWeight);
        // An edge that strays from the boundary it spans (a part grew, or the motion
        // did not carry its vertices there) frees its ends, and every vertex untangling
        // put on that stretch, from the material: placed again by the fit alone, they
        // cover it as untangling did.
        if (predictions) {
          std::vector<char> released(n, 0);
          bool any = false;
          const long m = chords.size();
          for (int i = 0; i < n; ++i) {
            const int j = (i + 1) % n;
            const long end = j == 0 ? at[0] + m : at[j];
            if (detail::chordStray(boundaries[f], at[i], end) <= kStrayPx) continue;
            released[i] = released[j] = 1, any = true;
            for (int k = 0; k < n; ++k)
              for (long turn = -1; turn <= 1; ++turn)
                if (anchors[f][k] + turn * m >= at[i] && anchors[f][k] + turn * m <= end) released[k] = 1;
          }
          if (any) at = detail::placeOnBoundary(chords, anchors[f], centres, window, predictions, kMaterialWeight, &released);
        }
        for (int i = 0; i < n; ++i) carried.at(i, f) = chords.point(at[i]);
        return at;
      };
      // The largest stray of a placement's edges from the boundary they span.
      auto stray = [&](const std::vector<long>& at) {
        double worst = 0.0;
        for (int i = 0; i < n; ++i) {
          const long end = i + 1 < n ? at[i + 1] : at[0] + chords.size();
          worst = std::max(worst, detail::chordStray(boundaries[f], at[i], end));
        }
        return worst;
      };
      if (f == 0) {
        place(nullptr, nullptr);
        continue;
      }
      for (int i = 0; i < n; ++i) previous[i] = carried.at(i, f - 1);
      // The motion from the previous frame: ICP's first guess, refined on the carried
      // vertices settled on this boundary.
      Affine2 motion = affineOf(matches[f - 1].transform);
      for (int round = 0; round < 2; ++round) {
        for (int i = 0; i < n; ++i) settled[i] = path.nearest(grids[f], motion.apply(previous[i], {0, 0})).point;
        motion = detail::fitTransformRobust(TransformKind::Similarity, previous.data(), settled.data(), n, {0, 0}, 3.0);
      }
      for (int i = 0; i < n; ++i) predicted[i] = motion.apply(previous[i], {0, 0});
      const std::vector<long> centres = carriedCentres(predicted, anchors[f], boundaries[f], grids[f], window);
      // Carried vertices that cannot cover the frame as well as the untangled ones (a
      // part grew where none of them can reach) give way to the untangled vertices,
      // whose coverage untangling chose.
      if (stray(place(&centres, predicted.data())) > stray(anchors[f]) + kStrayPx || !isSimple(carried.frame(f))) {
        for (int i = 0; i < n; ++i) carried.at(i, f) = polygon.at(i, f);
        ++result.frames_reverted;
      }
    }
  }
  progress.report(0.5);
  result.image = refit.enabled ? refitToBoundary(carried, boundaries, refit).polygon : carried;
  // Re-placement can bring two vertices together, and untangling stacks them.
  auto spreadStacked = [](Polygon& frame) { detail::spreadStackedPoints(frame, kPointGapPx); };
  detail::parallelFor(frames, [&](int f) {
    Polygon frame = result.image.frame(f);
    spreadStacked(frame);
    for (int i = 0; i < n; ++i) result.image.at(i, f) = frame[static_cast<std::size_t>(i)];
  });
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
      fitted[f] = f == 0 ? guess : detail::alignToBoundary(params.transform, source, center, path, grids[f], guess, 5, 2.0);
    });
    double straightest = 0.0;
    std::vector<Affine2> chosen = fitted;
    for (double sigma : kTransformSmoothings) {
      std::vector<Affine2> candidate = detail::smoothTransforms(params.transform, fitted, sigma);
      const double bending = detail::localBending(candidate, result.image, center);
      if (sigma == kTransformSmoothings[0] || bending < kSmoothingGain * straightest)
        straightest = bending, chosen = std::move(candidate);
    }
    fitted = std::move(chosen);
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
        Polygon image = source->frame(f), local(n), back(n);
        if (source != &result.image) spreadStacked(image);
        for (int i = 0; i < n; ++i) {
          local[i] = m.applyInverse(image[i], center);
          back[i] = m.apply(local[i], center);
        }
        const bool last = source == &polygon;
        if (last || (isSimple(local) && isSimple(back))) {
          for (int i = 0; i < n; ++i) result.local.at(i, f) = local[i], result.image.at(i, f) = image[i];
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
