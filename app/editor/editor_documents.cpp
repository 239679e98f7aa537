// The editor's side of a document's life: opening (a sequence, a project, a drop),
// saving, exporting, the plate, recovering an autosave and quitting. What is kept on
// disk, and when, is DocumentFiles' part (document_files.h).
#include "editor/editor.h"

#include <filesystem>
#include <utility>

#include "editor/exporters.h"
#include "tutrace/error.h"

namespace fs = std::filesystem;

namespace tutrace::app {

void Editor::startDocument(Project project, const std::string& project_path) {
  worker_->cancel();
  doc_ = Document{};
  doc_.project = std::move(project);
  doc_.pin_space = idSpaceOf(doc_.project.params);
  doc_.generation = next_generation_++;
  undo_.reset(doc_);
  snapshot_.reset();
  figures_.reset();
  last_error_.reset();
  frame_ = doc_.project.current_frame;
  viewport_.fit_pending = true;
  selected_shape_ = 0;
  selection_.clear();
  key_selection_.clear();
  picked_ = {};
  textures_.invalidateLayers();
  touch();
  setPlate(doc_.project.plate);
  requestRun();
  files_.opened(project_path, doc_.project);
}

void Editor::openSequence(const std::string& input) {
  startDocument(projectForSequence(input), "");
  files_.addRecent(doc_.project.input);
}

bool Editor::openProject(const std::string& path) {
  try {
    Project project = loadProject(path);
    startDocument(std::move(project), path);
    files_.addRecent(path);
    return true;
  } catch (const Error& e) {
    notify(e.what(), true);
    return false;
  }
}

Project Editor::projectToSave() const {
  Project project = doc_.project;
  project.current_frame = frame_;
  return project;
}

bool Editor::saveProject(const std::string& path) {
  try {
    files_.save(path, projectToSave());
    notify("Saved " + path);
    if (leave_.after_save) leave();  // the answer was Save: now go on
    return true;
  } catch (const Error& e) {
    notify(e.what(), true);
    return false;
  }
}

void Editor::saveProjectOrAsk() {
  if (files_.projectPath().empty()) askWhereToSaveProject();
  else saveProject(files_.projectPath());
}

void Editor::askWhereToSaveProject() {
  browser_.open(FileBrowser::Mode::SaveProject, "", defaultFileName(".tutrace"));
}

void Editor::askWhereToExport(int exporter) {
  const auto& list = exporters();
  if (exporter < 0 || exporter >= static_cast<int>(list.size())) return;
  browser_.open(FileBrowser::Mode::Export, "", defaultFileName(list[exporter].extension));
  browser_.exporter = exporter;
}

std::string Editor::defaultFileName(const std::string& extension) const {
  fs::path input(doc_.project.input);
  if (!input.has_filename()) input = input.parent_path();  // "shots/walk/" names the folder
  // A pattern or a single frame ("walk/%04d.png") is named by its folder.
  if (input.has_extension()) input = input.parent_path();
  const std::string name = input.filename().string();
  return (name.empty() || name == "." || name == "..") ? "shot" + extension : name + extension;
}

bool Editor::exportShape(const std::string& path, int exporter) {
  const auto& list = exporters();
  if (!snapshot_ || exporter < 0 || exporter >= static_cast<int>(list.size())) {
    notify("Nothing to export yet: the pipeline has not produced a shape", true);
    return false;
  }
  try {
    const ShapeSet& set = editedSet();
    refuseOverwritingInputs(path, doc_.project);
    writeExport(list[exporter], path, set);
    notify("Exported " + std::to_string(set.shapes.size()) + (set.shapes.size() == 1 ? " shape to " : " shapes to ") +
           path);
    return true;
  } catch (const Error& e) {
    notify(e.what(), true);
    return false;
  }
}

void Editor::setPlate(const std::string& input) {
  doc_.project.plate = input;
  try {
    textures_.setPlate(input, renderer_);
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
  if (p.extension() == ".tutrace" || fs::is_directory(p, ec)) requestOpen(p.string());
  else requestOpen(p.parent_path().string());  // a frame of a sequence: its folder
}

void Editor::recoverAutosave() {
  const std::optional<std::string> path = files_.takeRecovery();
  if (!path) return;
  try {
    doc_.project = loadProject(*path);
    doc_.pin_space = idSpaceOf(doc_.project.params);
    setPlate(doc_.project.plate);
    commit();  // the recovered edits are one undo step, and unsaved
  } catch (const Error& e) {
    notify(e.what(), true);
  }
}

void Editor::discardAutosave() { files_.discardRecovery(); }

void Editor::autosave() {
  try {
    files_.autosave(projectToSave());
  } catch (const Error& e) {
    notify(std::string("Autosave failed: ") + e.what(), true);
  }
}

void Editor::quit() {
  if (files_.dirty()) autosave();
  quit_requested_ = true;
}

void Editor::requestQuit() {
  leave_ = {PendingLeave::Kind::Quit, "", false};
  if (!dirty()) leave();
}

void Editor::requestOpen(const std::string& path) {
  leave_ = {PendingLeave::Kind::Open, path, false};
  if (!dirty()) leave();
}

void Editor::answerUnsaved(UnsavedAnswer answer) {
  if (leave_.kind == PendingLeave::Kind::None) return;
  switch (answer) {
    case UnsavedAnswer::Cancel: leave_ = {}; break;
    case UnsavedAnswer::Discard: leave(); break;
    case UnsavedAnswer::Save:
      leave_.after_save = true;
      // A never-saved project asks where first; saveProject goes on once it has saved.
      if (projectPath().empty()) askWhereToSaveProject();
      else saveProject(projectPath());  // a failed save leaves the question pending
      break;
  }
}

void Editor::leave() {
  const PendingLeave pending = std::exchange(leave_, {});
  switch (pending.kind) {
    case PendingLeave::Kind::None: break;
    case PendingLeave::Kind::Quit: quit_requested_ = true; break;  // saved or discarded: no autosave
    case PendingLeave::Kind::Open:
      if (fs::path(pending.path).extension() == ".tutrace") openProject(pending.path);
      else openSequence(pending.path);
      break;
  }
}

}  // namespace tutrace::app
