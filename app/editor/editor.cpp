// Editor state, commits and undo, menus, modals, layout, shortcuts, autosave.
#include "editor/editor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "editor/edit_model.h"
#include "editor/exporters.h"
#include "editor/keys.h"
#include "editor/theme.h"
#include "editor/plate_image.h"
#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "tutrace/raster.h"

namespace fs = std::filesystem;

namespace tutrace::app {

namespace {

constexpr float kSidePanelWidth = 340.0f;
constexpr float kStatusBarHeight = 24.0f;
constexpr int kMaxRecent = 10;

std::string stateDirectory(const EditorConfig& config) {
  if (!config.state_directory.empty()) return config.state_directory;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) return std::string(xdg) + "/tutrace";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.local/state/tutrace";
  return "/tmp/tutrace-state";
}

bool keyPressed(int key) { return ImGui::IsKeyPressed(key, true); }

// Writes mask bit (x, y) as 255 / 0 into byte `channel` of the RGBA pixel (x, y).
void expandBits(const BitMask& mask, std::uint8_t* rgba, int channel) {
  const int w = mask.width(), per_row = mask.wordsPerRow();
  const std::uint64_t* words = mask.words().data();
  for (int y = 0; y < mask.height(); ++y) {
    std::uint8_t* row = rgba + static_cast<std::size_t>(y) * w * 4 + channel;
    const std::uint64_t* bits = words + static_cast<std::size_t>(y) * per_row;
    for (int x0 = 0, k = 0; x0 < w; x0 += 64, ++k) {
      const std::uint64_t word = bits[k];
      const int n = std::min(64, w - x0);
      std::uint8_t* p = row + 4 * x0;
      if (word == 0) {
        for (int i = 0; i < n; ++i) p[4 * i] = 0;
      } else if (word == ~std::uint64_t{0}) {
        for (int i = 0; i < n; ++i) p[4 * i] = 255;
      } else {
        for (int i = 0; i < n; ++i) p[4 * i] = static_cast<std::uint8_t>(0u - ((word >> i) & 1u));
      }
    }
  }
}

ImVec2 itemCenter() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return ImVec2((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
}

}  // namespace

Editor::Editor(EditorConfig config) : config_(std::move(config)), worker_(std::make_unique<PipelineWorker>()) {
  worker_->setWakeCallback([] { /* the host polls; see main.cpp for the GLFW wake-up */ });
  if (!config_.screenshot_mode) loadRecent();
  undo_.reset(doc_);
}

Editor::~Editor() = default;

bool Editor::initGraphics(std::string* error) {
  graphics_ready_ = renderer_.init(error);
  return graphics_ready_;
}

// --- documents -----------------------------------------------------------------

void Editor::startDocument(Project project, const std::string& project_path) {
  worker_->cancel();
  doc_ = Document{};
  doc_.project = std::move(project);
  doc_.pin_space = idSpaceOf(doc_.project.params);
  doc_.generation = next_generation_++;
  undo_.reset(doc_);
  project_path_ = project_path;
  snapshot_.reset();
  last_error_.reset();
  frame_ = doc_.project.current_frame;
  viewport_.fit_pending = true;
  viewport_.selection.clear();
  viewport_.picked_frame = -1;
  uploaded_frame_ = -1;
  dirty_ = false;
  since_autosave_ = 0.0;
  touch();
  setPlate(doc_.project.plate);
  requestRun();
  offerRecovery();
}

void Editor::openSequence(const std::string& input) {
  Project project;
  std::error_code ec;
  const fs::path absolute = fs::absolute(input, ec);
  project.input = ec ? input : absolute.lexically_normal().string();
  if (!project.input.empty() && project.input.back() == '/' && project.input.size() > 1) project.input.pop_back();
  // Size-dependent product defaults; an unreadable first frame is reported by the load.
  try {
    const FrameSize size = probeFrameSize(project.input);
    project.params = productDefaults(size.width, size.height);
  } catch (const Error&) {
    project.params = productDefaults(0, 0);
  }
  startDocument(std::move(project), "");
  addRecent(doc_.project.input);
}

bool Editor::openProject(const std::string& path) {
  try {
    Project project = loadProject(path);
    startDocument(std::move(project), path);
    addRecent(path);
    return true;
  } catch (const Error& e) {
    notify(e.what(), true);
    return false;
  }
}

bool Editor::saveProject(const std::string& path) {
  try {
    Project p = doc_.project;
    p.current_frame = frame_;
    refuseOverwritingInputs(path, p);
    tutrace::saveProject(path, p);
    std::error_code ec;
    fs::remove(autosavePath(), ec);  // the unsaved (or previous project's) autosave
    project_path_ = path;
    fs::remove(autosavePath(), ec);
    dirty_ = false;
    addRecent(path);
    notify("Saved " + path);
    return true;
  } catch (const Error& e) {
    notify(e.what(), true);
    return false;
  }
}

bool Editor::exportShape(const std::string& path, int exporter) {
  const auto& list = exporters();
  if (!snapshot_ || exporter < 0 || exporter >= static_cast<int>(list.size())) {
    notify("Nothing to export yet: the pipeline has not produced a shape", true);
    return false;
  }
  try {
    refuseOverwritingInputs(path, doc_.project);
    list[exporter].write(path, shape());
    notify("Exported " + path);
    return true;
  } catch (const Error& e) {
    notify(e.what(), true);
    return false;
  }
}

void Editor::setPlate(const std::string& input) {
  plate_decoder_.clear();  // frames of the previous plate
  plate_requested_frame_ = -1;
  doc_.project.plate = input;
  plate_paths_.clear();
  plate_uploaded_frame_ = -1;
  renderer_.clearPlate();
  if (input.empty()) return;
  try {
    const SequenceListing listing = listSequence(input);
    plate_first_number_ = listing.source_first_frame;
    for (const SequenceFile& f : listing.files) {
      if (f.frame >= static_cast<int>(plate_paths_.size())) plate_paths_.resize(f.frame + 1);
      plate_paths_[f.frame] = f.path;
    }
  } catch (const Error& e) {
    notify(std::string("Plate: ") + e.what(), true);
  }
}

void Editor::onDrop(int count, const char** paths) {
  if (count <= 0 || !paths) return;
  onDrop(std::vector<std::string>(paths, paths + count));
}

void Editor::onDrop(const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  const fs::path p(paths.front());
  std::error_code ec;
  if (p.extension() == ".tutrace") {
    openProject(p.string());
  } else if (fs::is_directory(p, ec)) {
    openSequence(p.string());
  } else {
    openSequence(p.parent_path().string());  // a frame of a sequence: its folder
  }
}

// --- commits, undo, worker -----------------------------------------------------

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
  requestRun();
  undo_.push(doc_);
  dirty_ = true;
}

