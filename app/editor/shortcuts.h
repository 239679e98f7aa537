// Keyboard shortcuts: the editor commands the menus also run, plus playback, frame
// stepping, layer toggles and the selection's keys. Handled only when no text field
// is active and no popup is open.
#pragma once

namespace tutrace::app {

class Editor;

void handleShortcuts(Editor& editor);

}  // namespace tutrace::app
