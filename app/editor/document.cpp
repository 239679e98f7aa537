// A shape's edits as pipeline parameters, and the undo stack.
#include "editor/document.h"

#include <algorithm>

namespace tutrace::app {

VertexIdSpace idSpaceOf(const PipelineParams& params) {
  return {params.shapes, params.contour, params.match, params.untangle};
}

void forceEdits(const ShapeEdits& edits, int first_frame, int frame_count, PipelineParams& p) {
  p.spatial.forced.clear();
  p.temporal.forced_keyframes.clear();
  p.temporal.held_keyframes.clear();
  p.temporal.open_spans.clear();
  const auto inShot = [&](int frame) { return frame >= first_frame && frame < first_frame + frame_count; };
  for (int frame : edits.held_keyframes)
    if (inShot(frame)) p.temporal.held_keyframes.push_back(frame - first_frame);
  const std::vector<int>& held = p.temporal.held_keyframes;  // ascending indices
  auto forceFrame = [&](int frame) {
    if (!inShot(frame)) return;
    const int f = frame - first_frame;
    p.temporal.forced_keyframes.push_back(f);
    if (held.empty()) return;
    // From the held key before the frame to the one after it (the shot's ends past the first and last).
    const auto after = std::upper_bound(held.begin(), held.end(), f);
    const auto before = std::lower_bound(held.begin(), held.end(), f);
    const FrameSpan span{before == held.begin() ? 0 : *(before - 1), after == held.end() ? frame_count - 1 : *after};
    if (std::find(p.temporal.open_spans.begin(), p.temporal.open_spans.end(), span) == p.temporal.open_spans.end())
      p.temporal.open_spans.push_back(span);
  };
  for (const Pin& pin : edits.pins) {
    if (pin.orphaned) continue;
    p.spatial.forced.push_back(pin.vertex);
    forceFrame(pin.frame);
  }
  // An anchor the artist made smooth or corner stays in the shape like a pinned one.
  for (const CornerEdit& edit : edits.corners)
    if (!edit.orphaned) p.spatial.forced.push_back(edit.vertex);
  // A deleted point stays in the pipeline's shape, so its id holds: composing removes it.
  for (const PointDeletion& deletion : edits.deleted_points)
    if (!deletion.orphaned) p.spatial.forced.push_back(deletion.vertex);
  // An inserted point's edge is not forced: forcing its first point would re-run the
  // pipeline, which moves the shape the insertion must leave where it was.
  for (int f : edits.added_keyframes) forceFrame(f);
  for (const PointInsertion& insertion : edits.inserted_points)
    for (const InsertedPin& pin : insertion.pins) forceFrame(pin.frame);
  // Canonical order so equal edit sets hit the pipeline cache.
  for (auto* list : {&p.spatial.forced, &p.temporal.forced_keyframes}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  std::sort(p.temporal.open_spans.begin(), p.temporal.open_spans.end(),
            [](FrameSpan a, FrameSpan b) { return a.first < b.first || (a.first == b.first && a.last < b.last); });
}

void UndoStack::push(const Document& doc) {
  if (!states_.empty()) states_.resize(cursor_ + 1);
  states_.push_back(doc);
  if (states_.size() > kMaxStates) states_.erase(states_.begin());
  cursor_ = states_.size() - 1;
}

}  // namespace tutrace::app
