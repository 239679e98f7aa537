#include "prune/key_targets.h"

#include <memory>

#include "support/boundary_path.h"
#include "support/parallel.h"
#include "support/segment_grid.h"

namespace tutrace::detail {

namespace {

Vec2 normalOf(Vec2 tangent) { return {-tangent.y, tangent.x}; }

// The direction in which the distance to the boundary grows at p, signed to the side of
// the boundary's normal: off the end of an edge (beyond a corner) that is the direction
// from the nearest point, not the edge's normal.
Vec2 awayFrom(const BoundaryHit& hit, Vec2 p) {
  const Vec2 normal = normalOf(hit.tangent), offset = p - hit.point;
  const double length = norm(offset);
  if (!(length > 1e-9)) return normal;
  const Vec2 away = (1.0 / length) * offset;
  return dot(away, normal) < 0.0 ? -1.0 * away : away;
}

}  // namespace

void aimAtBoundaries(KeyFitProblem& problem, const AnimatedPolygon& image, const FrameBoundaries& boundaries,
                     std::vector<int> follows) {
  const int n = problem.vertices(), frames = problem.frames();
  // How far each tracked outline entry stands off its frame's boundary, signed along
  // the boundary's normal.
  auto offset = std::make_shared<std::vector<double>>(static_cast<std::size_t>(frames) * n, 0.0);
  const auto& grids = boundaries.index().grids;
  parallelFor(frames, [&](int f) {
    const BoundaryPath path(boundaries[f]);
    if (path.empty()) return;
    for (int i = 0; i < n; ++i) {
      if (follows[i] >= 0) continue;
      const Vec2 p = image.at(i, f);
      const BoundaryHit hit = path.nearest(grids[f], p);
      (*offset)[static_cast<std::size_t>(f) * n + i] = dot(p - hit.point, awayFrom(hit, p));
    }
  });
  const KeyFitProblem* fixed = &problem;
  problem.retarget = [fixed, &image, &boundaries, offset, follows = std::move(follows)](
                         int f, const Vec2* in_between, Vec2* target, double* weight) {
    const KeyFitProblem& problem = *fixed;
    const int n = problem.vertices();
    const BoundaryPath path(boundaries[f]);
    const auto& grid = boundaries.index().grids[f];
    const Affine2 m = problem.frame_transform.empty() ? Affine2{} : problem.frame_transform[f];
    const double* tracked_weight = &problem.weight[static_cast<std::size_t>(f) * n * 3];
    for (int i = 0; i < n; ++i) {
      target[i] = problem.local.at(i, f);
      for (int k = 0; k < 3; ++k) weight[3 * i + k] = tracked_weight[3 * i + k];
      if (follows[i] >= 0 || path.empty()) continue;
      const Vec2 p = m.apply(in_between[i], problem.center);
      const BoundaryHit hit = path.nearest(grid, p);
      const Vec2 normal = awayFrom(hit, p), t{normal.y, -normal.x};
      const Vec2 tracked = image.at(i, f);
      const Vec2 aim = hit.point + (*offset)[static_cast<std::size_t>(f) * n + i] * normal +
                       dot(tracked - hit.point, t) * t;
      target[i] = m.applyInverse(aim, problem.center);
      // W = n n^T + w t t^T in the image; A^T W A in shape coordinates, A = [a c; b d].
      const double w = kTangentialWeight;
      const double wxx = normal.x * normal.x + w * t.x * t.x, wxy = normal.x * normal.y + w * t.x * t.y,
                   wyy = normal.y * normal.y + w * t.y * t.y;
      // Columns of A: (a, b) and (c, d).
      const double ax = m.a, ay = m.b, cx = m.c, cy = m.d;
      weight[3 * i] = ax * (wxx * ax + wxy * ay) + ay * (wxy * ax + wyy * ay);
      weight[3 * i + 1] = ax * (wxx * cx + wxy * cy) + ay * (wxy * cx + wyy * cy);
      weight[3 * i + 2] = cx * (wxx * cx + wxy * cy) + cy * (wxy * cx + wyy * cy);
    }
    // Handles move with their anchors.
    for (int i = 0; i < n; ++i)
      if (follows[i] >= 0) target[i] = target[i] + (target[follows[i]] - problem.local.at(follows[i], f));
  };
}

}  // namespace tutrace::detail