void Editor::undo() {
  if (!undo_.canUndo()) return;
  doc_ = undo_.undo();
  requestRun();
  undo_.amend(doc_);
  dirty_ = true;
}

void Editor::redo() {
  if (!undo_.canRedo()) return;
  doc_ = undo_.redo();
  requestRun();
  undo_.amend(doc_);
  dirty_ = true;
}

bool Editor::canEdit() const {
  return snapshot_ && snapshot_->result.spatial && snapshot_->pin_space == idSpaceOf(doc_.project.params);
}

void Editor::adoptSnapshot(std::shared_ptr<const PipelineSnapshot> snapshot) {
  if (snapshot_ && snapshot->generation <= snapshot_->generation) return;  // stale
  const bool first = !snapshot_ || snapshot_->masks != snapshot->masks;
  snapshot_ = std::move(snapshot);
  if (snapshot_->generation == doc_.generation && (snapshot_->pins_remapped || doc_.project.pins.empty())) {
    // The worker remapped the pins into the new vertex ids: the document follows,
    // in place of its undo entry (undo restores the old parameters and ids).
    doc_.project.pins = snapshot_->pins;
    doc_.pin_space = snapshot_->pin_space;
    undo_.amend(doc_);
  }
  if (first) {
    uploaded_frame_ = -1;  // other masks: the raw and cleaned channels are rebuilt
    frame_ = std::clamp(frame_, snapshot_->masks->first_frame, snapshot_->masks->lastFrame());
    viewport_.fit_pending = true;
  }
  last_error_.reset();
  touch();
}

