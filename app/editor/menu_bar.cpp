// The main menu bar's menus and the document title.
#include "editor/menu_bar.h"

#include <filesystem>

#include "editor/editor.h"
#include "editor/exporters.h"
#include "editor/theme.h"

namespace fs = std::filesystem;

namespace tutrace::app {

namespace {

void fileMenu(Editor& editor) {
  FileBrowser& browser = editor.browser();
  if (ImGui::MenuItem("Open Sequence...", "Ctrl+O")) browser.open(FileBrowser::Mode::OpenSequence, "");
  if (ImGui::MenuItem("Open Project...")) browser.open(FileBrowser::Mode::OpenProject, "");
  if (ImGui::BeginMenu("Open Recent", !editor.recentFiles().empty())) {
    for (const std::string& r : editor.recentFiles())
      if (ImGui::MenuItem(r.c_str())) {
        const std::string path = r;  // opening reorders the list
        if (fs::path(path).extension() == ".tutrace") editor.openProject(path); else editor.openSequence(path);
        break;
      }
    ImGui::EndMenu();
  }
  const Project& project = editor.document().project;
  if (ImGui::MenuItem("Load Plate...", nullptr, false, !project.input.empty()))
    browser.open(FileBrowser::Mode::OpenPlate, "");
  if (ImGui::MenuItem("Clear Plate", nullptr, false, !project.plate.empty())) editor.setPlate("");
  ImGui::Separator();
  const bool have = !project.input.empty();
  if (ImGui::MenuItem("Save Project", "Ctrl+S", false, have)) editor.saveProjectOrAsk();
  if (ImGui::MenuItem("Save Project As...", nullptr, false, have)) editor.askWhereToSaveProject();
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) editor.quit();
}

void editMenu(Editor& editor) {
  if (ImGui::MenuItem("Undo", "Ctrl+Z", false, editor.undoStack().canUndo())) editor.undo();
  if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, editor.undoStack().canRedo())) editor.redo();
  ImGui::Separator();
  if (ImGui::MenuItem("Add Keyframe Here", "K", false, editor.canEdit())) editor.addKeyframeHere();
  if (ImGui::MenuItem("Delete Keyframe Here", "Shift+K", false, editor.canEdit())) editor.deleteKeyframeHere();
  // Key edits re-key only around themselves; this keys the whole shot again with them.
  const bool held = editor.selectedPart() && !editor.selectedEdits().held_keyframes.empty();
  if (ImGui::MenuItem("Re-key Whole Shot", nullptr, false, held)) editor.rekeyAll();
  // Ripple edit over the whole shot: a drag moves every key by the same change.
  bool ripple = editor.ripple().has_value();
  if (ImGui::MenuItem("Ripple Edit All Keys", nullptr, &ripple, editor.snapshot() != nullptr))
    editor.setRipple(ripple ? std::optional<RippleRange>(RippleRange{editor.firstFrame(), editor.lastFrame(), 0})
                            : std::nullopt);
  if (ImGui::MenuItem("Select All Points", "Ctrl+A")) editor.selectAllPoints();
  if (ImGui::MenuItem("Rename Shape", "F2", false, editor.snapshot() != nullptr)) editor.startRenaming();
  ImGui::Separator();
  // Bezier shapes: the selected anchors' kind, for the whole shot.
  const bool convertible = editor.canEdit() && editor.shape().isBezier() && !editor.selection().empty();
  if (ImGui::MenuItem("Make Anchors Smooth", "Z", false, convertible)) editor.convertSelection(false);
  if (ImGui::MenuItem("Make Anchors Corners", "Shift+Z", false, convertible)) editor.convertSelection(true);
}

void exportMenu(Editor& editor) {
  const auto& list = exporters();
  for (int i = 0; i < static_cast<int>(list.size()); ++i) {
    if (ImGui::MenuItem((list[i].name + "...").c_str(), i == 0 ? "Ctrl+E" : nullptr)) {
      editor.browser().open(FileBrowser::Mode::Export, "");
      editor.browser().exporter = i;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", list[i].description.c_str());
  }
}

void viewMenu(Editor& editor) {
  LayerToggles& layers = editor.layers();
  ImGui::MenuItem("Mask", nullptr, &layers.mask);
  ImGui::MenuItem("Plate", nullptr, &layers.plate);
  ImGui::MenuItem("Dense contour", "D", &layers.contour);
  ImGui::MenuItem("Tutrace complex", "C", &layers.complex);
  ImGui::MenuItem("Trajectories", "T", &layers.trajectories);
  ImGui::MenuItem("Animated shape", nullptr, &layers.shape);
  ImGui::MenuItem("Onion skin", "O", &layers.onion);
  ImGui::MenuItem("All Bezier handles", "H", &layers.all_handles);
  ImGui::MenuItem("QC: shape vs mask", "Q", &layers.qc);
  ImGui::Separator();
  if (ImGui::MenuItem("Fit to View", "F")) editor.fitView();
}

// The project's file name once saved, else the sequence's; a star while unsaved.
std::string documentTitle(const Editor& editor) {
  const std::string& input = editor.document().project.input;
  std::string title = input.empty() ? "No sequence" : fs::path(input).filename().string();
  if (!editor.projectPath().empty()) title = fs::path(editor.projectPath()).filename().string();
  if (editor.dirty()) title += " *";
  return title;
}

}  // namespace

void drawMenuBar(Editor& editor) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    fileMenu(editor);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    editMenu(editor);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Export", editor.snapshot() != nullptr)) {
    exportMenu(editor);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    viewMenu(editor);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Controls...")) editor.showControls();
    ImGui::EndMenu();
  }
  const std::string title = documentTitle(editor);
  const float w = ImGui::CalcTextSize(title.c_str()).x;
  ImGui::SameLine(ImGui::GetWindowWidth() - w - 16);
  ImGui::TextColored(theme::kTextDim, "%s", title.c_str());
  ImGui::EndMainMenuBar();
}

}  // namespace tutrace::app
