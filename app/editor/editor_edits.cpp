// The editor's document edits: commits and undo, the worker's results adopted, the
// composed set, the frame, the shapes' state, and the pin, keyframe and selection
// edits (on the selected shape).
#include "editor/editor.h"

#include <algorithm>

#include "editor/edit_model.h"
#include "editor/exporters.h"

namespace tutrace::app {

void Editor::requestRun() {
  if (doc_.project.input.empty()) return;
  doc_.generation = next_generation_++;
  PipelineRequest request;
  request.generation = doc_.generation;
  request.input = doc_.project.input;
  request.sequence = doc_.project.sequence;
  request.document = doc_;
  worker_->request(std::move(request));
  touch();
}

void Editor::commit() {
  if (group_depth_ > 0) {  // the group's end commits once; the shape is recomposed meanwhile
    group_changed_ = true;
    touch();
    return;
  }
  requestRun();
  undo_.push(doc_);
  files_.markDirty();
}

void Editor::commitWithoutRun() {
  touch();
  undo_.push(doc_);
  files_.markDirty();
}

void Editor::undo() {
  if (undo_.canUndo()) restore(undo_.undo());
}

void Editor::redo() {
  if (undo_.canRedo()) restore(undo_.redo());
}

void Editor::restore(const Document& state) {
  doc_ = state;
  requestRun();
  undo_.amend(doc_);
  files_.markDirty();
}

bool Editor::canEdit() const {
  const SnapshotShape* part = selectedPart();
  if (!part || !part->result.spatial || !(snapshot_->pin_space == idSpaceOf(doc_.project.params))) return false;
  return editable() && frame_ >= part->masks->first_frame && frame_ <= part->masks->lastFrame();
}

bool Editor::editable() const { return selectedPart() && !selectedEdits().locked; }

void Editor::adoptSnapshot(std::shared_ptr<const PipelineSnapshot> snapshot) {
  if (snapshot_ && snapshot->generation <= snapshot_->generation) return;  // stale
  const bool first = !snapshot_ || snapshot_->masks != snapshot->masks;
  snapshot_ = std::move(snapshot);
  const bool no_edits = std::all_of(doc_.project.shapes.begin(), doc_.project.shapes.end(),
                                    [](const ShapeEdits& e) {
                                      return e.pins.empty() && e.corners.empty() && e.deleted_points.empty() &&
                                             e.inserted_points.empty();
                                    });
  if (snapshot_->generation == doc_.generation && (snapshot_->pins_remapped || no_edits)) {
    // The worker remapped the pins into the new vertex ids: the document follows,
    // in place of its undo entry (undo restores the old parameters and ids).
    if (snapshot_->pins_remapped)
      for (const SnapshotShape& shape : snapshot_->shapes) {
        doc_.project.edits(shape.edits).pins = shape.pins;
        doc_.project.edits(shape.edits).corners = shape.corners;
        doc_.project.edits(shape.edits).deleted_points = shape.deleted_points;
        doc_.project.edits(shape.edits).inserted_points = shape.inserted_points;
      }
    doc_.pin_space = snapshot_->pin_space;
    undo_.amend(doc_);
  }
  selected_shape_ = std::clamp(selected_shape_, 0, std::max(0, static_cast<int>(snapshot_->shapes.size()) - 1));
  if (first) {
    if (snapshot_->shapes.size() > 1) side_tab_ = kShapesTab;  // a shot of several shapes opens on their list
    textures_.invalidateLayers();  // other masks: the raw and cleaned channels are rebuilt
    frame_ = std::clamp(frame_, snapshot_->masks->first_frame, snapshot_->masks->lastFrame());
    viewport_.fit_pending = true;
  }
  last_error_.reset();
  touch();
}

void Editor::adoptFigures(std::shared_ptr<const SnapshotFigures> figures) {
  // Figures of any other snapshot than the one shown are never shown.
  if (!snapshot_ || figures->generation != snapshot_->generation) return;
  figures_ = std::move(figures);
}

void Editor::pollWorker() {
  // The snapshot first: the worker publishes a snapshot's figures after it.
  if (auto s = worker_->takeSnapshot()) adoptSnapshot(std::move(s));
  if (auto f = worker_->takeFigures()) adoptFigures(std::move(f));
  if (auto e = worker_->takeError()) {
    if (e->first == doc_.generation) {
      last_error_ = e->second;
      notify(e->second, true);
    }
  }
}

const ShapeSet& Editor::editedSet() {
  if (composed_version_ != live_version_) {
    ShapeSet next = snapshot_ ? editedShapeSet(*snapshot_, doc_.project) : ShapeSet{};
    // Into the shapes already there: a view drawing through a shape keeps it across an
    // edit it asks for in the middle of its draw.
    std::vector<AnimatedShape> shapes = std::move(edited_.shapes);
    shapes.resize(next.shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) shapes[i] = std::move(next.shapes[i]);
    next.shapes = std::move(shapes);
    edited_ = std::move(next);
    composed_version_ = live_version_;
  }
  return edited_;
}

const AnimatedShape& Editor::shape() {
  static const AnimatedShape kNone;
  const ShapeSet& set = editedSet();
  return selected_shape_ < static_cast<int>(set.shapes.size()) ? set.shapes[static_cast<std::size_t>(selected_shape_)]
                                                                 : kNone;
}

const SnapshotShape* Editor::selectedPart() const {
  if (!snapshot_ || selected_shape_ >= static_cast<int>(snapshot_->shapes.size())) return nullptr;
  return &snapshot_->shapes[static_cast<std::size_t>(selected_shape_)];
}

int Editor::editsIndex(int shape) const {
  if (!snapshot_ || shape < 0 || shape >= static_cast<int>(snapshot_->shapes.size())) return shape;
  return snapshot_->shapes[static_cast<std::size_t>(shape)].edits;
}

const ShapeEdits& Editor::selectedEdits() const { return doc_.project.edits(editsIndex(selected_shape_)); }
ShapeEdits& Editor::selectedEdits() { return doc_.project.edits(editsIndex(selected_shape_)); }

void Editor::selectShape(int shape) {
  const int count = snapshot_ ? static_cast<int>(snapshot_->shapes.size()) : 0;
  if (shape < 0 || shape >= count || shape == selected_shape_) return;
  selected_shape_ = shape;
  selection_.clear();  // point indices belong to the shape they were picked on
  key_selection_.clear();
  picked_ = {};
}

ShapeEdits* Editor::shapeEdits(int shape) {
  if (!snapshot_ || shape < 0 || shape >= static_cast<int>(snapshot_->shapes.size())) return nullptr;
  return &doc_.project.edits(editsIndex(shape));
}

void Editor::setShapeHidden(int shape, bool hidden) {
  ShapeEdits* edits = shapeEdits(shape);
  if (!edits || edits->hidden == hidden) return;
  edits->hidden = hidden;
  commitWithoutRun();
}

void Editor::setShapeLocked(int shape, bool locked) {
  ShapeEdits* edits = shapeEdits(shape);
  if (!edits || edits->locked == locked) return;
  edits->locked = locked;
  commitWithoutRun();
}

void Editor::renameShape(int shape, std::string name) {
  ShapeEdits* edits = shapeEdits(shape);
  if (!edits) return;
  // The pipeline's name again: no name of the artist's.
  if (name == snapshot_->set.shapes[static_cast<std::size_t>(shape)].name) name.clear();
  if (edits->name == name) return;
  edits->name = std::move(name);
  commitWithoutRun();
}

void Editor::notify(std::string text, bool error) {
  notices_.push_back({std::move(text), error});
  if (notices_.size() > 4) notices_.erase(notices_.begin());
}

int Editor::firstFrame() const { return snapshot_ ? snapshot_->masks->first_frame : 0; }
int Editor::shapeFirstFrame() const { return selectedPart() ? selectedPart()->masks->first_frame : firstFrame(); }
int Editor::lastFrame() const { return snapshot_ ? snapshot_->masks->lastFrame() : 0; }

void Editor::setFrame(int frame) {
  frame_ = std::clamp(frame, firstFrame(), lastFrame());
  doc_.project.current_frame = frame_;
}

// --- pins and keyframes --------------------------------------------------------------

Pin* Editor::pinHere(int point) {
  if (!canEdit()) return nullptr;
  const PipelineResult& result = selectedPart()->result;
  point = pipelinePointOf(result, selectedEdits(), point);
  const int vertex = animatedVertexOf(result, point);
  if (vertex < 0) return nullptr;
  auto& pins = selectedEdits().pins;
  auto it = std::find_if(pins.begin(), pins.end(),
                         [&](const Pin& p) { return !p.orphaned && p.vertex == vertex && p.frame == frame_; });
  if (it != pins.end()) return &*it;
  holdKeys();
  Pin pin;
  pin.vertex = vertex;
  pin.frame = frame_;
  pin.anchor = pipelinePosition(result, shapeFirstFrame(), point, frame_);
  pins.push_back(pin);
  return &pins.back();
}

InsertedPin* Editor::insertedPinHere(int point) {
  if (!canEdit()) return nullptr;
  ShapeEdits& edits = selectedEdits();
  if (edits.inserted_points.empty()) return nullptr;
  const std::vector<ShownPoint> shown = shownPoints(selectedPart()->result, edits);
  if (point < 0 || point >= static_cast<int>(shown.size()) || shown[static_cast<std::size_t>(point)].insertion < 0)
    return nullptr;
  auto& pins = edits.inserted_points[static_cast<std::size_t>(shown[static_cast<std::size_t>(point)].insertion)].pins;
  auto it = std::find_if(pins.begin(), pins.end(), [&](const InsertedPin& p) { return p.frame == frame_; });
  if (it != pins.end()) return &*it;
  holdKeys();
  pins.push_back({frame_, {}, false, {}, {}});
  return &pins.back();
}

void Editor::pinPoint(int point, Vec2 position) {
  if (InsertedPin* inserted = insertedPinHere(point)) {
    inserted->position = position;
    touch();
    return;
  }
  Pin* pin = pinHere(point);
  if (!pin) return;
  pin->position = position;
  touch();
}

void Editor::pinPoint(int point, Vec2 position, Vec2 in, Vec2 out) {
  if (InsertedPin* inserted = insertedPinHere(point)) {
    *inserted = {frame_, position, true, in, out};
    touch();
    return;
  }
  Pin* pin = pinHere(point);
  if (!pin) return;
  pin->position = position;
  pin->tangents = true;
  pin->in = in;
  pin->out = out;
  touch();
}

void Editor::setCorner(int point, bool corner) {
  if (!canEdit() || !shape().isBezier()) return;
  const PipelineResult& result = selectedPart()->result;
  point = pipelinePointOf(result, selectedEdits(), point);
  const int vertex = animatedVertexOf(result, point);
  if (vertex < 0) return;
  auto& corners = selectedEdits().corners;
  auto it = std::find_if(corners.begin(), corners.end(),
                         [&](const CornerEdit& c) { return !c.orphaned && c.vertex == vertex; });
  if (it == corners.end()) {
    CornerEdit edit;
    edit.vertex = vertex;
    edit.frame = frame_;
    edit.anchor = pipelinePosition(result, shapeFirstFrame(), point, frame_);
    corners.push_back(edit);
    it = corners.end() - 1;
  }
  it->corner = corner;
  touch();
}

void Editor::convertSelection(bool corner) {
  if (!canEdit() || !shape().isBezier() || selection_.empty()) return;
  const CurveFrame curve = shape().evaluateCurve(frame_);
  const int n = static_cast<int>(curve.points.size());
  bool converted = false;
  for (int point : selection_) {
    if (point >= n) continue;
    setCorner(point, corner);
    converted = true;
    if (corner) continue;  // a corner keeps its tangents as they are
    const Tangents aligned = alignedTangents({curve.in[point], curve.out[point]});
    pinPoint(point, curve.points[point], aligned.in, aligned.out);
  }
  if (converted) commit();
}

bool Editor::keyableHere() const {
  const SnapshotShape* part = selectedPart();
  return editable() && frame_ >= part->masks->first_frame && frame_ <= part->masks->lastFrame();
}

void Editor::holdKeys() {
  ShapeEdits& edits = selectedEdits();
  if (!edits.held_keyframes.empty() || !selectedPart()) return;
  for (const Keyframe& key : selectedPart()->result.shape.keyframes) edits.held_keyframes.push_back(key.frame);
}

std::string Editor::rekeyAll() {
  if (!editable()) return "the selected shape cannot be edited";
  ShapeEdits& edits = selectedEdits();
  if (edits.held_keyframes.empty()) return "";
  edits.held_keyframes.clear();
  commit();
  return "";
}

void Editor::addKeyframeHere() {
  if (!keyableHere()) return;
  holdKeys();
  ShapeEdits& edits = selectedEdits();
  std::erase(edits.deleted_keyframes, frame_);
  if (std::find(edits.added_keyframes.begin(), edits.added_keyframes.end(), frame_) == edits.added_keyframes.end())
    edits.added_keyframes.push_back(frame_);
  commit();
}

void Editor::deleteKeyframeHere() {
  if (!keyableHere()) return;
  ShapeEdits& edits = selectedEdits();
  std::erase(edits.added_keyframes, frame_);
  std::erase_if(edits.pins, [&](const Pin& p) { return p.frame == frame_; });
  for (PointInsertion& insertion : edits.inserted_points)
    std::erase_if(insertion.pins, [&](const InsertedPin& p) { return p.frame == frame_; });
  if (std::find(edits.deleted_keyframes.begin(), edits.deleted_keyframes.end(), frame_) == edits.deleted_keyframes.end())
    edits.deleted_keyframes.push_back(frame_);
  commit();
}

void Editor::deletePin(std::size_t index) {
  if (!editable()) return;
  auto& pins = selectedEdits().pins;
  if (index >= pins.size()) return;
  pins.erase(pins.begin() + static_cast<std::ptrdiff_t>(index));
  commit();
}

void Editor::reattachOrphan(std::size_t index) {
  if (!editable() || index >= selectedEdits().pins.size()) return;
  auto& pins = selectedEdits().pins;
  // The artist's decision: take the nearest animated vertex whatever the distance.
  std::vector<Pin> one = {pins[index]};
  one = remapPins(one, selectedPart()->result, shapeFirstFrame(), 1e9);
  if (one.front().orphaned) return;
  pins[index] = one.front();
  commit();
}

void Editor::unpinSelectionHere() {
  if (!canEdit() || selection_.empty()) return;
  auto& pins = selectedEdits().pins;
  const std::size_t before = pins.size();
  std::erase_if(pins, [&](const Pin& p) {
    if (p.frame != frame_ || p.orphaned) return false;
    const PipelineResult& result = selectedPart()->result;
    const int point = shownPointOf(result, selectedEdits(), controlPointOf(result, p.vertex));
    return point >= 0 && selection_.count(point);
  });
  if (pins.size() != before) commit();
}

void Editor::selectAllPoints() {
  selection_.clear();  // indices from a shape with more points go too
  for (int i = 0; i < shape().vertexCount(); ++i) selection_.insert(i);
}

}  // namespace tutrace::app
