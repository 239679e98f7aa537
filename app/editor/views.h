// The editor's views, imgui_demo style: each is a struct holding its own UI state
// plus a draw function that reads a ViewSnapshot (what it shows, read-only) and asks
// for changes through an EditSink. Views never see the editor, and never mutate
// pipeline results.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "imgui.h"
#include "render/viewport_renderer.h"
#include "tutrace/geometry.h"

namespace tutrace {
struct AnimatedShape;
struct CurveFrame;
struct PipelineParams;
struct ShapeEdits;
struct ShapeSet;
}  // namespace tutrace

namespace tutrace::app {

struct Document;
struct PipelineSnapshot;
struct RippleRange;
struct SnapshotFigures;
struct SnapshotShape;

// How the matte (the cleaned mask) is drawn: a tint over the image or its outline;
// Automatic outlines it over a plate, so the plate stays visible, and tints it without.
enum class MatteStyle { Automatic, Overlay, Outline };

struct LayerToggles {
  bool mask = true;
  MatteStyle matte = MatteStyle::Automatic;
  bool plate = true;
  bool contour = false;
  bool complex = false;
  bool trajectories = false;
  bool shape = true;
  bool onion = false;
  bool qc = false;
  bool all_handles = false;  // Bezier: every anchor's handles, not only the selection's
  bool point_numbers = false;  // each control point's index beside it (Diagnostics names points by index)
  bool transform_box = true;  // the box with handles around 2 or more selected points
  int trajectory_frames = 12;           // trajectories span this many frames either side
  int onion_before = 2, onion_after = 2;  // onion skins before and after the current frame
};

// A key vertex of the Tutrace complex picked for the complex debugger (frame index
// from 0, key vertex index), or frame -1 when none is.
struct KeyVertexPick {
  int frame = -1;
  int key = -1;
};

// What the views show, read-only. The editor fills it before the views draw and again
// after every edit a view asks for, so the rest of that view's draw sees the edit. The
// pointers are the editor's own objects, not copies; document, shape and selection are
// never null. The single-shape views (points, pins, keys, the complex, diagnostics)
// show the selected shape: its part of the run, its edits and its edited shape.
struct ViewSnapshot {
  const PipelineSnapshot* pipeline = nullptr;  // the last result; null before the first
  const SnapshotFigures* figures = nullptr;    // of `pipeline`; null while being measured
  const Document* document = nullptr;          // the live document, edits not committed yet included
  const ShapeSet* set = nullptr;               // every shape of the run with the document's edits
  int selected_shape = 0;                      // index in `set`
  const SnapshotShape* part = nullptr;         // the selected shape's part of `pipeline`; null with it
  const ShapeEdits* edits = nullptr;           // the selected shape's edits
  const AnimatedShape* shape = nullptr;        // the selected shape with its edits (empty before a result)
  const std::set<int>* selection = nullptr;    // selected control points
  const std::set<int>* key_selection = nullptr;  // frames of selected keys
  const RippleRange* ripple = nullptr;         // the multi-frame edit's range; null when edits are of one frame
  bool can_paste = false;                      // a shape was copied
  bool plate_loaded = false;                   // a plate sequence is listed
  const std::string* last_error = nullptr;     // the last run's failure; null when it succeeded
  KeyVertexPick picked;
  LayerToggles layers;
  CompositeSettings composite;
  int frame = 0, first_frame = 0, last_frame = 0;
  bool playing = false;
  bool stale = false;      // the result is older than the document: it is shown until the next one
  bool can_edit = false;   // false while an upstream re-run is pending: vertex ids are about to change
  bool computing = false;  // the worker is running a job
  bool screenshot_mode = false;  // no timings on screen
  float ui_scale = 1.0f;  // a high-DPI screen's content scale: fixed sizes grow with it
};

// A control point dragged to an image position on the current frame; on a Bezier
// shape with its tangents there (image-space offsets), which the pin keeps.
struct PointMove {
  int point = 0;
  Vec2 position;
  bool tangents = false;
  Vec2 in = {}, out = {};
};

// The edits a view may ask for. Drags and slider drags change the live document and
// end with commit(), so each is one undo entry.
class EditSink {
 public:
  virtual void seekFrame(int frame) = 0;  // clamped to the sequence
  virtual void setPlaying(bool playing) = 0;
  virtual void select(std::set<int> points) = 0;
  // Picks a key vertex and brings the complex debugger forward.
  virtual void inspectKeyVertex(int frame, int key) = 0;
  virtual void setLayers(const LayerToggles& layers) = 0;
  virtual void setComposite(const CompositeSettings& composite) = 0;
  // Pins each point at its position on the current frame (live, no undo entry).
  virtual void movePoints(const std::vector<PointMove>& moves) = 0;
  // Makes the Bezier anchors corners or smooth for the whole shot (live, no undo entry).
  virtual void setCorners(const std::vector<int>& points, bool corner) = 0;
  // Converts the selected anchors (one undo entry; see Editor::convertSelection).
  virtual void convertSelection(bool corner) = 0;
  // The live parameters, for sliders that write through a pointer; each change is
  // reported with parametersChanged (rerun_now: re-run while dragging, not on release).
  virtual PipelineParams& liveParameters() = 0;
  virtual void parametersChanged(bool rerun_now) = 0;
  // Records the live document as one undo entry and asks for a re-run.
  virtual void commit() = 0;
  virtual void addKeyframeHere() = 0;
  virtual void deleteKeyframeHere() = 0;
  // A point inserted on the edge from point `edge` to the next at `t` (Ctrl+click on it).
  virtual void addPoint(int edge, double t) = 0;
 // and its pins
  virtual void deletePin(std::size_t index) = 0;
  virtual void reattachOrphan(std::size_t index) = 0;  // to the nearest animated vertex, whatever the distance
  // Shapes of the set (indices of ViewSnapshot::set): the one the views work on, and
  // each one undo entry without a re-run, its visibility, lock and name.
  virtual void selectShape(int shape) = 0;
  virtual void setShapeHidden(int shape, bool hidden) = 0;
  virtual void setShapeLocked(int shape, bool locked) = 0;
  virtual void renameShape(int shape, const std::string& name) = 0;  // "": the pipeline's name
  // Keys of the selected shape by frame (see Editor::moveKeyframes and the next ones);
  // each one undo entry, a refusal a notice.
  virtual void selectKeys(std::set<int> frames) = 0;
  virtual void moveKeyframes(const std::set<int>& frames, int delta) = 0;
  virtual void deleteKeyframes(const std::set<int>& frames) = 0;
  virtual void copyShapeHere() = 0;
  virtual void pasteShapeHere() = 0;
  // Keys the whole shot again with the edits (key edits otherwise re-key only around themselves).
  virtual void rekeyWholeShot() = 0;
  // The range drags and transforms apply to (null: one frame); a view setting, no undo entry.
  virtual void setRipple(const RippleRange* range) = 0;

