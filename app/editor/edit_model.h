// The artist's edits applied to a pipeline result (no GL, no ImGui): each shape shown
// and exported is its pipeline's shape plus every pin of it, and its keyframe edits.
// Pins are remapped here when an upstream re-run changed the animated-vertex ids.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tutrace/animated_shape.h"
#include "tutrace/pipeline.h"
#include "tutrace/project_file.h"

namespace tutrace::app {

// The shape's control points against the pipeline's vertices: a polygon's point i is
// tracked vertex i (the i-th of the spatially pruned circuit, result.imagePoints()'s
// vertex i); a Bezier shape's anchor i is tracked vertex result.curves->anchors[i].
int controlPointCount(const PipelineResult& result);
// The tracked vertex of control point `point`, or -1 when there is no such point.
int trackedVertexOf(const PipelineResult& result, int point);
// The animated vertex (pin id) of control point `point`, or -1 when there is no such point.
int animatedVertexOf(const PipelineResult& result, int point);
// Index in the shape's control points of animated vertex `vertex`, or -1 when the
// spatial pruning did not keep it or the curve did not make it an anchor.
int controlPointOf(const PipelineResult& result, int vertex);

// The shape's points as shown (composed) against the pipeline's control points: deleted
// points leave the shown list, inserted ones follow the point their edge starts from.
struct ShownPoint {
  int point = -1;      // the pipeline's control point, or -1 for an inserted one
  int insertion = -1;  // else its index in edits.inserted_points
  double t = 0.0;      // and its place on the pipeline's edge
};
std::vector<ShownPoint> shownPoints(const PipelineResult& result, const ShapeEdits& edits);
// The pipeline's control point of shown point `shown`, or -1 (none, or an inserted one).
int pipelinePointOf(const PipelineResult& result, const ShapeEdits& edits, int shown);
// The shown index of the pipeline's control point `point`, or -1 when it was deleted.
int shownPointOf(const PipelineResult& result, const ShapeEdits& edits, int point);

// The pipeline position of control point `point` on frame `frame` (frame numbering).
Vec2 pipelinePosition(const PipelineResult& result, int first_frame, int point, int frame);

// The edited shape: a pinned frame becomes a key for every control point (the
// unpinned ones at the pipeline's exact positions there), each pin overrides its
// point, added frames become keys, deleted keys go (unless pinned; one key is
// always left), deleted points leave every key (while at least 3 stay; a Bezier key's
// outline re-fitted around them), inserted points join every key on their edge. Pins whose
// vertex is not kept (a result older than the pin) wait.
// Pins and the pipeline's positions are image positions: on a shape with a transform
// track they become key points through the inverse of the transform on their frame.
// A Bezier shape's new keys take the pipeline shape's tangents on their frame, a pin
// with tangents overrides its anchor's, and each corner edit sets its anchor's flag.
// `masks` is the shape's own sequence (its lifetime).
AnimatedShape composeShape(const PipelineResult& result, const MaskSequence& masks, const ShapeEdits& edits);

// After the untangling re-ran: each pin moves to the nearest animated vertex of the
// new cycle to its anchor on its frame within `radius` px (anchor updated); a pin
// with none in reach, or whose nearest vertex another pin of that frame took first,
// becomes orphaned. Orphans get another chance at every remap. Never drops a pin.
std::vector<Pin> remapPins(const std::vector<Pin>& pins, const PipelineResult& result, int first_frame,
                           double radius);
// The same for corner edits, each found again near its anchor on the frame it was made.
std::vector<CornerEdit> remapCorners(const std::vector<CornerEdit>& corners, const PipelineResult& result,
                                     int first_frame, double radius);
// The same for point deletions and insertions.
std::vector<PointDeletion> remapDeletions(const std::vector<PointDeletion>& deletions, const PipelineResult& result,
                                          int first_frame, double radius);
std::vector<PointInsertion> remapInsertions(const std::vector<PointInsertion>& insertions,
                                            const PipelineResult& result, int first_frame, double radius);

// One anchor's tangents (offsets from it), as a handle drag edits them.
struct Tangents {
  Vec2 in, out;
};

// Smooth: both handles on the bisector of out's direction and in's reversed, opposite,
// each keeping its length (one of zero length takes the other's direction).
Tangents alignedTangents(Tangents tangents);

// The handle on `out_side` (else in) dragged to `tangent`. On a smooth anchor the other
// handle turns to stay opposite, keeping its length; on a corner it stays.
Tangents draggedTangents(Tangents before, bool out_side, Vec2 tangent, bool smooth);

// A rigid-plus-scale move of selected points on one frame: rotated by `degrees`
// (counter-clockwise on screen, y down) and scaled by `scale` about `pivot` (the
// selection's centroid when unset), then moved by `offset`, all in image px.
struct SelectionTransform {
  Vec2 offset;
  double degrees = 0.0;
  double scale = 1.0;
  std::optional<Vec2> pivot;
};
Vec2 transformedPoint(const SelectionTransform& transform, Vec2 pivot, Vec2 point);
// A tangent (an offset from its anchor): rotated and scaled, never moved.
Vec2 transformedOffset(const SelectionTransform& transform, Vec2 offset);

// A multi-frame (ripple) edit: what the artist does on the current frame applies to
// every key from `from` to `to` (frame numbers), and to the keys within `falloff`
// frames beyond either end in part, less the farther they are.
struct RippleRange {
  int from = 0, to = 0, falloff = 0;
  bool operator==(const RippleRange&) const = default;
};
// The share of the edit a key on `frame` takes: 1 in the range, 1 - d / (falloff + 1)
// at d frames beyond it, 0 past the falloff.
double rippleWeight(const RippleRange& range, int frame);

// Default remap radius: half the densest contour spacing (d_max / 2), at least 2 px.
double remapRadius(const PipelineParams& params);

}  // namespace tutrace::app

namespace tutrace::app {

// [F-1] per frame pair f -> f+1: key vertices of either frame whose temporal edges
// are not one-to-one (out-degree or in-degree other than 1). Marked on the timeline.
std::vector<int> nonOneToOneCounts(const TutraceComplex& complex);

// The pairs of `counts` (nonOneToOneCounts) that need the artist's attention. Splits and
// merges happen on nearly every pair of a moving matte, so a pair stands out only when
// its count is more than twice the shot's median and at least 2 above it.
std::vector<char> attentionPairs(const std::vector<int>& counts);

// The timeline's key readout on `frame`: "9 keys, key 3 of 9" on a key, "9 keys, after
// key 3" between keys, "9 keys, before key 1" ahead of the first.
std::string keyReadout(const AnimatedShape& shape, int frame);

}  // namespace tutrace::app
