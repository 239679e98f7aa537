// The editor: document, undo, worker and views, drawn into whatever GL context is
// current (a GLFW window or an OSMesa buffer). The host calls draw() between
// ImGui::NewFrame() and ImGui::Render(); nothing here knows about the window.
// One class over several files, by concern: editor.cpp (the frame), editor_edits.cpp
// (the document's edits and the worker's results), editor_documents.cpp (open, save,
// export, recovery); the menus, modals, status bar and shortcuts drive its public side.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "editor/document.h"
#include "editor/document_files.h"
#include "editor/edit_model.h"
#include "editor/file_browser.h"
#include "editor/frame_textures.h"
#include "editor/modals.h"
#include "editor/pipeline_worker.h"
#include "editor/views.h"
#include "render/viewport_renderer.h"

namespace tutrace::app {

struct EditorConfig {
  // Screenshot mode: no timing or path text, no recent-file or autosave I/O.
  bool screenshot_mode = false;
  // Where recent files and autosaves of unsaved projects go ("" = XDG defaults).
  std::string state_directory;
  double autosave_seconds = 30.0;
  // The UI's scale on a high-DPI screen (the window's content scale): fonts, style and
  // the layout's fixed sizes. The host applies it to the fonts and style before the editor exists.
  float ui_scale = 1.0f;
};

// The side panel's tabs, in order.
constexpr int kLayersTab = 0, kShapesTab = 1, kDiagnosticsTab = 2, kComplexTab = 3, kSideTabCount = 4;

// A quit or an open waiting on the artist's answer about unsaved edits.
struct PendingLeave {
  enum class Kind { None, Quit, Open };
  Kind kind = Kind::None;
  std::string path;         // Open: a project (.tutrace) or a sequence
  bool after_save = false;  // Save was answered on a never-saved project: the save dialog is open
};
enum class UnsavedAnswer { Save, Discard, Cancel };

struct Notice {
  std::string text;
  bool error = false;
};

class Editor {
 public:
  explicit Editor(EditorConfig config = {});
  ~Editor();

  // After the GL context and the imgui renderer backend exist.
  bool initGraphics(std::string* error);

  void draw();  // one UI frame
  // True while the UI changes without input (playing, computing, dragging).
  bool animating() const;

  // --- documents ------------------------------------------------------------------
  void openSequence(const std::string& input);
  bool openProject(const std::string& path);
  bool saveProject(const std::string& path);
  // Saves under the project's path, or asks where when the document was never saved.
  void saveProjectOrAsk();
  void askWhereToSaveProject();
  bool exportShape(const std::string& path, int exporter);
  void setPlate(const std::string& input);
  bool plateLoading() const { return textures_.plateLoading(); }
  void waitForPlate() const { textures_.waitForPlate(); }
  void onDrop(const std::vector<std::string>& paths);
  // The GLFW drop callback's arguments as they come (main.cpp forwards them here).
  void onDrop(int count, const char** paths);
  void quit();  // autosave, then quitRequested() turns true
  // What the menus, shortcuts, drops and the window's close button call: with unsaved
  // edits they wait for answerUnsaved (the Save / Discard / Cancel modal), else they
  // quit or open at once. `path` is a project when it ends in .tutrace, else a sequence.
  void requestQuit();
  void requestOpen(const std::string& path);
  const PendingLeave& pendingLeave() const { return leave_; }
  // Save: saves (asking where when never saved), then goes on; Discard: goes on without
  // saving; Cancel: stays.
  void answerUnsaved(UnsavedAnswer answer);
  bool quitRequested() const { return quit_requested_; }
  const std::string& projectPath() const { return files_.projectPath(); }
  bool dirty() const { return files_.dirty(); }  // edits since the last save
  const std::vector<std::string>& recentFiles() const { return files_.recent(); }
  // Where the autosave of this document goes (beside the project, or under the state directory).
  std::string autosavePath() const { return files_.autosavePath(doc_.project.input); }
  // The autosave offered for recovery (the modal is open while this is set).
  const std::optional<std::string>& recoveryOffered() const { return files_.recoveryOffered(); }
  void recoverAutosave();  // its edits become one undo entry
  void discardAutosave();
  // Screen centres of the recovery modal's buttons in the last frame (for tests), or (-1, -1).
  ImVec2 recoverButton() const { return modals_.recover_button; }
  ImVec2 discardButton() const { return modals_.discard_button; }