 protected:
  ~EditSink() = default;
};

// A click on `item` with the keyboard's modifiers, as every view selects: Ctrl toggles
// it, Shift adds it, a plain click on an unselected item picks it alone (on a selected
// one it keeps the selection, which a drag then moves).
inline std::set<int> clickedSelection(std::set<int> selection, int item) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl) {
    if (!selection.erase(item)) selection.insert(item);
  } else if (io.KeyShift) {
    selection.insert(item);
  } else if (!selection.count(item)) {
    selection = {item};
  }
  return selection;
}

// The centre of the last item drawn (screen px): the geometry views keep for tests.
inline ImVec2 itemCentre() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return {(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f};
}

// Image <-> screen mapping of the viewport: screen = origin + pan + image * zoom.
struct ViewTransform {
  ImVec2 origin{0, 0};
  ImVec2 pan{0, 0};
  float zoom = 1.0f;
  ImVec2 toScreen(Vec2 p) const {
    return {origin.x + pan.x + static_cast<float>(p.x) * zoom, origin.y + pan.y + static_cast<float>(p.y) * zoom};
  }
  Vec2 toImage(ImVec2 s) const { return {(s.x - origin.x - pan.x) / zoom, (s.y - origin.y - pan.y) / zoom}; }
};

// A Bezier anchor's handle: anchor `point` (-1 = none) and which of its two.
struct HandlePick {
  int point = -1;
  bool out = false;  // the out handle (anchor + out), else the in handle
};

struct EdgePick {
  int edge = -1;  // the edge from point `edge` to the next
  double t = 0.0;  // where on it, in (0, 1)
};

// A part of the selection's transform box: inside it (a drag moves the selection), a
// corner or an edge's middle (scales), the rotation handle, the pivot.
enum class BoxPart { None, Move, Corner, EdgeX, EdgeY, Rotate, Pivot };

// The transform box's state: the pivot the artist placed, the drag, and where the
// handles were drawn (screen px, for tests).
struct TransformBoxState {
  // The placed pivot (image px) holds while the selection is `pivot_for` of shape `pivot_shape`.
  bool pivot_placed = false;
  Vec2 pivot;
  std::set<int> pivot_for;
  int pivot_shape = -1;
  // A drag: the part grabbed, the press and the mouse now (image px), the pivot, the
  // box's corners (image px) and the shape's points and tangents at the press.
  BoxPart dragged = BoxPart::None;
  bool moved = false;
  Vec2 press, now, drag_pivot;
  Vec2 start_corners[4];
  Polygon start_points, start_in, start_out;
  // The last draw, or shown false when there was no box.
  bool shown = false;
  ImVec2 corner_at[4];  // top-left, top-right, bottom-right, bottom-left
  ImVec2 edge_at[4];    // top, right, bottom, left
  ImVec2 rotate_at, pivot_at;
};

