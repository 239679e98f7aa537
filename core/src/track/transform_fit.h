// Private to tracking: least-squares transforms between corresponding point sets and
// the fewest keys of a transform track.
#pragma once

#include <vector>

#include "support/boundary_path.h"
#include "tutrace/animated_shape.h"
#include "tutrace/complex.h"

namespace tutrace::detail {

// The map M (p - center) + center + t of `kind` (similarity: rotation and uniform
// scale; affine: any 2x2) taking from[i] nearest to to[i] in weighted least squares.
// Identity for None, fewer than 2 points (3 for affine) or a degenerate spread.
Affine2 fitTransform(TransformKind kind, const Vec2* from, const Vec2* to, const double* weights, int count, Vec2 center);

// The same with weights lowered for points the first fits leave far off (parts that
// deform beyond the transform), so the transform follows the bulk of the shape.
Affine2 fitTransformRobust(TransformKind kind, const Vec2* from, const Vec2* to, int count, Vec2 center, double scale_px);

// `initial` refined so that it carries the points `source` (frame 0's traced boundary)
// onto the traced boundary `target` (indexed by `grid`): point-to-plane ICP, each
// iteration a linear least-squares solve, with Cauchy weights of scale `scale_px` so
// that parts deforming beyond the transform count less. Hundreds of boundary points
// average the pixel steps away, which the shape's few vertices cannot.
Affine2 alignToBoundary(TransformKind kind, const std::vector<Vec2>& source, Vec2 center, const BoundaryPath& target,
                        const SegmentGrid& grid, const Affine2& initial, int iterations, double scale_px);

// A key holding `map` (rotation unwrapped to within 180 degrees of `previous_rotate`).
TransformKey keyOf(TransformKind kind, int frame, const Affine2& map, double previous_rotate);

// Keys (a subset of `frames`' indices, first and last always) such that the keyed
// track moves every point of points[f] (image positions at frame f, which maps[f]
// produced) by at most `tolerance` from maps[f]; RDP over the frames.
TransformTrack keyTransformTrack(TransformKind kind, Vec2 center, const std::vector<Affine2>& maps,
                                 const std::vector<std::vector<Vec2>>& local_points, double tolerance);

// `maps` smoothed over time by a Gaussian of `sigma` frames (truncated and renormalised
// at the ends): a similarity's rotation, log scale and translation apart, an affine
// map's entries. A transform fitted to a deforming shape jitters from frame to frame;
// each jitter moves every point in the shape's own coordinates and costs point keys.
std::vector<Affine2> smoothTransforms(TransformKind kind, const std::vector<Affine2>& maps, double sigma);

// How far the points' trajectories in the shape's own coordinates (image positions
// `image` mapped back by `maps`) are from straight: the mean over the points of the
// length of each frame's second difference, summed over the frames. Linear keys follow
// a straight trajectory for free.
double localBending(const std::vector<Affine2>& maps, const AnimatedPolygon& image, Vec2 center);

}  // namespace tutrace::detail
