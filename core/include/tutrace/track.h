// Stage 4b, tracking (not in the paper): carries every kept vertex to where its point
// of the object went, and fits the shape's transform track.
// Spatial pruning leaves each vertex on a vertex of every frame's dense contour, so it
// hops between them (the "slide" of a few px a frame) and an in-between of two keys
// is a blend of different parts of the object. Here each vertex is carried from frame
// to frame by the fitted motion and settled on the next traced boundary, within a
// window along it around where it was carried or around its untangled position (which
// keeps the coverage that untangling and spatial pruning chose: parts that appear get
// vertices; a frame the carried vertices cannot cover keeps the untangled ones). The
// transform of every frame is then fitted to the carried points and refined on frame
// 0's whole traced boundary (so it does not drift), and keyed with its own bound; the
// points are kept in the shape's own coordinates.
#pragma once

#include <vector>

#include "tutrace/animated_shape.h"
#include "tutrace/complex.h"
#include "tutrace/frame_boundaries.h"
#include "tutrace/matching.h"
#include "tutrace/progress.h"
#include "tutrace/refit.h"

namespace tutrace {

// Default-constructed: off (the paper's pipeline); productDefaults() turns both on.
struct TrackParams {
  TransformKind transform = TransformKind::None;
  bool follow_material = false;   // carry the vertices; off keeps their untangled positions
  double slide_window = 20.0;     // px along the boundary a vertex may settle from where it was carried (or its untangled position)
  double transform_tolerance = 0.05;  // px: farthest the keyed transform may move a point from the fitted one
  bool operator==(const TrackParams&) const = default;
};

struct TrackResult {
  AnimatedPolygon image;  // the vertices on every frame, image coordinates (re-placed when refit is on)
  AnimatedPolygon local;  // the same in the shape's own coordinates under the keyed transform
  TransformTrack transform;  // kind, centre and keys (frame numbers are frame indices from 0)
  std::vector<Affine2> frame_transform;  // [F] the keyed track at every frame
  int frames_reverted = 0;  // frames whose carried polygon crossed itself and kept the untangled one
};

// `polygon`: the spatially pruned vertices on every frame; `matches[f]`: ICP of frame
// f onto f + 1 (the motion's first guess); `boundaries`: each frame's traced boundary.
// Re-placement (`refit`) runs on the carried vertices.
TrackResult trackShape(const AnimatedPolygon& polygon, const std::vector<FrameMatch>& matches,
                       const FrameBoundaries& boundaries, const TrackParams& params, const RefitParams& refit,
                       const Progress& progress = {});

}  // namespace tutrace
