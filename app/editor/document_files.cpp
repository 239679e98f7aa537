// Saving, autosaving, recovery offers and recent files of the editor's document.
#include "editor/document_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "tutrace/mask_sequence.h"
#include "tutrace/output_plan.h"

namespace fs = std::filesystem;

namespace tutrace::app {

namespace {
constexpr int kMaxRecent = 10;
}  // namespace

Project projectForSequence(const std::string& input) {
  Project project;
  std::error_code ec;
  const fs::path absolute = fs::absolute(input, ec);
  project.input = ec ? input : absolute.lexically_normal().string();
  if (!project.input.empty() && project.input.back() == '/' && project.input.size() > 1) project.input.pop_back();
  try {
    const FrameSize size = probeFrameSize(project.input);
    project.params = productDefaults(size.width, size.height);  // they depend on the frame size
  } catch (const Error&) {
    project.params = productDefaults(0, 0);
  }
  return project;
}

DocumentFiles::DocumentFiles(std::string state_directory, double autosave_seconds, bool use_disk)
    : state_directory_(std::move(state_directory)), autosave_seconds_(autosave_seconds), use_disk_(use_disk) {
  if (use_disk_) loadRecent();
}

std::string DocumentFiles::stateDirectory() const {
  if (!state_directory_.empty()) return state_directory_;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) return std::string(xdg) + "/tutrace";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.local/state/tutrace";
  return "/tmp/tutrace-state";
}

void DocumentFiles::opened(const std::string& project_path, const Project& project) {
  project_path_ = project_path;
  dirty_ = false;
  since_autosave_ = 0.0;
  recovery_path_.reset();
  if (!use_disk_) return;
  const std::string path = autosavePath(project.input);
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  if (!project_path_.empty() && fs::last_write_time(path, ec) < fs::last_write_time(project_path_, ec)) return;
  try {
    Project saved = loadProject(path);
    saved.current_frame = project.current_frame;  // where the playhead was is no edit
    if (projectToJson(saved) == projectToJson(project)) return;  // nothing to recover
  } catch (const Error&) {
    return;  // unreadable autosave: nothing to offer
  }
  recovery_path_ = path;
}

void refuseOverwritingInputs(const std::string& path, const Project& project) {
  OutputPlan plan;
  plan.protectSequence(project.input);
  if (!project.plate.empty()) plan.protectSequence(project.plate, "plate");
  plan.addFile(path);
}

void DocumentFiles::save(const std::string& path, const Project& project) {
  refuseOverwritingInputs(path, project);
  tutrace::saveProject(path, project);
  std::error_code ec;
  fs::remove(autosavePath(project.input), ec);  // the unsaved (or previous project's) autosave
  project_path_ = path;
  fs::remove(autosavePath(project.input), ec);
  dirty_ = false;
  addRecent(path);
}

std::string DocumentFiles::autosavePath(const std::string& input) const {
  if (!project_path_.empty()) return project_path_ + ".autosave";
  std::string name = input;
  for (char& c : name)
    if (c == '/' || c == '%' || c == ' ') c = '_';
  return stateDirectory() + "/autosave/" + name + ".tutrace";
}

bool DocumentFiles::autosaveDue(double seconds) {
  if (!use_disk_ || !dirty_) return false;
  since_autosave_ += seconds;
  return since_autosave_ >= autosave_seconds_;
}

void DocumentFiles::autosave(const Project& project) {
  since_autosave_ = 0.0;
  if (!use_disk_ || project.input.empty()) return;
  std::error_code ec;
  fs::create_directories(fs::path(autosavePath(project.input)).parent_path(), ec);
  tutrace::saveProject(autosavePath(project.input), project);
}

std::optional<std::string> DocumentFiles::takeRecovery() {
  std::optional<std::string> path = std::move(recovery_path_);
  recovery_path_.reset();
  return path;
}

void DocumentFiles::discardRecovery() {
  if (!recovery_path_) return;
  std::error_code ec;
  fs::remove(*recovery_path_, ec);
  recovery_path_.reset();
}

void DocumentFiles::loadRecent() {
  std::ifstream in(stateDirectory() + "/recent.txt");
  for (std::string line; std::getline(in, line) && static_cast<int>(recent_.size()) < kMaxRecent;)
    if (!line.empty()) recent_.push_back(line);
}

void DocumentFiles::addRecent(const std::string& path) {
  if (!use_disk_ || path.empty()) return;
  std::erase(recent_, path);
  recent_.insert(recent_.begin(), path);
  if (static_cast<int>(recent_.size()) > kMaxRecent) recent_.resize(kMaxRecent);
  std::error_code ec;
  fs::create_directories(stateDirectory(), ec);
  std::string text;
  for (const std::string& r : recent_) text += r + "\n";
  try {
    writeFileAtomically(stateDirectory() + "/recent.txt", text);
  } catch (const Error&) {
    // Recent files are a convenience; a read-only home must not stop the editor.
  }
}

}  // namespace tutrace::app