  // --- the document and its edits ---------------------------------------------------
  const Document& document() const { return doc_; }
  Document& liveDocument() { return doc_; }  // live edits (drags, sliders) before commit
  // Records the live document as one undo entry and asks the worker for a re-run.
  void commit();
  // The same for a change the pipeline does not see (a shape's name, visibility, lock).
  void commitWithoutRun();
  // Asks for a re-run of the live document without an undo entry (live sliders).
  void requestRun();
  void undo();
  void redo();
  const UndoStack& undoStack() const { return undo_; }
  // Marks the live document changed (the shown shape is recomposed).
  void touch() { ++live_version_; }
  // Whether the selected shape's points can be edited on this frame: false while an
  // upstream re-run is pending (vertex ids are about to change), when it is locked, and
  // outside its lifetime.
  bool canEdit() const;

  // --- the shapes of the set --------------------------------------------------------
  // The shape the single-shape views and the edits work on (an index of the set).
  int selectedShape() const { return selected_shape_; }
  void selectShape(int shape);
  // The selected shape's part of the snapshot; null before the first result.
  const SnapshotShape* selectedPart() const;
  // Project::shapes' index of the edits of shape `shape` of the set.
  int editsIndex(int shape) const;
  const ShapeEdits& selectedEdits() const;
  ShapeEdits& selectedEdits();  // of the live document
  // Each one undo entry, without a re-run.
  void setShapeHidden(int shape, bool hidden);
  void setShapeLocked(int shape, bool locked);
  void renameShape(int shape, std::string name);  // "" (or the pipeline's name): the pipeline's
  // F2: the Shapes panel brought forward, the selected shape's name being typed.
  void startRenaming();

  // Pins: add or move the pin of control point `point` on the current frame.
  void pinPoint(int point, Vec2 position);
  // The same with the anchor's tangents there (image-space offsets), on a Bezier shape.
  void pinPoint(int point, Vec2 position, Vec2 in, Vec2 out);
  // Anchor `point` of a Bezier shape made a corner or smooth for the whole shot (live,
  // no undo entry; the tangents stay as they are).
  void setCorner(int point, bool corner);
  // The selected anchors made corners, or smooth with their handles aligned on this
  // frame (keyed and pinned as a drag would); one undo entry.
  void convertSelection(bool corner);
  void addKeyframeHere();
  void deleteKeyframeHere();
  void deletePin(std::size_t index);
  void reattachOrphan(std::size_t index);
  // Deletes the pins of the selected points on the current frame.
  void unpinSelectionHere();

  // Pins moved on the current frame, live (a drag commits on release); in ripple mode
  // the keys of the range move by the same change, weighted (rippleWeight).
  void movePoints(const std::vector<PointMove>& moves);
  // Ripple mode on (a range) or off (nullopt): a view setting, not an edit.
  void setRipple(std::optional<RippleRange> range) { ripple_ = range; }
  const std::optional<RippleRange>& ripple() const { return ripple_; }
  // Anchor `point`'s in or out handle dragged by `delta` (image px) on the current
  // frame, the other turning with it on a smooth anchor; one undo entry.
  std::string dragHandle(int point, bool out_side, Vec2 delta);
  // The selection moved, rotated and scaled on the current frame: one undo entry.
  void transformSelection(const SelectionTransform& transform);
  // Key edits by frame number; each one undo entry. "" when done, else why not.
  std::string deleteKeyframe(int frame);
  // The key on `from` moved to `to` with its points (image positions) as they were;
  // refused onto another key or outside the shape's lifetime.
  std::string moveKeyframe(int from, int to);

  // The selected points removed from every key of the shape (at least 3 stay); one undo entry.
  std::string deleteSelectedPoints();
  // A point inserted on the edge from point `edge` to the next, at `t` in (0, 1) of it,
  // on every key, so the shape does not move (selected after); one undo entry.
  std::string addPoint(int edge, double t);
  // Key edits re-key only the spans around them (the other keys are held): this drops
  // the held keys of the selected shape, so its whole shot is keyed again with its
  // edits; one undo entry. "" when done, else why not.
  std::string rekeyAll();

  // Keys of the timeline (editor_key_edits.cpp), each one undo entry. "" when done, else why not.
  // The keys on `frames` moved by `delta` frames together; refused when one would land on
  // a key that stays or outside the shape's lifetime. The key selection follows them.
  std::string moveKeyframes(const std::set<int>& frames, int delta);
  std::string deleteKeyframes(const std::set<int>& frames);  // at least one key stays
  // The shape on the current frame kept, and pasted as a key on the current frame.
  std::string copyShapeHere();
  std::string pasteShapeHere();
  bool canPaste() const { return clipboard_.has_value(); }
  // Selected keys by frame; those without a key are ignored.
  const std::set<int>& keySelection() const { return key_selection_; }
  void selectKeys(std::set<int> frames) { key_selection_ = std::move(frames); }
  // Commits between these make one undo entry (and one re-run), made at the outermost end.
  void beginEditGroup() { ++group_depth_; }
  void endEditGroup();

