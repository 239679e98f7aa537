// The editor: document, undo, worker and views, drawn into whatever GL context is
// current (a GLFW window or an OSMesa buffer). The host calls draw() between
// ImGui::NewFrame() and ImGui::Render(); nothing here knows about the window.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/document.h"
#include "editor/pipeline_worker.h"
#include "editor/plate_image.h"
#include "editor/views.h"
#include "render/viewport_renderer.h"

namespace tutrace::app {

struct EditorConfig {
  // Screenshot mode: no timing or path text, no recent-file or autosave I/O.
  bool screenshot_mode = false;
  // Where recent files and autosaves of unsaved projects go ("" = XDG defaults).
  std::string state_directory;
  double autosave_seconds = 30.0;
};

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

  void openSequence(const std::string& input);
  bool openProject(const std::string& path);
  bool saveProject(const std::string& path);
  bool exportShape(const std::string& path, int exporter);
  void setPlate(const std::string& input);
  // Plate frames decode off the UI thread; the last one stays shown meanwhile.
  bool plateLoading() const { return plate_decoder_.busy(); }
  void waitForPlate() const { plate_decoder_.waitIdle(); }
  void onDrop(const std::vector<std::string>& paths);
  // The GLFW drop callback's arguments as they come (main.cpp forwards them here).
  void onDrop(int count, const char** paths);

  void draw();  // one UI frame
  void quit();  // autosave, then quitRequested() turns true
  bool quitRequested() const { return quit_requested_; }
  // True while the UI changes without input (playing, computing, dragging).
  bool animating() const;

  // --- state the views read and edit --------------------------------------------
  const Document& document() const { return doc_; }
  Document& liveDocument() { return doc_; }  // live edits (drags, sliders) before commit
  // Records the live document as one undo entry and asks the worker for a re-run.
  void commit();
  // Asks for a re-run of the live document without an undo entry (live sliders).
  void requestRun();
  void undo();
  void redo();
  const UndoStack& undoStack() const { return undo_; }

  const PipelineSnapshot* snapshot() const { return snapshot_.get(); }
  bool stale() const { return snapshot_ && snapshot_->generation < doc_.generation; }
  // The shape on screen: the snapshot's result with the live document's edits.
  const AnimatedShape& shape();
  PipelineWorker& worker() { return *worker_; }
  const std::optional<std::string>& lastError() const { return last_error_; }

  int frame() const { return frame_; }
  void setFrame(int frame);
  int firstFrame() const;
  int lastFrame() const;
  bool playing() const { return playing_; }
  void setPlaying(bool playing) { playing_ = playing; }

  LayerToggles& layers() { return layers_; }
  CompositeSettings& composite() { return composite_; }
  ViewportView& viewport() { return viewport_; }
  TimelineView& timeline() { return timeline_; }
  const EditorConfig& config() const { return config_; }
  ViewportRenderer& renderer() { return renderer_; }
  const std::string& projectPath() const { return project_path_; }
  const std::vector<std::string>& recentFiles() const { return recent_; }
  void notify(std::string text, bool error = false);
  // Marks the live document changed (the shown shape is recomposed).
  void touch() { ++live_version_; }
  // False while an upstream re-run is pending: vertex ids are about to change.
  bool canEdit() const;
  int sideTab() const { return side_tab_; }
  void setSideTab(int tab) { side_tab_ = tab; }
  FileBrowser& browser() { return browser_; }
  // Where the autosave of this document goes (beside the project, or under the state directory).
  std::string autosavePath() const;
  // The autosave offered for recovery (the modal is open while this is set).
  const std::optional<std::string>& recoveryOffered() const { return recovery_path_; }
  // Screen centres of the recovery modal's buttons in the last frame (for tests), or (-1, -1).
  ImVec2 recoverButton() const { return recover_button_; }
  ImVec2 discardButton() const { return discard_button_; }

  // Pins: add or move the pin of control point `point` on the current frame.
  void pinPoint(int point, Vec2 position);
  void addKeyframeHere();
  void deleteKeyframeHere();
  void deletePin(std::size_t index);
  void reattachOrphan(std::size_t index);

  // Keyboard shortcuts are handled only when no text field is active.
  void handleShortcuts();

 private:
  void adoptSnapshot(std::shared_ptr<const PipelineSnapshot> snapshot);
  void pollWorker();
  void uploadFrame();
  void drawMenuBar();
  void drawStatusBar(float y, float height);
  void drawModals();
  void drawProgressOverlay();
  void autosave(bool force);
  void offerRecovery();
  void addRecent(const std::string& path);
  void loadRecent();
  void startDocument(Project project, const std::string& project_path);

  EditorConfig config_;
  Document doc_;
  UndoStack undo_;
  std::uint64_t next_generation_ = 1;
  std::unique_ptr<PipelineWorker> worker_;
  std::shared_ptr<const PipelineSnapshot> snapshot_;
  std::optional<std::string> last_error_;

  // The composed shape, rebuilt when the document or the snapshot changes.
  AnimatedShape shape_;
  std::uint64_t live_version_ = 1;      // bumped by every live edit and snapshot
  std::uint64_t composed_version_ = 0;  // live_version_ shape_ was built for

  int frame_ = 0;
  bool playing_ = false;
  double play_accumulator_ = 0.0;
  int uploaded_frame_ = -1;
  std::uint64_t uploaded_version_ = 0;
  std::vector<std::uint8_t> layer_pixels_;  // the layer texture's pixels, reused
  const void* layer_pixels_masks_ = nullptr;  // the sequence they were built for

  // Plate (optional backdrop) frames: paths by frame.
  std::vector<std::string> plate_paths_;
  long long plate_first_number_ = 0;
  int plate_uploaded_frame_ = -1;
  PlateDecoder plate_decoder_;
  int plate_requested_frame_ = -1;  // sent to the decoder, not uploaded yet

  LayerToggles layers_;
  CompositeSettings composite_;
  ViewportView viewport_;
  TimelineView timeline_;
  ParameterPanel parameters_;
  LayersPanel layers_panel_;
  DiagnosticsPanel diagnostics_;
  ComplexDebugger debugger_;
  FileBrowser browser_;
  ViewportRenderer renderer_;
  bool graphics_ready_ = false;

  std::string project_path_;
  std::vector<std::string> recent_;
  std::vector<Notice> notices_;
  double notice_time_ = 0.0;
  bool dirty_ = false;             // edits since the last save
  double since_autosave_ = 0.0;
  std::optional<std::string> recovery_path_;  // an autosave to offer
  ImVec2 recover_button_{-1, -1}, discard_button_{-1, -1};
  bool quit_requested_ = false;
  bool show_about_ = false;
  int side_tab_ = 0;
};

}  // namespace tutrace::app
