// The editor's document (what undo, save and the worker see) and its undo stack.
// The document is small (parameters plus edits), so undo keeps whole copies with a
// cursor: every edit and every parameter change is one entry, a drag or a slider
// drag is coalesced into one by committing on release.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tutrace/project_file.h"

namespace tutrace::app {

// The parameters of untangling and the stages before it (the parts of the matte
// included), under which animated-vertex ids are valid: pins made under other values
// must be remapped after untangling re-runs.
struct VertexIdSpace {
  ShapeSetParams shapes;
  ContourParams contour;
  MatchParams match;
  UntangleParams untangle;
  bool operator==(const VertexIdSpace&) const = default;
};
VertexIdSpace idSpaceOf(const PipelineParams& params);

// The parameters of one shape's pipeline: the vertices of its pins and corner edits
// forced into the spatial circuit, pinned and added frames forced into the temporal
// pruning. The shape's own `first_frame` converts frame numbers into the pipeline's
// 0-based frame indices; frames outside its `frame_count` are left out. With held keys,
// each pinned or added frame opens the span between the held keys around it (a local
// re-keying); the other held keys stay.
void forceEdits(const ShapeEdits& edits, int first_frame, int frame_count, PipelineParams& params);

struct Document {
  Project project;
  VertexIdSpace pin_space;        // the id space of every shape's pins and corner edits
  std::uint64_t generation = 0;   // bumped by every change the pipeline must see
};

class UndoStack {
 public:
  void reset(const Document& doc) { states_ = {doc}; cursor_ = 0; }
  // Records `doc` as the newest state; drops any redo branch.
  void push(const Document& doc);
  // Replaces the current state without a new entry (e.g. pins remapped by the worker).
  void amend(const Document& doc) { if (!states_.empty()) states_[cursor_] = doc; }
  bool canUndo() const { return cursor_ > 0; }
  bool canRedo() const { return cursor_ + 1 < states_.size(); }
  const Document& undo() { if (canUndo()) --cursor_; return states_[cursor_]; }
  const Document& redo() { if (canRedo()) ++cursor_; return states_[cursor_]; }
  const Document& current() const { return states_[cursor_]; }  // the last one recorded (or undone to)
  std::size_t size() const { return states_.size(); }
  std::size_t cursor() const { return cursor_; }

 private:
  static constexpr std::size_t kMaxStates = 500;  // bounds memory on long sessions
  std::vector<Document> states_;
  std::size_t cursor_ = 0;
};

}  // namespace tutrace::app