  const std::set<int>& selection() const { return selection_; }
  void select(std::set<int> points) { selection_ = std::move(points); }
  void selectAllPoints();
  void clearSelection() { selection_.clear(); }
  const KeyVertexPick& pickedKeyVertex() const { return picked_; }
  void pickKeyVertex(int frame, int key) { picked_ = {frame, key}; }

  // --- results ----------------------------------------------------------------------
  const PipelineSnapshot* snapshot() const { return snapshot_.get(); }
  // The artist's figures of snapshot()'s shape; null while they are being measured.
  const SnapshotFigures* figures() const {
    return snapshot_ && figures_ && figures_->generation == snapshot_->generation ? figures_.get() : nullptr;
  }
  bool stale() const { return snapshot_ && snapshot_->generation < doc_.generation; }
  // The set on screen: the snapshot's shapes with the live document's edits.
  const ShapeSet& editedSet();
  // Its selected shape (an empty one before the first result).
  const AnimatedShape& shape();
  PipelineWorker& worker() { return *worker_; }
  const std::optional<std::string>& lastError() const { return last_error_; }
  void notify(std::string text, bool error = false);
  void notifyRefusal(const std::string& why) { if (!why.empty()) notify(why, true); }
  const Notice* latestNotice() const { return notices_.empty() ? nullptr : &notices_.back(); }

  // --- playback and views -------------------------------------------------------------
  int frame() const { return frame_; }
  void setFrame(int frame);
  int firstFrame() const;  // the plate's range
  int lastFrame() const;
  int shapeFirstFrame() const;  // the selected shape's first frame (its results' frame 0)
  bool playing() const { return playing_; }
  void setPlaying(bool playing) { playing_ = playing; }

  LayerToggles& layers() { return layers_; }
  CompositeSettings& composite() { return composite_; }
  ViewportView& viewport() { return viewport_; }
  TimelineView& timeline() { return timeline_; }
  void fitView() { viewport_.fit_pending = true; }
  int sideTab() const { return side_tab_; }
  void setSideTab(int tab) { side_tab_ = tab; }  // one of the k...Tab
  const ShapesPanel& shapesPanel() const { return shapes_panel_; }
  FileBrowser& browser() { return browser_; }
  void showControls() { modals_.show_controls = true; }
  void showShortcuts() { modals_.show_shortcuts = true; }
  const Modals& modals() const { return modals_; }
  ComplexDebugger& debugger() { return debugger_; }
  bool sidePanelShown() const { return side_panel_shown_; }
  void toggleSidePanel() { side_panel_shown_ = !side_panel_shown_; }
  float uiScale() const { return config_.ui_scale; }
  // The window's content scale changed (it moved to another screen): style, fonts and
  // the fixed sizes at `scale` (kept within 1 to 4) from the next frame. Between frames.
  void setUiScale(float scale);
  // Opens the export dialog on `exporter` with the sequence's name proposed.
  void askWhereToExport(int exporter);
  // The file name the save and export dialogs propose: the sequence folder's name
  // with `extension` (e.g. ".tutrace"), "shot" + extension before a sequence is open.
  std::string defaultFileName(const std::string& extension) const;
  const EditorConfig& config() const { return config_; }
  ViewportRenderer& renderer() { return renderer_; }

 private:
  // The EditSink the views get: each edit goes to the editor, then shown_ is refreshed
  // so the rest of the view's draw sees it.
  class ViewEdits final : public EditSink {
   public:
    explicit ViewEdits(Editor& editor) : editor_(editor) {}
    void seekFrame(int frame) override;
    void setPlaying(bool playing) override;
    void select(std::set<int> points) override;
    void inspectKeyVertex(int frame, int key) override;
    void setLayers(const LayerToggles& layers) override;
    void setComposite(const CompositeSettings& composite) override;
    void movePoints(const std::vector<PointMove>& moves) override;
    void setCorners(const std::vector<int>& points, bool corner) override;
    void convertSelection(bool corner) override;
    PipelineParams& liveParameters() override;
    void parametersChanged(bool rerun_now) override;
    void commit() override;
    void addKeyframeHere() override;
    void deleteKeyframeHere() override;
    void addPoint(int edge, double t) override;
    void deletePin(std::size_t index) override;
    void reattachOrphan(std::size_t index) override;
    void selectShape(int shape) override;
    void setShapeHidden(int shape, bool hidden) override;
    void setShapeLocked(int shape, bool locked) override;
    void renameShape(int shape, const std::string& name) override;
    void selectKeys(std::set<int> frames) override;
    void moveKeyframes(const std::set<int>& frames, int delta) override;
    void deleteKeyframes(const std::set<int>& frames) override;
    void copyShapeHere() override;
    void pasteShapeHere() override;
    void rekeyWholeShot() override;
    void setRipple(const RippleRange* range) override;