void Editor::pollWorker() {
  if (auto s = worker_->takeSnapshot()) adoptSnapshot(std::move(s));
  if (auto e = worker_->takeError()) {
    if (e->first == doc_.generation) {
      last_error_ = e->second;
      notify(e->second, true);
    }
  }
}

const AnimatedShape& Editor::shape() {
  if (composed_version_ != live_version_) {
    shape_ = snapshot_ ? composeShape(snapshot_->result, *snapshot_->masks, doc_.project) : AnimatedShape{};
    composed_version_ = live_version_;
  }
  return shape_;
}

int Editor::firstFrame() const { return snapshot_ ? snapshot_->masks->first_frame : 0; }
int Editor::lastFrame() const { return snapshot_ ? snapshot_->masks->lastFrame() : 0; }

void Editor::setFrame(int frame) {
  frame_ = std::clamp(frame, firstFrame(), lastFrame());
  doc_.project.current_frame = frame_;
}

// --- edits ---------------------------------------------------------------------

void Editor::pinPoint(int point, Vec2 position) {
  if (!canEdit()) return;
  const auto& kept = snapshot_->result.spatial->kept;
  if (point < 0 || point >= static_cast<int>(kept.size())) return;
  const int vertex = kept[point];
  auto& pins = doc_.project.pins;
  auto it = std::find_if(pins.begin(), pins.end(),
                         [&](const Pin& p) { return !p.orphaned && p.vertex == vertex && p.frame == frame_; });
  if (it == pins.end()) {
    Pin pin;
    pin.vertex = vertex;
    pin.frame = frame_;
    pin.anchor = pipelinePosition(snapshot_->result, firstFrame(), point, frame_);
    pins.push_back(pin);
    it = pins.end() - 1;
  }
  it->position = position;
  touch();
}

void Editor::addKeyframeHere() {
  auto& added = doc_.project.added_keyframes;
  std::erase(doc_.project.deleted_keyframes, frame_);
  if (std::find(added.begin(), added.end(), frame_) == added.end()) added.push_back(frame_);
  commit();
}

void Editor::deleteKeyframeHere() {
  std::erase(doc_.project.added_keyframes, frame_);
  std::erase_if(doc_.project.pins, [&](const Pin& p) { return p.frame == frame_; });
  auto& deleted = doc_.project.deleted_keyframes;
  if (std::find(deleted.begin(), deleted.end(), frame_) == deleted.end()) deleted.push_back(frame_);
  commit();
}

void Editor::deletePin(std::size_t index) {
  if (index >= doc_.project.pins.size()) return;
  doc_.project.pins.erase(doc_.project.pins.begin() + static_cast<std::ptrdiff_t>(index));
  commit();
}

void Editor::reattachOrphan(std::size_t index) {
  if (!snapshot_ || index >= doc_.project.pins.size()) return;
  // The artist's decision: take the nearest animated vertex whatever the distance.
  std::vector<Pin> one = {doc_.project.pins[index]};
  one = remapPins(one, snapshot_->result, firstFrame(), 1e9);
  if (one.front().orphaned) return;
  doc_.project.pins[index] = one.front();
  commit();
}

void Editor::notify(std::string text, bool error) {
  notices_.push_back({std::move(text), error});
  if (notices_.size() > 4) notices_.erase(notices_.begin());
  notice_time_ = 0.0;
}

// --- per-frame -----------------------------------------------------------------

bool Editor::animating() const {
  return playing_ || viewport_.dragging || viewport_.boxing || plateLoading() || worker_->status().busy;
}

