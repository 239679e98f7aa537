// The timeline's edits of several keys at once, each one undo entry: moving the
// selected keys in time, deleting them, and copying the shape of one frame onto
// another. They are made of the single-key edits (editor_shape_edits.cpp) inside an
// edit group, so undo and redo restore the document exactly.
#include <algorithm>
#include <vector>

#include "editor/editor.h"

namespace tutrace::app {

namespace {

// Closes an edit group however the edits inside it end.
class EditGroup {
 public:
  explicit EditGroup(Editor& editor) : editor_(editor) { editor_.beginEditGroup(); }
  ~EditGroup() { editor_.endEditGroup(); }
  EditGroup(const EditGroup&) = delete;
  EditGroup& operator=(const EditGroup&) = delete;

 private:
  Editor& editor_;
};

}  // namespace

void Editor::endEditGroup() {
  if (group_depth_ == 0 || --group_depth_ > 0 || !group_changed_) return;
  group_changed_ = false;
  commit();
}

std::string Editor::moveKeyframes(const std::set<int>& frames, int delta) {
  if (!canEdit()) return "the selected shape cannot be edited";
  if (frames.empty()) return "no key is selected";
  const AnimatedShape& edited = shape();
  const MaskSequence& lifetime = *selectedPart()->masks;
  for (int from : frames) {
    if (!edited.hasKeyAt(from)) return "no key on frame " + std::to_string(from);
    const int to = from + delta;
    if (to < lifetime.first_frame || to > lifetime.lastFrame())
      return "frame " + std::to_string(to) + " is outside the shape's frames";
    if (!frames.count(to) && edited.hasKeyAt(to)) return "frame " + std::to_string(to) + " already has a key";
  }
  if (delta == 0) return "";
  // The key nearest the direction of travel first: its target is free by then.
  std::vector<int> order(frames.begin(), frames.end());
  if (delta > 0) std::reverse(order.begin(), order.end());
  std::string why;
  {
    const Document before = doc_;
    EditGroup group(*this);
    for (int from : order)
      if (why = moveKeyframe(from, from + delta); !why.empty()) {
        doc_ = before;  // a partial move never stays
        group_changed_ = false;
        touch();
        break;
      }
  }
  if (!why.empty()) return why;
  std::set<int> moved;
  for (int from : frames) moved.insert(from + delta);
  key_selection_ = std::move(moved);
  return "";
}

std::string Editor::deleteKeyframes(const std::set<int>& frames) {
  if (!editable()) return "the selected shape cannot be edited";
  std::set<int> doomed;
  for (int f : frames)
    if (shape().hasKeyAt(f)) doomed.insert(f);
  if (doomed.empty()) return "no key is selected";
  if (static_cast<int>(doomed.size()) >= shape().keyframeCount()) return "the shape keeps at least one key";
  const int keep = frame_;
  {
    EditGroup group(*this);
    for (int f : doomed) deleteKeyframe(f);
    setFrame(keep);
  }
  for (int f : doomed) key_selection_.erase(f);
  return "";
}

std::string Editor::copyShapeHere() {
  const AnimatedShape& edited = shape();
  if (edited.vertexCount() == 0 || frame_ < edited.first_frame || frame_ > edited.last_frame)
    return "no shape on frame " + std::to_string(frame_);
  clipboard_ = edited.evaluateCurve(frame_);
  return "";
}

std::string Editor::pasteShapeHere() {
  if (!clipboard_) return "nothing was copied";
  if (!canEdit()) return "the selected shape cannot be edited on frame " + std::to_string(frame_);
  const CurveFrame curve = *clipboard_;
  if (static_cast<int>(curve.points.size()) != shape().vertexCount())
    return "the copied shape has " + std::to_string(curve.points.size()) + " points, this one " +
           std::to_string(shape().vertexCount());
  const bool bezier = shape().isBezier() && curve.in.size() == curve.points.size();
  ShapeEdits& edits = selectedEdits();
  std::erase_if(edits.pins, [&](const Pin& p) { return p.frame == frame_; });
  std::erase(edits.deleted_keyframes, frame_);
  for (int p = 0; p < static_cast<int>(curve.points.size()); ++p) {
    if (bezier) pinPoint(p, curve.points[p], curve.in[p], curve.out[p]);
    else pinPoint(p, curve.points[p]);
  }
  commit();
  return "";
}

// --- the same for the views: a refusal becomes a notice ------------------------------

void Editor::ViewEdits::showOutcome(const std::string& refusal) {
  editor_.notifyRefusal(refusal);
  editor_.refreshShown();
}

void Editor::ViewEdits::selectKeys(std::set<int> frames) {
  editor_.selectKeys(std::move(frames));
  editor_.refreshShown();
}

void Editor::ViewEdits::moveKeyframes(const std::set<int>& frames, int delta) {
  showOutcome(editor_.moveKeyframes(frames, delta));
}

void Editor::ViewEdits::deleteKeyframes(const std::set<int>& frames) { showOutcome(editor_.deleteKeyframes(frames)); }
void Editor::ViewEdits::copyShapeHere() { showOutcome(editor_.copyShapeHere()); }
void Editor::ViewEdits::pasteShapeHere() { showOutcome(editor_.pasteShapeHere()); }
void Editor::ViewEdits::rekeyWholeShot() { showOutcome(editor_.rekeyAll()); }

void Editor::ViewEdits::setRipple(const RippleRange* range) {
  editor_.setRipple(range ? std::optional<RippleRange>(*range) : std::nullopt);
  editor_.refreshShown();
}

}  // namespace tutrace::app
