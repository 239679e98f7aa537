// The editor's modal dialogs besides the file browser: the offer to recover an
// autosave newer than the opened document, and the controls reference (Help > Controls).
#pragma once

#include "imgui.h"

namespace tutrace::app {

class Editor;

struct Modals {
  bool show_controls = false;
  // Screen centres of the recovery modal's buttons in the last frame (for tests), or (-1, -1).
  ImVec2 recover_button{-1, -1}, discard_button{-1, -1};

  void draw(Editor& editor);
};

}  // namespace tutrace::app