void Editor::uploadFrame() {
  if (!graphics_ready_ || !snapshot_) return;
  const MaskSequence& masks = *snapshot_->masks;
  if (uploaded_frame_ != frame_ || uploaded_version_ != live_version_) {
    // The layer texture is rebuilt in place (no per-frame allocation), 64 pixels per
    // mask word; the raw and cleaned channels only when the frame changed (an edit or
    // a new result changes the shape raster alone).
    const int w = masks.width, h = masks.height;
    const std::size_t bytes = static_cast<std::size_t>(w) * h * 4;
    const bool resized = layer_pixels_.size() != bytes || layer_pixels_masks_ != snapshot_->masks.get();
    if (resized) {
      layer_pixels_.assign(bytes, 255);
      layer_pixels_masks_ = snapshot_->masks.get();
    }
    const int index = frame_ - masks.first_frame;
    if (resized || uploaded_frame_ != frame_) {
      expandBits(masks.raw[index], layer_pixels_.data(), 0);
      expandBits(masks.cleaned[index], layer_pixels_.data(), 1);
    }
    expandBits(rasterizePolygon(shape().evaluate(frame_), w, h), layer_pixels_.data(), 2);
    renderer_.uploadLayers(w, h, layer_pixels_);
    uploaded_frame_ = frame_;
    uploaded_version_ = live_version_;
  }
  // Plate: the file with the same frame number, decoded on the decoder's thread (a
  // photo takes milliseconds); the previous plate stays until the new one is ready.
  if (std::optional<PlateImage> image = plate_decoder_.take()) {
    if (image->ok) renderer_.uploadPlate(image->width, image->height, image->rgba);
    plate_uploaded_frame_ = image->frame;
    plate_requested_frame_ = -1;
  }
  const long long number = masks.source_first_frame + frame_ - plate_first_number_;
  if (!plate_paths_.empty() && plate_uploaded_frame_ != frame_ && plate_requested_frame_ != frame_ && number >= 0 &&
      number < static_cast<long long>(plate_paths_.size()) && !plate_paths_[number].empty()) {
    plate_decoder_.request(plate_paths_[number], frame_);
    plate_requested_frame_ = frame_;
  }
}

