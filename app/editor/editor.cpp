// The editor's frame: the loop the host calls once per UI frame, the window layout,
// and the snapshot and edit sink the views are drawn with.
#include "editor/editor.h"

#include <algorithm>
#include <utility>

#include "editor/menu_bar.h"
#include "editor/shortcuts.h"
#include "editor/status_bar.h"
#include "editor/theme.h"

namespace tutrace::app {

namespace {
constexpr float kSidePanelWidth = 340.0f;
constexpr float kStatusBarHeight = 24.0f;
constexpr float kFoldedPanelWidth = 22.0f;
constexpr float kRoomyPanelHeight = 560.0f;  // a side panel this tall shows its parameters open at first
constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoTitleBar;
}  // namespace

Editor::Editor(EditorConfig config)
    : config_(std::move(config)),
      worker_(std::make_unique<PipelineWorker>()),
      files_(config_.state_directory, config_.autosave_seconds, !config_.screenshot_mode) {
  worker_->setWakeCallback([] { /* the host polls; see main.cpp for the GLFW wake-up */ });
  undo_.reset(doc_);
}

Editor::~Editor() = default;

bool Editor::initGraphics(std::string* error) {
  graphics_ready_ = renderer_.init(error);
  return graphics_ready_;
}

bool Editor::animating() const {
  return playing_ || viewport_.dragging || viewport_.boxing || plateLoading() || worker_->status().busy;
}

void Editor::draw() {
  const ImGuiIO& io = ImGui::GetIO();
  pollWorker();
  advancePlayback(io.DeltaTime);
  handleShortcuts(*this);
  if (graphics_ready_ && snapshot_) textures_.upload(renderer_, *snapshot_->matte, frame_, editedSet(), live_version_);

  // Menu bar on top, status bar at the bottom, the timeline above it; the viewer and
  // the inspector share what is left.
  const float menu_height = ImGui::GetFrameHeight();
  drawMenuBar(*this);
  const ImVec2 display = io.DisplaySize;
  // Fixed sizes grow with the UI's scale; the side panel keeps at most 40 % of a small
  // window, and folds to a strip with the button that unfolds it.
  const float scale = config_.ui_scale;
  const float status_height = kStatusBarHeight * scale, timeline_height = timeline_.height * scale;
  const float side_width = side_panel_shown_ ? std::min(kSidePanelWidth * scale, std::max(0.4f * display.x, 240.0f))
                                             : kFoldedPanelWidth * scale;
  const float body_bottom = display.y - status_height - timeline_height;
  const float viewer_width = std::max(200.0f, display.x - side_width);
  refreshShown();  // after the shortcuts and the menu bar, which change the editor directly
  drawViewer(ImVec2(0, menu_height), ImVec2(viewer_width, body_bottom - menu_height));
  drawInspector(ImVec2(viewer_width, menu_height), ImVec2(display.x - viewer_width, body_bottom - menu_height));
  drawTimeline(ImVec2(0, body_bottom), ImVec2(display.x, timeline_height));
  drawStatusBar(*this, display.y - status_height, status_height);

  browser_.draw(*this);
  // Save was answered on a never-saved project and the save dialog closed without saving.
  if (leave_.after_save && !browser_.isOpen()) leave_ = {};
  modals_.draw(*this);
  if (files_.autosaveDue(io.DeltaTime)) autosave();
}

void Editor::setUiScale(float scale) {
  scale = std::clamp(scale, 1.0f, 4.0f);
  if (scale == config_.ui_scale) return;
  config_.ui_scale = scale;
  theme::rescale(scale);
  ViewportRenderer::uploadFontAtlas();
}

void Editor::advancePlayback(double seconds) {
  if (!playing_ || !snapshot_) {
    play_accumulator_ = 0.0;
    return;
  }
  play_accumulator_ += seconds;
  const double fps = shape().fps > 0 ? shape().fps : 24.0;
  while (play_accumulator_ >= 1.0 / fps) {
    play_accumulator_ -= 1.0 / fps;
    frame_ = frame_ >= lastFrame() ? firstFrame() : frame_ + 1;
  }
}

void Editor::drawViewer(ImVec2 position, ImVec2 size) {
  ImGui::SetNextWindowPos(position);
  ImGui::SetNextWindowSize(size);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  if (ImGui::Begin("Viewer", nullptr, kFixedWindow | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    viewport_.draw(shown_, view_edits_, renderer_);
    drawProgressOverlay(*worker_, viewport_.canvas_min, viewport_.canvas_max);
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void Editor::drawInspector(ImVec2 position, ImVec2 size) {
  ImGui::SetNextWindowPos(position);
  ImGui::SetNextWindowSize(size);
  if (!side_panel_shown_) {
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2, 6));
    if (ImGui::Begin("Inspector", nullptr, kFixedWindow | ImGuiWindowFlags_NoScrollbar)) {
      if (ImGui::SmallButton("<")) side_panel_shown_ = true;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show the side panel (%s)", shortcutKeys("side_panel").c_str());
    }
    ImGui::End();
    ImGui::PopStyleVar();
    return;
  }
  if (ImGui::Begin("Inspector", nullptr, kFixedWindow)) {
    if (ImGui::SmallButton(">")) side_panel_shown_ = false;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Hide the side panel (%s)", shortcutKeys("side_panel").c_str());
    ImGui::SameLine();
    // Folded at first on a short window, so the tabs' lists have the panel; open, the
    // parameters scroll in at most half of it.
    ImGui::SetNextItemOpen(size.y >= kRoomyPanelHeight * config_.ui_scale, ImGuiCond_Once);
    if (ImGui::CollapsingHeader("Parameters")) {
      const float room = ImGui::GetContentRegionAvail().y;
      const float wanted = parameters_height_ > 0.0f ? parameters_height_ + ImGui::GetStyle().WindowPadding.y : 0.5f * room;
      const float height = wanted + 0.45f * room > room ? std::min(wanted, 0.55f * room) : wanted;
      if (ImGui::BeginChild("parameters", ImVec2(0, height), false)) {
        parameters_.draw(shown_, view_edits_);
        parameters_height_ = ImGui::GetCursorPosY();
      }
      ImGui::EndChild();
    }
    ImGui::Spacing();
    if (ImGui::BeginTabBar("side_tabs")) {
      const char* names[kSideTabCount] = {"Layers", "Shapes", "Diagnostics", "Complex"};
      for (int i = 0; i < kSideTabCount; ++i) {
        // Programmatic selection (headless --layers) only on the frame it changes.
        const ImGuiTabItemFlags flags = side_tab_ >= 0 && side_tab_ == i ? ImGuiTabItemFlags_SetSelected : 0;
        if (ImGui::BeginTabItem(names[i], nullptr, flags)) {
          ImGui::BeginChild("tab", ImVec2(0, 0), false);  // the tab scrolls, the parameters stay
          if (i == kLayersTab) layers_panel_.draw(shown_, view_edits_);
          if (i == kShapesTab) shapes_panel_.draw(shown_, view_edits_);
          if (i == kDiagnosticsTab) diagnostics_.draw(shown_, view_edits_);
          if (i == kComplexTab) debugger_.draw(shown_, view_edits_);
          ImGui::EndChild();
          ImGui::EndTabItem();
        }
      }
      ImGui::EndTabBar();
      side_tab_ = -1;
    }
  }
  ImGui::End();
}

void Editor::drawTimeline(ImVec2 position, ImVec2 size) {
  ImGui::SetNextWindowPos(position);
  ImGui::SetNextWindowSize(size);
  if (ImGui::Begin("Timeline", nullptr, kFixedWindow | ImGuiWindowFlags_NoScrollbar)) timeline_.draw(shown_, view_edits_);
  ImGui::End();
}

// --- what the views see and ask for ------------------------------------------------

void Editor::refreshShown() {
  shown_.pipeline = snapshot_.get();
  shown_.figures = figures();
  shown_.document = &doc_;
  shown_.set = &editedSet();
  shown_.selected_shape = selected_shape_;
  shown_.part = selectedPart();
  shown_.edits = &std::as_const(*this).selectedEdits();  // reading: the list stays as it is
  shown_.shape = &shape();
  shown_.selection = &selection_;
  shown_.key_selection = &key_selection_;
  shown_.ripple = ripple_ ? &*ripple_ : nullptr;
  shown_.can_paste = clipboard_.has_value();
  shown_.plate_loaded = renderer_.hasPlate() || plateLoading();
  shown_.last_error = last_error_ ? &*last_error_ : nullptr;
  shown_.picked = picked_;
  shown_.layers = layers_;
  shown_.composite = composite_;
  shown_.frame = frame_;
  shown_.first_frame = firstFrame();
  shown_.last_frame = lastFrame();
  shown_.playing = playing_;
  shown_.stale = stale();
  shown_.can_edit = canEdit();
  shown_.computing = worker_->status().busy;
  shown_.screenshot_mode = config_.screenshot_mode;
  shown_.ui_scale = config_.ui_scale;
}

void Editor::ViewEdits::seekFrame(int frame) {
  editor_.setFrame(frame);
  editor_.refreshShown();
}

void Editor::ViewEdits::setPlaying(bool playing) {
  editor_.playing_ = playing;
  editor_.refreshShown();
}

void Editor::ViewEdits::select(std::set<int> points) {
  editor_.select(std::move(points));
  editor_.refreshShown();
}

void Editor::ViewEdits::inspectKeyVertex(int frame, int key) {
  editor_.picked_ = {frame, key};
  editor_.side_tab_ = kComplexTab;
  editor_.refreshShown();
}

void Editor::ViewEdits::setLayers(const LayerToggles& layers) {
  editor_.layers_ = layers;
  editor_.refreshShown();
}

void Editor::ViewEdits::setComposite(const CompositeSettings& composite) {
  editor_.composite_ = composite;
  editor_.refreshShown();
}

void Editor::ViewEdits::movePoints(const std::vector<PointMove>& moves) {
  editor_.movePoints(moves);
  editor_.refreshShown();  // once: each refresh recomposes the shape
}

void Editor::ViewEdits::setCorners(const std::vector<int>& points, bool corner) {
  for (int point : points) editor_.setCorner(point, corner);
  editor_.refreshShown();
}

void Editor::ViewEdits::convertSelection(bool corner) {
  editor_.convertSelection(corner);
  editor_.refreshShown();
}

PipelineParams& Editor::ViewEdits::liveParameters() { return editor_.doc_.project.params; }

void Editor::ViewEdits::parametersChanged(bool rerun_now) {
  editor_.touch();
  if (rerun_now) editor_.requestRun();
  editor_.refreshShown();
}

void Editor::ViewEdits::commit() {
  editor_.commit();
  editor_.refreshShown();
}

void Editor::ViewEdits::addKeyframeHere() {
  editor_.addKeyframeHere();
  editor_.refreshShown();
}

void Editor::ViewEdits::deleteKeyframeHere() {
  editor_.deleteKeyframeHere();
  editor_.refreshShown();
}

void Editor::ViewEdits::addPoint(int edge, double t) {
  showOutcome(editor_.addPoint(edge, t));
}

void Editor::ViewEdits::deletePin(std::size_t index) {
  editor_.deletePin(index);
  editor_.refreshShown();
}

void Editor::ViewEdits::reattachOrphan(std::size_t index) {
  editor_.reattachOrphan(index);
  editor_.refreshShown();
}

void Editor::ViewEdits::selectShape(int shape) {
  editor_.selectShape(shape);
  editor_.refreshShown();
}

void Editor::ViewEdits::setShapeHidden(int shape, bool hidden) {
  editor_.setShapeHidden(shape, hidden);
  editor_.refreshShown();
}

void Editor::ViewEdits::setShapeLocked(int shape, bool locked) {
  editor_.setShapeLocked(shape, locked);
  editor_.refreshShown();
}

void Editor::ViewEdits::renameShape(int shape, const std::string& name) {
  editor_.renameShape(shape, name);
  editor_.refreshShown();
}

void Editor::startRenaming() {
  if (!snapshot_ || selected_shape_ >= static_cast<int>(editedSet().shapes.size())) return;
  shapes_panel_.startRenaming(selected_shape_, shape().name);
  side_tab_ = kShapesTab;
}

}  // namespace tutrace::app