struct ViewportView {
  ViewTransform view;
  bool fit_pending = true;     // fit the image on the next frame (open, F key, resize)
  ImVec2 last_size{0, 0};
  int hovered_point = -1;
  HandlePick hovered_handle;
  // Drag of selected points: the pins before the drag and the grab offset.
  bool dragging = false;
  bool drag_moved = false;
  Vec2 drag_start_image;
  std::vector<Vec2> drag_start_positions;  // per selected point, in selection order
  std::vector<Vec2> drag_start_in, drag_start_out;  // Bezier: their tangents, carried along
  // Drag of one handle: the anchor and its tangents before it, and the grab offset.
  bool handle_dragging = false;
  HandlePick dragged_handle;
  bool handle_broken = false;  // Alt was held: the anchor became a corner, its handles free
  Vec2 handle_grab;            // handle minus mouse at the press, image px
  Vec2 handle_anchor, handle_start_in, handle_start_out;
  // Box selection.
  bool boxing = false;
  bool space_panned = false;  // Space was used to pan: its release does not toggle play
  ImVec2 box_start{0, 0};
  ImVec2 canvas_min{0, 0}, canvas_max{0, 0};
  TransformBoxState box;

  // `image` composites the frame's layers under the overlays.
  void draw(const ViewSnapshot& shown, EditSink& edits, ViewportRenderer& image);
  void fit(ImVec2 canvas_size, int width, int height);

  // The animated shape and its handles (viewport_shape.cpp): the handle nearest the
  // mouse and nearer than any anchor; a press on it starts a drag; the drag each frame;
  // the anchors' context menu; the overlay.
  HandlePick pickHandle(const ViewSnapshot& shown, ImVec2 mouse, float anchor_d2) const;
  void startHandleDrag(const ViewSnapshot& shown, HandlePick handle, ImVec2 mouse);
  void dragHandle(const ViewSnapshot& shown, EditSink& edits);
  void anchorMenu(const ViewSnapshot& shown, EditSink& edits, bool hovered);
  // The selected shape with its points and handles, in its colour.
  void drawShape(ImDrawList* dl, const ViewSnapshot& shown, const std::vector<char>& pinned, bool on_key) const;
  // The complex debugger's overlay (viewport_debug.cpp): the key cycles of frames f - 1
  // to f + 1 with their temporal edges, the picked key vertex, and the split, retired and
  // repaired vertices of frame f marked; the key vertex of frame f nearest `mouse` within
  // the pick radius (-1 when none), with its squared distance; the point numbers and the
  // marks where the shape on screen crosses itself.
  void drawComplex(ImDrawList* dl, const ViewSnapshot& shown, int f) const;
  int pickKeyVertex(const ViewSnapshot& shown, int f, ImVec2 mouse, float* d2) const;
  void drawPointMarks(ImDrawList* dl, const ViewSnapshot& shown, const Polygon& points) const;
  // The edited shape on the frames around this one (viewport_motion.cpp): onion skins,
  // and the trajectories of the selected points (of every point when none is).
  void drawOnionSkin(ImDrawList* dl, const ViewSnapshot& shown) const;
  void drawTrajectories(ImDrawList* dl, const ViewSnapshot& shown) const;
  // Every other shape drawn on this frame: its outline alone, in its colour (a hole dashed).
  void drawOtherShapes(ImDrawList* dl, const ViewSnapshot& shown) const;
  // The shape drawn on this frame whose outline is nearest the mouse within the pick
  // radius, the selected one first on a tie; -1 when none is.
  int pickShape(const ViewSnapshot& shown, ImVec2 mouse) const;
  // The selected shape's edge nearest the mouse within the pick radius (Ctrl+click adds a point there).
  EdgePick pickEdge(const ViewSnapshot& shown, ImVec2 mouse) const;
  // The transform box (viewport_transform_box.cpp), around 2 or more selected points of
  // `curve` while they can be edited: the part under the mouse, a press on it, the drag
  // each frame (live moves, one commit on release), and the box drawn.
  bool boxAvailable(const ViewSnapshot& shown, const CurveFrame& curve) const;
  BoxPart pickBox(const ViewSnapshot& shown, const CurveFrame& curve, ImVec2 mouse) const;
  void startBoxDrag(const ViewSnapshot& shown, const CurveFrame& curve, BoxPart part, ImVec2 mouse);
  void dragBox(const ViewSnapshot& shown, EditSink& edits);
  void drawBox(ImDrawList* dl, const ViewSnapshot& shown, const CurveFrame& curve, BoxPart hovered);
};