void Editor::handleShortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
  const bool ctrl = io.KeyCtrl || io.KeySuper;
  if (ctrl && keyPressed(keys::letter('Z'))) { io.KeyShift ? redo() : undo(); return; }
  if (ctrl && keyPressed(keys::letter('Y'))) { redo(); return; }
  if (ctrl && ImGui::IsKeyPressed(keys::letter('Q'), false)) { quit(); return; }
  if (ctrl && ImGui::IsKeyPressed(keys::letter('S'), false)) {
    if (project_path_.empty()) browser_.open(FileBrowser::Mode::SaveProject, "", "shot.tutrace");
    else saveProject(project_path_);
    return;
  }
  if (ctrl && ImGui::IsKeyPressed(keys::letter('O'), false)) { browser_.open(FileBrowser::Mode::OpenSequence, ""); return; }
  if (ctrl && ImGui::IsKeyPressed(keys::letter('E'), false)) { browser_.open(FileBrowser::Mode::Export, ""); return; }
  if (ctrl && ImGui::IsKeyPressed(keys::letter('A'), false)) {
    viewport_.selection.clear();
    for (int i = 0; i < shape().vertexCount(); ++i) viewport_.selection.insert(i);
    return;
  }
  if (ctrl) return;
  // Space toggles play on release, unless it was held to pan the viewer.
  if (ImGui::IsKeyPressed(keys::kSpace, false)) viewport_.space_panned = false;
  if (ImGui::IsKeyReleased(keys::kSpace) && !viewport_.space_panned) playing_ = !playing_;
  if (keyPressed(keys::kLeft)) setFrame(frame_ - 1);
  if (keyPressed(keys::kRight)) setFrame(frame_ + 1);
  if (keyPressed(keys::kHome)) setFrame(firstFrame());
  if (keyPressed(keys::kEnd)) setFrame(lastFrame());
  if (keyPressed(keys::kUp) || keyPressed(keys::kDown)) {  // previous / next keyframe
    const bool next = ImGui::IsKeyDown(keys::kDown);
    const auto& keys_list = shape().keyframes;
    int target = frame_;
    for (const Keyframe& k : keys_list) {
      if (next && k.frame > frame_) { target = k.frame; break; }
      if (!next && k.frame < frame_) target = k.frame;
    }
    setFrame(target);
  }
  if (ImGui::IsKeyPressed(keys::letter('F'), false)) viewport_.fit_pending = true;
  if (ImGui::IsKeyPressed(keys::letter('K'), false)) io.KeyShift ? deleteKeyframeHere() : addKeyframeHere();
  if (ImGui::IsKeyPressed(keys::letter('Q'), false)) layers_.qc = !layers_.qc;
  if (ImGui::IsKeyPressed(keys::letter('C'), false)) layers_.complex = !layers_.complex;
  if (ImGui::IsKeyPressed(keys::letter('T'), false)) layers_.trajectories = !layers_.trajectories;
  if (ImGui::IsKeyPressed(keys::letter('O'), false)) layers_.onion = !layers_.onion;
  if (ImGui::IsKeyPressed(keys::letter('D'), false)) layers_.contour = !layers_.contour;
  if (ImGui::IsKeyPressed(keys::kEscape, false)) viewport_.selection.clear();
  if ((ImGui::IsKeyPressed(keys::kDelete, false) || ImGui::IsKeyPressed(keys::kBackspace, false)) && canEdit() &&
      !viewport_.selection.empty()) {
    const auto& kept = snapshot_->result.spatial->kept;
    const std::size_t before = doc_.project.pins.size();
    std::erase_if(doc_.project.pins, [&](const Pin& p) {
      if (p.frame != frame_ || p.orphaned) return false;
      const int point = controlPointOf(snapshot_->result, p.vertex);
      return point >= 0 && point < static_cast<int>(kept.size()) && viewport_.selection.count(point);
    });
    if (doc_.project.pins.size() != before) commit();
  }
}

void Editor::draw() {
  ImGuiIO& io = ImGui::GetIO();
  pollWorker();
  if (playing_ && snapshot_) {
    play_accumulator_ += io.DeltaTime;
    const double fps = shape().fps > 0 ? shape().fps : 24.0;
    while (play_accumulator_ >= 1.0 / fps) {
      play_accumulator_ -= 1.0 / fps;
      frame_ = frame_ >= lastFrame() ? firstFrame() : frame_ + 1;
    }
  } else {
    play_accumulator_ = 0.0;
  }
  handleShortcuts();
  uploadFrame();

  const float menu_height = ImGui::GetFrameHeight();
  drawMenuBar();
  const ImVec2 display = io.DisplaySize;
  const float timeline_height = timeline_.height;
  const float body_top = menu_height;
  const float body_bottom = display.y - kStatusBarHeight - timeline_height;
  const float viewport_width = std::max(200.0f, display.x - kSidePanelWidth);
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

  ImGui::SetNextWindowPos(ImVec2(0, body_top));
  ImGui::SetNextWindowSize(ImVec2(viewport_width, body_bottom - body_top));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  if (ImGui::Begin("Viewer", nullptr, fixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                                          ImGuiWindowFlags_NoTitleBar)) {
    viewport_.draw(*this);
    drawProgressOverlay();
  }
  ImGui::End();
  ImGui::PopStyleVar();

  ImGui::SetNextWindowPos(ImVec2(viewport_width, body_top));
  ImGui::SetNextWindowSize(ImVec2(display.x - viewport_width, body_bottom - body_top));
  if (ImGui::Begin("Inspector", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) {
    parameters_.draw(*this);
    ImGui::Spacing();
    if (ImGui::BeginTabBar("side_tabs")) {
      const char* names[] = {"Layers", "Diagnostics", "Complex"};
      for (int i = 0; i < 3; ++i) {
        // Programmatic selection (headless --layers) only on the frame it changes.
        const ImGuiTabItemFlags flags = side_tab_ >= 0 && side_tab_ == i ? ImGuiTabItemFlags_SetSelected : 0;
        if (ImGui::BeginTabItem(names[i], nullptr, flags)) {
          ImGui::BeginChild("tab", ImVec2(0, 0), false);  // the tab scrolls, the parameters stay
          if (i == 0) layers_panel_.draw(*this);
          if (i == 1) diagnostics_.draw(*this);
          if (i == 2) debugger_.draw(*this);
          ImGui::EndChild();
          ImGui::EndTabItem();
        }
      }
      ImGui::EndTabBar();
      side_tab_ = -1;
    }
  }
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(0, body_bottom));
  ImGui::SetNextWindowSize(ImVec2(display.x, timeline_height));
  if (ImGui::Begin("Timeline", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar))
    timeline_.draw(*this);
  ImGui::End();

  drawStatusBar(display.y - kStatusBarHeight, kStatusBarHeight);
  browser_.draw(*this);
  drawModals();

  if (!config_.screenshot_mode && dirty_) {
    since_autosave_ += io.DeltaTime;
    if (since_autosave_ >= config_.autosave_seconds) autosave(true);
  }
}

