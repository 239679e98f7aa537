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
  auto forceFrame = [&](int frame) {
    if (frame >= first_frame && frame < first_frame + frame_count) p.temporal.forced_keyframes.push_back(frame - first_frame);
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
  for (int f : edits.added_keyframes) forceFrame(f);
  // Canonical order so equal edit sets hit the pipeline cache.
  for (auto* list : {&p.spatial.forced, &p.temporal.forced_keyframes}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
}

void UndoStack::push(const Document& doc) {
  if (!states_.empty()) states_.resize(cursor_ + 1);
  states_.push_back(doc);
  if (states_.size() > kMaxStates) states_.erase(states_.begin());
  cursor_ = states_.size() - 1;
}

}  // namespace tutrace::app
