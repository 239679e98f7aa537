// The editor's edits of the selected shape's geometry and keys as whole operations
// (one undo entry each): moving, rotating and scaling the selection, deleting and
// moving keys. The viewport, the timeline and action scripts all come through here.
#include <algorithm>

#include "editor/editor.h"
#include "editor/transform_box.h"

namespace tutrace::app {

void Editor::movePoints(const std::vector<PointMove>& moves) {
  if (ripple_ && canEdit()) {
    rippleMoves(moves);
    return;
  }
  for (const PointMove& move : moves) {
    if (move.tangents) pinPoint(move.point, move.position, move.in, move.out);
    else pinPoint(move.point, move.position);
  }
}

void Editor::rippleMoves(const std::vector<PointMove>& moves) {
  // The change is against the shape as last recorded: a live drag calls this again and
  // again, each time from the same start.
  const SnapshotShape& part = *selectedPart();
  const AnimatedShape base =
      composeShape(part.result, *part.masks, undo_.current().project.edits(editsIndex(selected_shape_)));
  const CurveFrame here = base.evaluateCurve(frame_);
  const int n = static_cast<int>(here.points.size());
  const bool bezier = base.isBezier() && static_cast<int>(here.in.size()) == n;
  const int current = frame_;
  std::vector<int> frames = {current};
  for (const Keyframe& key : base.keyframes)
    if (key.frame != current && rippleWeight(*ripple_, key.frame) > 0.0) frames.push_back(key.frame);
  for (int frame : frames) {
    const double w = frame == current ? 1.0 : rippleWeight(*ripple_, frame);
    const CurveFrame there = base.evaluateCurve(frame);
    frame_ = frame;
    for (const PointMove& move : moves) {
      const int p = move.point;
      if (p < 0 || p >= n || p >= static_cast<int>(there.points.size())) continue;
      const Vec2 position = there.points[p] + w * (move.position - here.points[p]);
      if (move.tangents && bezier && static_cast<int>(there.in.size()) == n)
        pinPoint(p, position, there.in[p] + w * (move.in - here.in[p]), there.out[p] + w * (move.out - here.out[p]));
      else
        pinPoint(p, position);
    }
  }
  frame_ = current;
}

std::string Editor::dragHandle(int point, bool out_side, Vec2 delta) {
  if (!canEdit()) return "the selected shape cannot be edited on frame " + std::to_string(frame_);
  const AnimatedShape& edited = shape();
  if (!edited.isBezier()) return "the shape has no handles (it is a polygon)";
  const CurveFrame curve = edited.evaluateCurve(frame_);
  if (point < 0 || point >= static_cast<int>(curve.points.size()) || curve.in.size() != curve.points.size())
    return "no anchor " + std::to_string(point);
  const bool smooth = !(point < static_cast<int>(edited.corner.size()) && edited.corner[point]);
  const Vec2 tangent = (out_side ? curve.out[point] : curve.in[point]) + delta;
  const Tangents t = draggedTangents({curve.in[point], curve.out[point]}, out_side, tangent, smooth);
  PointMove move{point, curve.points[point]};
  move.tangents = true;
  move.in = t.in;
  move.out = t.out;
  movePoints({move});
  commit();
  return "";
}

void Editor::transformSelection(const SelectionTransform& transform) {
  if (!canEdit() || selection_.empty()) return;
  const AnimatedShape& edited = shape();
  const CurveFrame curve = edited.evaluateCurve(frame_);
  const int n = static_cast<int>(curve.points.size());
  Vec2 pivot{};
  int count = 0;
  for (int p : selection_)
    if (p < n) pivot = pivot + curve.points[p], ++count;
  if (count == 0) return;
  pivot = transform.pivot ? *transform.pivot : (1.0 / count) * pivot;
  const bool bezier = edited.isBezier() && static_cast<int>(curve.in.size()) == n;
  movePoints(transformedMoves(curve.points, curve.in, curve.out, bezier, selection_, transform, pivot));
  commit();
}

std::string Editor::addPoint(int edge, double t) {
  if (!canEdit()) return "the selected shape cannot be edited on frame " + std::to_string(frame_);
  if (!(t > 0.0 && t < 1.0)) return "T is between 0 and 1 (both left out)";
  const PipelineResult& result = selectedPart()->result;
  ShapeEdits& edits = selectedEdits();
  const std::vector<ShownPoint> shown = shownPoints(result, edits);
  const int n = static_cast<int>(shown.size());
  if (n != shape().vertexCount()) return "the shape's points are not the pipeline's (a re-run is pending)";
  if (edge < 0 || edge >= n) return "no edge " + std::to_string(edge) + " (the shape has " + std::to_string(n) + ")";
  // The pipeline's edge the shown one is part of: from the pipeline point before it,
  // between the places of the points inserted there already (exact on a Bezier segment
  // too: de Casteljau's parts are the curve over a linear change of parameter).
  int start = edge;
  while (shown[static_cast<std::size_t>(start)].point < 0) --start;  // the first shown point is the pipeline's
  const double from = start == edge ? 0.0 : shown[static_cast<std::size_t>(edge)].t;
  const ShownPoint& next = shown[static_cast<std::size_t>((edge + 1) % n)];
  const double to = next.point < 0 ? next.t : 1.0;
  const int point = shown[static_cast<std::size_t>(start)].point;
  const int vertex = animatedVertexOf(result, point);
  if (vertex < 0) return "no edge " + std::to_string(edge);
  const double at = from + t * (to - from);
  if (!(at > from && at < to)) return "the edge is too short to split there";
  edits.inserted_points.push_back({vertex, at, frame_, pipelinePosition(result, shapeFirstFrame(), point, frame_), false, {}});
  selection_ = {edge + 1};
  commit();
  return "";
}

std::string Editor::deleteSelectedPoints() {
  if (!canEdit()) return "the selected shape cannot be edited on frame " + std::to_string(frame_);
  if (selection_.empty()) return "nothing is selected";
  const PipelineResult& result = selectedPart()->result;
  ShapeEdits& edits = selectedEdits();
  const int n = shape().vertexCount();
  const std::vector<ShownPoint> shown = shownPoints(result, edits);
  std::vector<PointDeletion> deletions;
  std::vector<int> insertions;  // inserted points deleted: their insertions go
  for (int s : selection_) {
    if (s < n && s < static_cast<int>(shown.size()) && shown[static_cast<std::size_t>(s)].insertion >= 0) {
      insertions.push_back(shown[static_cast<std::size_t>(s)].insertion);
      continue;
    }
    const int point = s < n ? pipelinePointOf(result, edits, s) : -1;
    const int vertex = animatedVertexOf(result, point);
    if (vertex < 0) continue;
    deletions.push_back({vertex, frame_, pipelinePosition(result, shapeFirstFrame(), point, frame_), false});
  }
  if (deletions.empty() && insertions.empty()) return "nothing is selected";
  if (n - static_cast<int>(deletions.size() + insertions.size()) < 3) return "a shape keeps at least 3 points";
  std::sort(insertions.rbegin(), insertions.rend());  // from the last, so earlier indices stay valid
  for (int i : insertions) edits.inserted_points.erase(edits.inserted_points.begin() + i);
  for (const PointDeletion& d : deletions) {
    // The point's own edits go with it (undo brings them back).
    std::erase_if(edits.pins, [&](const Pin& p) { return !p.orphaned && p.vertex == d.vertex; });
    std::erase_if(edits.corners, [&](const CornerEdit& c) { return !c.orphaned && c.vertex == d.vertex; });
    edits.deleted_points.push_back(d);
  }
  selection_.clear();
  commit();
  return "";
}

std::string Editor::deleteKeyframe(int frame) {
  if (!editable()) return "the selected shape cannot be edited";
  if (!shape().hasKeyAt(frame)) return "no key on frame " + std::to_string(frame);
  if (shape().keyframes.size() <= 1) return "the shape's only key cannot go";
  setFrame(frame);
  deleteKeyframeHere();
  return "";
}

std::string Editor::moveKeyframe(int from, int to) {
  if (!canEdit()) return "the selected shape cannot be edited";
  const SnapshotShape& part = *selectedPart();
  if (!shape().hasKeyAt(from)) return "no key on frame " + std::to_string(from);
  if (to < part.masks->first_frame || to > part.masks->lastFrame())
    return "frame " + std::to_string(to) + " is outside the shape's frames";
  if (to == from) return "";
  if (shape().hasKeyAt(to)) return "frame " + std::to_string(to) + " already has a key";
  // The key's points as they are on `from`, pinned on `to`: the key moves, not the pipeline's shape there.
  const CurveFrame curve = shape().evaluateCurve(from);
  const bool bezier = shape().isBezier() && curve.in.size() == curve.points.size();
  ShapeEdits& edits = selectedEdits();
  std::erase_if(edits.pins, [&](const Pin& p) { return p.frame == from || p.frame == to; });
  for (PointInsertion& insertion : edits.inserted_points)
    std::erase_if(insertion.pins, [&](const InsertedPin& p) { return p.frame == from || p.frame == to; });
  std::erase(edits.added_keyframes, from);
  std::erase(edits.deleted_keyframes, to);
  if (std::find(edits.deleted_keyframes.begin(), edits.deleted_keyframes.end(), from) == edits.deleted_keyframes.end())
    edits.deleted_keyframes.push_back(from);
  const int keep = frame_;
  frame_ = to;
  for (int p = 0; p < static_cast<int>(curve.points.size()); ++p) {
    if (bezier) pinPoint(p, curve.points[p], curve.in[p], curve.out[p]);
    else pinPoint(p, curve.points[p]);
  }
  frame_ = keep;
  commit();
  return "";
}

}  // namespace tutrace::app