void Editor::drawProgressOverlay() {
  const WorkerStatus status = worker_->status();
  if (!status.busy) return;
  const ImVec2 min = viewport_.canvas_min, max = viewport_.canvas_max;
  const ImVec2 size(300, 62);
  ImGui::SetCursorScreenPos(ImVec2(max.x - size.x - 12, min.y + 12));
  ImGui::PushStyleColor(ImGuiCol_ChildBg, theme::kPanelOverlay);
  ImGui::PushStyleVar(ImGuiStyleVar_ChildRounding, 4.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 8));
  if (ImGui::BeginChild("progress", size, true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_AlwaysUseWindowPadding)) {
    std::string stage = status.stage.empty() ? "queued" : status.stage;
    if (!stage.empty()) stage[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(stage[0])));
    ImGui::Text("%s", stage.c_str());
    ImGui::SameLine(ImGui::GetWindowWidth() - 70);
    if (ImGui::SmallButton("Cancel")) worker_->cancel();
    char overlay[32];
    std::snprintf(overlay, sizeof overlay, "%.0f%%", 100.0 * status.fraction);
    ImGui::ProgressBar(static_cast<float>(status.fraction), ImVec2(-1, 14), overlay);
  }
  ImGui::EndChild();
  ImGui::PopStyleVar(2);
  ImGui::PopStyleColor();
}