// Where the timeline's right-click menu put its items in the last draw (screen px,
// their centres), for tests; (0, 0) while the menu is closed.
struct TimelineMenuGeometry {
  ImVec2 set_key, delete_keys, copy, paste, select_all, ripple_keys, ripple_off;
};

// Where the ripple panel put its controls in the last draw (screen px, centres), for tests.
struct RipplePanelGeometry {
  ImVec2 button, enabled, from, to, falloff, selected_keys, whole_shot;
};

// The timeline (timeline_view.cpp, its key row timeline_keys.cpp, its ripple row and
// panel timeline_ripple.cpp): transport, ruler, the selected shape's keys (select,
// box-select, drag in time, context menu), the ripple range, pins, flags and the error
// curve, zoomed with the wheel and panned with a middle drag or its scrollbar.
struct TimelineView {
  float height = 168.0f;
  bool scrubbing = false;
  bool hovered = false;  // the mouse was over the timeline in the last draw (Delete deletes keys)
  // Geometry of the last draw (screen px), for tests: x of a frame, y of the key row.
  float track_x0 = 0, track_x1 = 0, keys_y = 0, ripple_y = 0;
  int track_first = 0, track_last = 0;  // the sequence's frames
  // The frames in view (fractional); both 0 before the first draw: the whole sequence.
  double view_first = 0, view_last = 0;
  // A press in the key row: on a key it drags the selected keys, elsewhere it draws a box.
  bool key_dragging = false, key_boxing = false;
  float press_x = 0;
  int drag_delta = 0;    // whole frames, the last one the keys can go to
  bool press_shift = false;  // Shift or Ctrl: the box adds to the selection
  int pressed_key = -1;      // the key the press was on, or -1
  bool scrollbar_dragging = false;
  int menu_frame = 0;    // where the context menu was opened
  TimelineMenuGeometry menu_at;
  // A press in the ripple row: a drag there spans the range (the falloff kept).
  bool range_dragging = false;
  int range_press_frame = 0;
  int ripple_falloff = 0;  // the falloff a new range takes while ripple is off
  RipplePanelGeometry ripple_at;
  float xOf(double frame) const;
  double frameAt(float x) const;
  void draw(const ViewSnapshot& shown, EditSink& edits);
  // The key row (timeline_keys.cpp): its markers and its mouse and keyboard handling,
  // `row_y` its top, `activated` whether the tracks were pressed this frame; true while
  // the key row has the mouse (no scrubbing then).
  bool keyRow(const ViewSnapshot& shown, EditSink& edits, ImDrawList* dl, float row_y, float row_h, bool activated);
  void contextMenu(const ViewSnapshot& shown, EditSink& edits);
  // The ripple row (timeline_ripple.cpp): the range's weight profile, drawn with its band
  // over the key row, and the drag that spans it; the transport's Ripple button and the
  // panel it opens, with the range's numbers.
  bool rippleRow(const ViewSnapshot& shown, EditSink& edits, ImDrawList* dl, float keys_top, float row_y, float row_h,
                 bool activated);
  void ripplePanel(const ViewSnapshot& shown, EditSink& edits);
  void rippleMenuItems(const ViewSnapshot& shown, EditSink& edits);  // in the context menu
  void zoomAndPan(int first, int last);  // after the tracks' item, before track_first/last are set
};

struct ParameterPanel {
  void draw(const ViewSnapshot& shown, EditSink& edits);
};

struct LayersPanel {
  void draw(const ViewSnapshot& shown, EditSink& edits);
};

// The shapes of the set (shapes_panel.cpp): a row each, holes under their fill, with
// visibility, lock, name (double-click or F2 to rename), role, lifetime, N and K.
struct ShapesPanel {
  int renaming = -1;      // the shape whose name is being typed, or -1
  bool focus_name = false;  // the name field takes the keyboard on its first frame
  char name[128] = {};
  // Geometry of the last draw (screen px), for tests: the centre of each shape's name
  // and of its visibility and lock boxes, by shape index.
  std::vector<ImVec2> name_at, show_at, lock_at;
  void startRenaming(int shape, const std::string& current);
  void draw(const ViewSnapshot& shown, EditSink& edits);
};

struct DiagnosticsPanel {
  void draw(const ViewSnapshot& shown, EditSink& edits);
};

// The complex debugger (complex_debugger.cpp): the picked key vertex's edges and
// animated vertices, a key vertex picked by number, the untangling's marks, and the
// frame pairs, by default only those with events.
struct ComplexDebugger {
  bool events_only = true;
  int typed_key = 0;
  // Rows of the frame-pair list in the last draw (tests).
  int pairs_listed = 0;
  void draw(const ViewSnapshot& shown, EditSink& edits);
};

}  // namespace tutrace::app
