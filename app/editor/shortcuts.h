// Keyboard shortcuts as one table: what handles the keys, the menus' key hints and
// Help > Keyboard shortcuts all read it, so a binding is listed where it works. Keys
// are handled only when no text field is active and no popup is open; a binding's
// modifiers must match exactly, so Ctrl+Z never doubles as Z.
#pragma once

#include <string>
#include <vector>

namespace tutrace::app {

class Editor;

constexpr int kCtrl = 1, kShift = 2, kAlt = 4;  // Shortcut::modifiers; Ctrl is Cmd too

struct Shortcut {
  const char* id;     // what the menus ask for, e.g. "quit"
  int key;            // keys.h index
  int modifiers;      // kCtrl | kShift | kAlt
  bool repeats;       // runs again while held (frame stepping, undo)
  const char* group;  // Help's heading: File, Edit, Playback, View
  const char* what;   // Help's description
  void (*run)(Editor&);
  bool on_release = false;  // Space: play toggles on release, unless it was held to pan
};

const std::vector<Shortcut>& shortcutTable();
// "Ctrl+Shift+Z" style; by id, "" when no binding has it.
std::string shortcutKeys(const Shortcut& shortcut);
std::string shortcutKeys(const char* id);
// The name of a key index as Help writes it: "Z", "Delete", "Left", "F2".
std::string keyName(int key);

void handleShortcuts(Editor& editor);

// Help > Keyboard shortcuts' table, by group; returns the ids it listed (tests).
std::vector<std::string> drawShortcutList();

}  // namespace tutrace::app