void Editor::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open Sequence...", "Ctrl+O")) browser_.open(FileBrowser::Mode::OpenSequence, "");
    if (ImGui::MenuItem("Open Project...")) browser_.open(FileBrowser::Mode::OpenProject, "");
    if (ImGui::BeginMenu("Open Recent", !recent_.empty())) {
      for (const std::string& r : recent_)
        if (ImGui::MenuItem(r.c_str())) {
          if (fs::path(r).extension() == ".tutrace") openProject(r); else openSequence(r);
          break;
        }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Load Plate...", nullptr, false, !doc_.project.input.empty()))
      browser_.open(FileBrowser::Mode::OpenPlate, "");
    if (ImGui::MenuItem("Clear Plate", nullptr, false, !doc_.project.plate.empty())) setPlate("");
    ImGui::Separator();
    const bool have = !doc_.project.input.empty();
    if (ImGui::MenuItem("Save Project", "Ctrl+S", false, have)) {
      if (project_path_.empty()) browser_.open(FileBrowser::Mode::SaveProject, "", "shot.tutrace");
      else saveProject(project_path_);
    }
    if (ImGui::MenuItem("Save Project As...", nullptr, false, have))
      browser_.open(FileBrowser::Mode::SaveProject, "", "shot.tutrace");
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, undo_.canUndo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, undo_.canRedo())) redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Add Keyframe Here", "K", false, canEdit())) addKeyframeHere();
    if (ImGui::MenuItem("Delete Keyframe Here", "Shift+K", false, canEdit())) deleteKeyframeHere();
    if (ImGui::MenuItem("Select All Points", "Ctrl+A")) {
      for (int i = 0; i < shape().vertexCount(); ++i) viewport_.selection.insert(i);
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Export", snapshot_ != nullptr)) {
    const auto& list = exporters();
    for (int i = 0; i < static_cast<int>(list.size()); ++i) {
      if (ImGui::MenuItem((list[i].name + "...").c_str(), i == 0 ? "Ctrl+E" : nullptr)) {
        browser_.open(FileBrowser::Mode::Export, "");
        browser_.exporter = i;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", list[i].description.c_str());
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Mask", nullptr, &layers_.mask);
    ImGui::MenuItem("Plate", nullptr, &layers_.plate);
    ImGui::MenuItem("Dense contour", "D", &layers_.contour);
    ImGui::MenuItem("Tutrace complex", "C", &layers_.complex);
    ImGui::MenuItem("Trajectories", "T", &layers_.trajectories);
    ImGui::MenuItem("Animated shape", nullptr, &layers_.shape);
    ImGui::MenuItem("Onion skin", "O", &layers_.onion);
    ImGui::MenuItem("QC: shape vs mask", "Q", &layers_.qc);
    ImGui::Separator();
    if (ImGui::MenuItem("Fit to View", "F")) viewport_.fit_pending = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Controls...")) show_about_ = true;
    ImGui::EndMenu();
  }
  // Right side: the document name, dirty mark.
  std::string title = doc_.project.input.empty() ? "No sequence" : fs::path(doc_.project.input).filename().string();
  if (!project_path_.empty()) title = fs::path(project_path_).filename().string();
  if (dirty_) title += " *";
  const float w = ImGui::CalcTextSize(title.c_str()).x;
  ImGui::SameLine(ImGui::GetWindowWidth() - w - 16);
  ImGui::TextColored(theme::kTextDim, "%s", title.c_str());
  ImGui::EndMainMenuBar();
}

void Editor::drawStatusBar(float y, float height) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, y));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 4));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, theme::kStatusBar);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##status", nullptr, flags)) {
    const WorkerStatus status = worker_->status();
    if (status.busy) {
      ImGui::TextColored(theme::kAccent, "Computing: %s", status.stage.c_str());
    } else if (last_error_) {
      ImGui::TextColored(theme::kError, "Error: %s", last_error_->c_str());
    } else if (!notices_.empty()) {
      ImGui::TextColored(notices_.back().error ? theme::kError : theme::kTextDim, "%s", notices_.back().text.c_str());
    } else if (snapshot_) {
      ImGui::TextColored(theme::kTextDim, "Ready");
    } else {
      ImGui::TextColored(theme::kTextDim, "Open a mask sequence: File > Open Sequence, or drop a folder here");
    }
    if (snapshot_) {
      const AnimatedShape& s = shape();
      char right[256];
      std::snprintf(right, sizeof right, "%d x %d   |   %d points  %d keys   |   error %.2f e-4   |   frame %d  (file %lld)   |   %.0f%%",
                    snapshot_->masks->width, snapshot_->masks->height, s.vertexCount(), s.keyframeCount(),
                    snapshot_->metrics.error_cleaned_e4, frame_, snapshot_->masks->source_first_frame + frame_,
                    100.0 * viewport_.view.zoom);
      const float w = ImGui::CalcTextSize(right).x;
      ImGui::SameLine(io.DisplaySize.x - w - 12);
      ImGui::TextColored(theme::kTextDim, "%s", right);
    }
  }
  ImGui::End();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar();
}

