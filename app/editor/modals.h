// The editor's modal dialogs besides the file browser: the offer to recover an
// autosave newer than the opened document, the question about unsaved edits before a
// quit or an open, the keyboard shortcuts (Help > Keyboard Shortcuts, from the
// shortcut table) and the mouse controls (Help > Mouse Controls).
#pragma once

#include <string>
#include <vector>

#include "imgui.h"

namespace tutrace::app {

class Editor;

struct Modals {
  bool show_controls = false;
  bool show_shortcuts = false;
  // Screen centres of the recovery modal's buttons in the last frame (for tests), or (-1, -1).
  ImVec2 recover_button{-1, -1}, discard_button{-1, -1};
  // The same for the unsaved-edits question.
  ImVec2 save_button{-1, -1}, discard_edits_button{-1, -1}, cancel_button{-1, -1};
  std::vector<std::string> listed_shortcuts;  // the ids Help listed in its last draw (tests)

  void draw(Editor& editor);
};

}  // namespace tutrace::app
