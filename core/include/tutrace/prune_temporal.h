// Stage 4b, temporal pruning (paper section 7.2): keep only the keyframes needed for
// linear interpolation to stay within theta_kf, by Ramer-Douglas-Peucker over frames.
// The first and last frames are always kept.
#pragma once

#include <vector>

#include "tutrace/animated_shape.h"
#include "tutrace/complex.h"
#include "tutrace/frame_boundaries.h"
#include "tutrace/progress.h"

namespace tutrace {

enum class TemporalError {
  // Default. Distance from each interpolated vertex and edge midpoint to that frame's
  // traced boundary (the normal error), beyond the same point's own distance on that
  // frame. Vertices slide 2-8 px a frame along the contour, which costs no raster
  // error, so a position criterion would keep nearly every frame; the midpoints catch
  // edges that cut across a concavity while their vertices slide along its walls.
  Boundary,
  // Distance from each interpolated vertex to the same vertex's own position on that
  // frame (time-synchronised, per vertex).
  Position,
  // The paper's literal reading: perpendicular distance in R^2N from the stacked key
  // cycle to the line through the two bounding keys (not time-synchronised).
  PaperR2N,
};

// Frames `first` to `last` (indices, inclusive) of a local re-keying.
struct FrameSpan {
  int first = 0, last = 0;
  bool operator==(const FrameSpan&) const = default;
};

struct TemporalPruneParams {
  double theta_kf = 3.0;  // px
  TemporalError error = TemporalError::Boundary;
  std::vector<int> forced_keyframes;  // frame indices that must stay keys (e.g. pinned edits)
  // Local re-keying, as an artist's edit expects it: when `held_keyframes` (the keys of
  // an earlier run, frame indices) is not empty, they are the keys everywhere but inside
  // the open spans, whose ends stay keys and whose inner frames are keyed afresh (the
  // forced keys among them kept). Overlapping spans count as one. Empty: the whole shot
  // is keyed.
  std::vector<int> held_keyframes;
  std::vector<FrameSpan> open_spans;
  bool operator==(const TemporalPruneParams&) const = default;
};

struct TemporalPruneResult {
  std::vector<int> keyframes;        // indices into the polygon's frames, sorted
  std::vector<int> added_for_crossing;  // keys re-inserted because an in-between frame crossed
  double max_deviation = 0.0;        // px, of the kept result over all in-between frames
};

// `boundaries` (one per frame, e.g. the crack-midpoint traces) are needed only for
// TemporalError::Boundary (may be null otherwise). After RDP, every in-between frame
// is checked for proper crossings and the frame with the most is made a key, until
// none is left. Deviations and crossing counts are computed in parallel over frames.
TemporalPruneResult pruneTemporal(const AnimatedPolygon& polygon, const FrameBoundaries* boundaries,
                                  const TemporalPruneParams& params, const Progress& progress = {});
// The same from bare boundaries, indexed first (for the boundary error).
TemporalPruneResult pruneTemporal(const AnimatedPolygon& polygon, const std::vector<Polygon>& boundaries,
                                  const TemporalPruneParams& params, const Progress& progress = {});

// Keys of a tracked shape (tutrace/track.h), fitted: the fewest keys found such that,
// with each key's points the least-squares fit of the frames around it (shape
// coordinates, under the frame's transform), every frame's in-between stays within
// theta_kf of its traced boundary (the boundary error, beyond the tracked vertices'
// own distance). Only theta_kf and forced_keyframes are used.
struct FittedKeyResult {
  std::vector<int> keyframes;         // frame indices, sorted, first and last included
  std::vector<Polygon> key_points;    // [keyframes.size()] shape coordinates
  std::vector<int> added_for_crossing;
  double max_deviation = 0.0;         // px, over every in-between frame
};
struct TrackResult;
FittedKeyResult pruneTemporalFitted(const TrackResult& track, const FrameBoundaries& boundaries,
                                    const TemporalPruneParams& params, const Progress& progress = {});

// The same for a Bezier shape (tutrace/curve.h): anchors and handles keyed together,
// each key's control polygon fitted like the points above, smooth anchors' handles
// kept opposite; theta_kf bounds the curve's samples (anchors and four points a
// segment) against each frame's traced boundary. key_points hold control polygons.
// Crossings are those of the curve as AnimatedShape draws it under `transform` (frame
// indices from 0; empty: the identity), on frames and half frames; a key locked to its
// frame holds that frame's curve with the handles shortened of each segment that
// crosses there or at the half frame to the next.
struct CurveResult;
FittedKeyResult pruneTemporalCurve(const CurveResult& curve, const TransformTrack& transform,
                                   const FrameBoundaries& boundaries, const TemporalPruneParams& params,
                                   const Progress& progress = {});

}  // namespace tutrace
