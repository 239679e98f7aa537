// File > Open / Save / Export dialog inside ImGui: a folder browser that recognises
// image sequences (pattern, frame range, size) and project files. Its action opens,
// saves or exports through the editor.
#pragma once

#include <string>
#include <vector>

#include "imgui.h"

namespace tutrace::app {

class Editor;

struct FileBrowser {
  enum class Mode { OpenSequence, OpenProject, OpenPlate, SaveProject, Export };
  bool open_requested = false;
  Mode mode = Mode::OpenSequence;
  std::string directory;
  std::string file_name;   // save modes
  int exporter = 0;        // Export mode: index into exporters()
  std::string selected;    // entry chosen in the list
  std::string info;        // what the selected entry is (sequence pattern, range, size)
  std::string error;
  // center: where the last draw put the entry on screen (for tests), or (-1, -1).
  struct Entry { std::string name; bool is_dir = false; int images = 0; ImVec2 center{-1, -1}; };
  std::vector<Entry> entries;
  std::string listed_directory;
  ImVec2 action_center{-1, -1};  // the Open / Save button of the last draw (for tests)
  bool shown = false;            // the dialog was drawn in the last frame

  bool isOpen() const { return open_requested || shown; }

  void open(Mode m, const std::string& start_directory, const std::string& name = {});
  void draw(Editor& editor);
  void refresh();
  void describe(const std::string& path);
};

}  // namespace tutrace::app