void Editor::drawModals() {
  recover_button_ = discard_button_ = ImVec2(-1, -1);
  if (recovery_path_) ImGui::OpenPopup("Recover unsaved edits?");
  if (ImGui::BeginPopupModal("Recover unsaved edits?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("An autosave newer than this document exists:");
    ImGui::TextColored(theme::kTextDim, "%s", recovery_path_ ? recovery_path_->c_str() : "");
    ImGui::Spacing();
    const bool recover = ImGui::Button("Recover", ImVec2(120, 0));
    recover_button_ = itemCenter();
    if (recover) {
      try {
        Project p = loadProject(*recovery_path_);
        const std::string keep_path = project_path_;
        recovery_path_.reset();
        doc_.project = p;
        doc_.pin_space = idSpaceOf(p.params);
        setPlate(p.plate);
        commit();
        project_path_ = keep_path;
      } catch (const Error& e) {
        notify(e.what(), true);
      }
      recovery_path_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    const bool discard = ImGui::Button("Discard", ImVec2(120, 0));
    discard_button_ = itemCenter();
    if (discard) {
      std::error_code ec;
      fs::remove(*recovery_path_, ec);
      recovery_path_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (show_about_) ImGui::OpenPopup("Controls");
  if (ImGui::BeginPopupModal("Controls", &show_about_, ImGuiWindowFlags_AlwaysAutoResize)) {
    theme::controlsTable();
    if (ImGui::Button("Close")) { show_about_ = false; ImGui::CloseCurrentPopup(); }
    ImGui::EndPopup();
  }
}

// --- autosave and recent files -------------------------------------------------

std::string Editor::autosavePath() const {
  if (!project_path_.empty()) return project_path_ + ".autosave";
  std::string name = doc_.project.input;
  for (char& c : name)
    if (c == '/' || c == '%' || c == ' ') c = '_';
  return stateDirectory(config_) + "/autosave/" + name + ".tutrace";
}

void Editor::autosave(bool force) {
  since_autosave_ = 0.0;
  if (config_.screenshot_mode || doc_.project.input.empty() || (!dirty_ && !force)) return;
  try {
    std::error_code ec;
    fs::create_directories(fs::path(autosavePath()).parent_path(), ec);
    Project p = doc_.project;
    p.current_frame = frame_;
    tutrace::saveProject(autosavePath(), p);
  } catch (const Error& e) {
    notify(std::string("Autosave failed: ") + e.what(), true);
  }
}

void Editor::offerRecovery() {
  recovery_path_.reset();
  if (config_.screenshot_mode) return;
  const std::string path = autosavePath();
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  if (!project_path_.empty() && fs::last_write_time(path, ec) < fs::last_write_time(project_path_, ec)) return;
  Project current = doc_.project;
  try {
    Project saved = loadProject(path);
    saved.current_frame = current.current_frame;
    if (projectToJson(saved) == projectToJson(current)) return;  // nothing to recover
  } catch (const Error&) {
    return;  // unreadable autosave: nothing to offer
  }
  recovery_path_ = path;
}

void Editor::quit() {
  if (dirty_) autosave(true);
  quit_requested_ = true;
}

void Editor::loadRecent() {
  std::ifstream in(stateDirectory(config_) + "/recent.txt");
  for (std::string line; std::getline(in, line) && static_cast<int>(recent_.size()) < kMaxRecent;)
    if (!line.empty()) recent_.push_back(line);
}

void Editor::addRecent(const std::string& path) {
  if (config_.screenshot_mode || path.empty()) return;
  std::erase(recent_, path);
  recent_.insert(recent_.begin(), path);
  if (static_cast<int>(recent_.size()) > kMaxRecent) recent_.resize(kMaxRecent);
  std::error_code ec;
  fs::create_directories(stateDirectory(config_), ec);
  std::string text;
  for (const std::string& r : recent_) text += r + "\n";
  try {
    writeFileAtomically(stateDirectory(config_) + "/recent.txt", text);
  } catch (const Error&) {
    // Recent files are a convenience; a read-only home must not stop the editor.
  }
}

}  // namespace tutrace::app
