// The main menu bar's menus and the document title.
#include "editor/menu_bar.h"

#include <filesystem>
#include <map>
#include <string>

#include "editor/editor.h"
#include "editor/exporters.h"
#include "editor/shortcuts.h"
#include "editor/theme.h"

namespace fs = std::filesystem;

namespace tutrace::app {

namespace {

// The menu's key hint, from the shortcut table (one string per id, kept for ImGui).
const char* keys(const char* id) {
  static std::map<std::string, std::string> hints;
  auto [it, added] = hints.try_emplace(id);
  if (added) it->second = shortcutKeys(id);
  return it->second.c_str();
}

void fileMenu(Editor& editor) {
  FileBrowser& browser = editor.browser();
  if (ImGui::MenuItem("Open Sequence...", keys("open_sequence"))) browser.open(FileBrowser::Mode::OpenSequence, "");
  if (ImGui::MenuItem("Open Project...", keys("open_project"))) browser.open(FileBrowser::Mode::OpenProject, "");
  if (ImGui::BeginMenu("Open Recent", !editor.recentFiles().empty())) {
    for (const std::string& r : editor.recentFiles())
      if (ImGui::MenuItem(r.c_str())) {
        const std::string path = r;  // opening reorders the list
        editor.requestOpen(path);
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
  if (ImGui::MenuItem("Save Project", keys("save"), false, have)) editor.saveProjectOrAsk();
  if (ImGui::MenuItem("Save Project As...", keys("save_as"), false, have)) editor.askWhereToSaveProject();
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", keys("quit"))) editor.requestQuit();
}

void editMenu(Editor& editor) {
  if (ImGui::MenuItem("Undo", keys("undo"), false, editor.undoStack().canUndo())) editor.undo();
  if (ImGui::MenuItem("Redo", keys("redo"), false, editor.undoStack().canRedo())) editor.redo();
  ImGui::Separator();
  if (ImGui::MenuItem("Add Keyframe Here", keys("add_key"), false, editor.canEdit())) editor.addKeyframeHere();
  if (ImGui::MenuItem("Delete Keyframe Here", keys("delete_key"), false, editor.canEdit())) editor.deleteKeyframeHere();
  // Key edits re-key only around themselves; this keys the whole shot again with them.
  const bool held = editor.selectedPart() && !editor.selectedEdits().held_keyframes.empty();
  if (ImGui::MenuItem("Re-key Whole Shot", nullptr, false, held)) editor.rekeyAll();
  // Ripple edit over the whole shot: a drag moves every key by the same change.
  bool ripple = editor.ripple().has_value();
  if (ImGui::MenuItem("Ripple Edit All Keys", nullptr, &ripple, editor.snapshot() != nullptr))
    editor.setRipple(ripple ? std::optional<RippleRange>(RippleRange{editor.firstFrame(), editor.lastFrame(), 0})
                            : std::nullopt);
  if (ImGui::MenuItem("Select All Points", keys("select_all"))) editor.selectAllPoints();
  // Handles to move, scale and rotate the selected points with.
  ImGui::MenuItem("Transform Box", keys("transform_box"), &editor.layers().transform_box);
  const bool points = editor.canEdit() && !editor.selection().empty();
  if (ImGui::MenuItem("Delete Selected Points", keys("delete_points"), false, points)) editor.deleteSelectedPoints();
  if (ImGui::MenuItem("Rename Shape", keys("rename"), false, editor.snapshot() != nullptr)) editor.startRenaming();
  ImGui::Separator();
  // Bezier shapes: the selected anchors' kind, for the whole shot.
  const bool convertible = editor.canEdit() && editor.shape().isBezier() && !editor.selection().empty();
  if (ImGui::MenuItem("Make Anchors Smooth", keys("smooth"), false, convertible)) editor.convertSelection(false);
  if (ImGui::MenuItem("Make Anchors Corners", keys("corner"), false, convertible)) editor.convertSelection(true);
}

void exportMenu(Editor& editor) {
  const auto& list = exporters();
  for (int i = 0; i < static_cast<int>(list.size()); ++i) {
    if (ImGui::MenuItem((list[i].name + "...").c_str(), i == 0 ? keys("export") : nullptr)) editor.askWhereToExport(i);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", list[i].description.c_str());
  }
}

void viewMenu(Editor& editor) {
  LayerToggles& layers = editor.layers();
  ImGui::MenuItem("Mask", nullptr, &layers.mask);
  ImGui::MenuItem("Plate", nullptr, &layers.plate);
  ImGui::MenuItem("Dense contour", keys("contour"), &layers.contour);
  ImGui::MenuItem("Tutrace complex", keys("complex"), &layers.complex);
  ImGui::MenuItem("Trajectories", keys("trajectories"), &layers.trajectories);
  ImGui::MenuItem("Animated shape", nullptr, &layers.shape);
  ImGui::MenuItem("Point numbers", keys("point_numbers"), &layers.point_numbers);
  ImGui::MenuItem("Onion skin", keys("onion"), &layers.onion);
  ImGui::MenuItem("All Bezier handles", keys("all_handles"), &layers.all_handles);
  ImGui::MenuItem("QC: shape vs mask", keys("qc"), &layers.qc);
  ImGui::Separator();
  if (ImGui::MenuItem("Side Panel", keys("side_panel"), editor.sidePanelShown())) editor.toggleSidePanel();
  if (ImGui::MenuItem("Fit to View", keys("fit"))) editor.fitView();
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
    if (ImGui::MenuItem("Keyboard Shortcuts...", keys("shortcuts"))) editor.showShortcuts();
    if (ImGui::MenuItem("Mouse Controls...")) editor.showControls();
    ImGui::EndMenu();
  }
  const std::string title = documentTitle(editor);
  const float w = ImGui::CalcTextSize(title.c_str()).x;
  ImGui::SameLine(ImGui::GetWindowWidth() - w - 16);
  ImGui::TextColored(theme::kTextDim, "%s", title.c_str());
  ImGui::EndMainMenuBar();
}

}  // namespace tutrace::app
