// The editor's project file ("tutrace-project", version 2, JSON): the input sequence,
// the parameters and, per shape of the set, the artist's edits (pins, corner edits and
// keyframe edits), name, visibility and lock. Plain C++, no GL, so the reader can be
// fuzzed on its own. A pin's `vertex` is an animated-vertex id of its shape's
// untangled cycle; the pipeline is deterministic, so ids stay valid for the saved
// parameters. Paths are stored as written (the editor stores absolute paths).
// Version 1 files (one shape, its edits at the top level) read as edits of shape 0.
#pragma once

#include <string>
#include <vector>

#include "tutrace/geometry.h"
#include "tutrace/mask_sequence.h"
#include "tutrace/pipeline.h"

namespace tutrace {

// One edit: animated vertex `vertex` sits at `position` on `frame` (absolute pixels).
struct Pin {
  int vertex = 0;       // id in the untangled cycle (UntangleResult::cycle)
  int frame = 0;        // frame numbering of sequence_listing.h
  Vec2 position;        // where the artist put it
  Vec2 anchor;          // where the pipeline had it when pinned: remapping looks near here
  bool orphaned = false;  // an upstream re-run found no animated vertex near the anchor
  // Bezier shapes: the anchor's tangents on that frame as image-space offsets, when the
  // artist set or carried them (else the pipeline's tangents there apply).
  bool tangents = false;
  Vec2 in = {}, out = {};
  bool operator==(const Pin&) const = default;
};

// The artist's choice of smooth or corner for one anchor of a Bezier shape, for the
// whole shot. Found again after an upstream re-run as a pin is: near `anchor` on `frame`.
struct CornerEdit {
  int vertex = 0;         // id in the untangled cycle
  bool corner = false;    // free tangents; false = smooth (G1)
  int frame = 0;          // where it was made
  Vec2 anchor;            // where the pipeline had the vertex then
  bool orphaned = false;
  bool operator==(const CornerEdit&) const = default;
};

// A control point the artist removed from the shape, on every key. Found again after
// an upstream re-run as a pin is: near `anchor` on `frame`.
struct PointDeletion {
  int vertex = 0;  // id in the untangled cycle
  int frame = 0;   // where it was deleted
  Vec2 anchor;     // where the pipeline had the vertex then
  bool orphaned = false;
  bool operator==(const PointDeletion&) const = default;
};

// An inserted point moved on one frame (a pin of a point the pipeline does not have).
struct InsertedPin {
  int frame = 0;
  Vec2 position;
  bool tangents = false;  // Bezier shapes: the anchor's tangents set too (image-space offsets)
  Vec2 in = {}, out = {};
  bool operator==(const InsertedPin&) const = default;
};

// A point the artist inserted on an edge of the shape, on every key, where the edge
// ran (the shape does not move). The edge is the one from the point of `vertex` to the
// next point the pipeline keeps; inserted points on one edge go in the order of `t`.
// Found again after an upstream re-run as a pin is: near `anchor` on `frame`.
struct PointInsertion {
  int vertex = 0;    // the edge's first point: id in the untangled cycle
  double t = 0.5;    // where on that edge, in (0, 1)
  int frame = 0;     // where it was inserted
  Vec2 anchor;       // where the pipeline had the vertex then
  bool orphaned = false;
  std::vector<InsertedPin> pins;  // where the artist moved it, at most one a frame
  bool operator==(const PointInsertion&) const = default;
};

// One shape's edits and its state in the editor.
struct ShapeEdits {
  std::string name;    // the artist's name for the shape ("" = the pipeline's); exported
  bool hidden = false;  // not drawn in the editor (still exported)
  bool locked = false;  // refuses edits
  std::vector<Pin> pins;
  std::vector<CornerEdit> corners;     // at most one per vertex
  std::vector<PointDeletion> deleted_points;  // at most one per vertex
  std::vector<PointInsertion> inserted_points;
  std::vector<int> added_keyframes;    // frames made keys by hand
  std::vector<int> deleted_keyframes;  // frames whose key was removed by hand
  // The pipeline's keys (frames, ascending) when the artist first edited the keys: they
  // stay, and only the spans between the held keys around each edited frame are keyed
  // afresh. Empty: the whole shot is keyed (again).
  std::vector<int> held_keyframes;
  bool operator==(const ShapeEdits&) const = default;
  bool empty() const { return *this == ShapeEdits{}; }
};

struct Project {
  std::string input;   // mask sequence: folder or printf pattern
  std::string plate;   // optional backdrop image sequence ("" = none)
  SequenceParams sequence;
  PipelineParams params;  // the forced lists are derived from the pins, never stored
  // [shape] by the part of the shape-set pipeline that makes it (ShapeSource::part,
  // the set's order when every part makes its shape); shorter when the last have none.
  std::vector<ShapeEdits> shapes;
  int current_frame = 0;

  // Shape `shape`'s edits; none for a shape past the list.
  const ShapeEdits& edits(int shape) const;
  // The same to change, the list grown to hold it.
  ShapeEdits& edits(int shape);
};

// Limits the reader enforces (a project is small; anything larger is corrupt).
constexpr int kProjectMaxPins = 1 << 20;
constexpr int kProjectMaxKeyframeEdits = 1 << 20;
constexpr int kProjectMaxShapes = 1 << 16;

std::string projectToJson(const Project& project);

// Throws Error(BadInput) naming `source_name` and the offending field for any
// syntax error, missing or mistyped field, or out-of-range value (the message says
// the accepted range). Never crashes. The `params` keys are those of parameterTable()
// (tutrace/parameters.h), each optional: a missing one keeps the paper preset's value.
Project projectFromJson(const std::string& text, const std::string& source_name = "<project>");

// Atomic write; throws Error(OutputFailed) naming the file.
void saveProject(const std::string& path, const Project& project);
// Throws Error(BadInput) when the file cannot be read or is not a valid project.
Project loadProject(const std::string& path);

}  // namespace tutrace
