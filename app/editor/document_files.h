// The open document's life on disk: where it is saved, whether it has edits since, the
// autosave that protects those (beside the project, or under the state directory for a
// sequence never saved), the offer to recover an autosave newer than what was opened,
// and the recent-files list. No ImGui: the editor's menus and modals call in here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tutrace/project_file.h"

namespace tutrace::app {

// A new project on the mask sequence `input`: its absolute path and the product defaults
// for its frame size (those of size 0 when the first frame is unreadable: opening the
// sequence reports that).
Project projectForSequence(const std::string& input);

// Throws Error(OutputFailed) when `path` is one of the files of the project's mask or
// plate sequence, or would join one (a save or an export there would destroy or break
// the input), or when the checked writer would refuse it (atomic_file.h).
void refuseOverwritingInputs(const std::string& path, const Project& project);

class DocumentFiles {
 public:
  // `state_directory` holds recent files and the autosaves of unsaved projects ("" = XDG
  // defaults). Without `use_disk` (screenshot mode) nothing is read or written there.
  DocumentFiles(std::string state_directory, double autosave_seconds, bool use_disk);

  const std::string& projectPath() const { return project_path_; }  // "" until saved
  bool dirty() const { return dirty_; }                              // edits since the last save
  void markDirty() { dirty_ = true; }
  const std::vector<std::string>& recent() const { return recent_; }  // newest first
  // The autosave offered for recovery (the editor shows the offer while this is set).
  const std::optional<std::string>& recoveryOffered() const { return recovery_path_; }

  // A document was opened from `project_path` ("" for a sequence) and holds `project`:
  // it starts clean, and an autosave of it that differs and is not older is offered.
  void opened(const std::string& project_path, const Project& project);
  // Writes `project` to `path`, which becomes the project path; the autosaves under the
  // old and the new name go. Errors (refuseOverwritingInputs included): throws
  // tutrace::Error, and nothing changes.
  void save(const std::string& path, const Project& project);
  // Where the autosave of this document goes (`input`: its mask sequence).
  std::string autosavePath(const std::string& input) const;
  // Counts `seconds` of time with unsaved edits; true once an autosave is due.
  bool autosaveDue(double seconds);
  // Writes the autosave of `project` and restarts the timer. Errors: throws tutrace::Error.
  void autosave(const Project& project);
  // Ends the recovery offer: taking returns the autosave to load, discarding deletes it.
  std::optional<std::string> takeRecovery();
  void discardRecovery();
  void addRecent(const std::string& path);

 private:
  std::string stateDirectory() const;
  void loadRecent();

  std::string state_directory_;
  double autosave_seconds_;
  bool use_disk_;
  std::string project_path_;
  bool dirty_ = false;
  double since_autosave_ = 0.0;  // seconds of unsaved edits since the last autosave
  std::optional<std::string> recovery_path_;
  std::vector<std::string> recent_;
};

}  // namespace tutrace::app