   private:
    void showOutcome(const std::string& refusal);  // the refusal as a notice, then the refreshed view
    Editor& editor_;
  };

  // The frame (editor.cpp).
  void advancePlayback(double seconds);
  void refreshShown();
  void drawViewer(ImVec2 position, ImVec2 size);
  void drawInspector(ImVec2 position, ImVec2 size);
  void drawTimeline(ImVec2 position, ImVec2 size);
  // Edits and results (editor_edits.cpp).
  Pin* pinHere(int point);  // the pin of `point` on the current frame, made when missing; null when none can be
  InsertedPin* insertedPinHere(int point);  // the same for an inserted point; null for any other
  // Before an edit that keys a frame: the pipeline's keys held in the selected shape's
  // edits unless some already are, so the pipeline re-keys only around the edit.
  void holdKeys();
  void rippleMoves(const std::vector<PointMove>& moves);  // movePoints in ripple mode
  bool editable() const;     // a result is there and the selected shape is not locked
  bool keyableHere() const;  // and the current frame is in its lifetime
  ShapeEdits* shapeEdits(int shape);  // of shape `shape` of the set in the live document; null when none
  void restore(const Document& state);  // an undo stack state becomes the live document
  void adoptSnapshot(std::shared_ptr<const PipelineSnapshot> snapshot);
  void adoptFigures(std::shared_ptr<const SnapshotFigures> figures);
  void pollWorker();
  // Documents (editor_documents.cpp).
  void startDocument(Project project, const std::string& project_path);
  Project projectToSave() const;  // the document with the frame on screen
  void autosave();
  void leave();  // carries out leave_ and clears it

  EditorConfig config_;
  Document doc_;
  UndoStack undo_;
  std::uint64_t next_generation_ = 1;
  std::unique_ptr<PipelineWorker> worker_;
  std::shared_ptr<const PipelineSnapshot> snapshot_;
  std::shared_ptr<const SnapshotFigures> figures_;  // of snapshot_ when their generations match
  std::optional<std::string> last_error_;
  DocumentFiles files_;

  // The composed set, rebuilt when the document or the snapshot changes.
  ShapeSet edited_;
  std::uint64_t live_version_ = 1;      // bumped by every live edit and snapshot
  std::uint64_t composed_version_ = 0;  // live_version_ shape_ was built for

  int frame_ = 0;
  bool playing_ = false;
  double play_accumulator_ = 0.0;
  int selected_shape_ = 0;
  std::set<int> selection_;  // selected control points of the selected shape
  std::optional<RippleRange> ripple_;
  KeyVertexPick picked_;     // shown in the complex debugger
  std::set<int> key_selection_;         // frames of selected keys of the selected shape
  std::optional<CurveFrame> clipboard_;  // a shape copied from a frame
  int group_depth_ = 0;
  bool group_changed_ = false;  // a commit happened inside the group

  LayerToggles layers_;
  CompositeSettings composite_;
  ViewportView viewport_;
  TimelineView timeline_;
  ParameterPanel parameters_;
  LayersPanel layers_panel_;
  ShapesPanel shapes_panel_;
  DiagnosticsPanel diagnostics_;
  ComplexDebugger debugger_;
  FileBrowser browser_;
  Modals modals_;
  ViewSnapshot shown_;
  ViewEdits view_edits_{*this};
  ViewportRenderer renderer_;
  FrameTextures textures_;
  bool graphics_ready_ = false;

  std::vector<Notice> notices_;
  bool quit_requested_ = false;
  PendingLeave leave_;
  int side_tab_ = 0;
  bool side_panel_shown_ = true;
  float parameters_height_ = 0.0f;  // the parameter panel's content, measured in the last frame
};

}  // namespace tutrace::app
