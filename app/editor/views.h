// The editor's views, imgui_demo style: each is a struct holding its own UI state
// plus a draw function that reads the editor's state and emits edits through it.
// Views never mutate pipeline results.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "imgui.h"
#include "tutrace/geometry.h"

namespace tutrace::app {

class Editor;

struct LayerToggles {
  bool mask = true;
  bool plate = true;
  bool contour = false;
  bool complex = false;
  bool trajectories = false;
  bool shape = true;
  bool onion = false;
  bool qc = false;
};

// Image <-> screen mapping of the viewport: screen = origin + pan + image * zoom.
struct ViewTransform {
  ImVec2 origin{0, 0};
  ImVec2 pan{0, 0};
  float zoom = 1.0f;
  ImVec2 toScreen(Vec2 p) const {
    return {origin.x + pan.x + static_cast<float>(p.x) * zoom, origin.y + pan.y + static_cast<float>(p.y) * zoom};
  }
  Vec2 toImage(ImVec2 s) const { return {(s.x - origin.x - pan.x) / zoom, (s.y - origin.y - pan.y) / zoom}; }
};

struct ViewportView {
  ViewTransform view;
  bool fit_pending = true;     // fit the image on the next frame (open, F key, resize)
  ImVec2 last_size{0, 0};
  std::set<int> selection;     // selected control points
  int hovered_point = -1;
  // Drag of selected points: the pins before the drag and the grab offset.
  bool dragging = false;
  bool drag_moved = false;
  Vec2 drag_start_image;
  std::vector<Vec2> drag_start_positions;  // per selected point, in selection order
  // Box selection.
  bool boxing = false;
  bool space_panned = false;  // Space was used to pan: its release does not toggle play
  ImVec2 box_start{0, 0};
  // Complex debugger pick: key vertex (frame, index) or frame -1.
  int picked_frame = -1;
  int picked_key = -1;
  ImVec2 canvas_min{0, 0}, canvas_max{0, 0};

  void draw(Editor& editor);
  void fit(ImVec2 canvas_size, int width, int height);
};

struct TimelineView {
  float height = 168.0f;
  bool scrubbing = false;
  // Geometry of the last draw (screen px), for tests: x of a frame, y of the key row.
  float track_x0 = 0, track_x1 = 0, keys_y = 0;
  int track_first = 0, track_last = 0;
  void draw(Editor& editor);
};

struct ParameterPanel {
  void draw(Editor& editor);
};

struct LayersPanel {
  void draw(Editor& editor);
};

struct DiagnosticsPanel {
  void draw(Editor& editor);
};

struct ComplexDebugger {
  void draw(Editor& editor);
};

// File > Open / Export dialog inside ImGui: a folder browser that recognises image
// sequences (pattern, frame range, size) and project files.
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

  void open(Mode m, const std::string& start_directory, const std::string& name = {});
  void draw(Editor& editor);
  void refresh();
  void describe(const std::string& path);
};

}  // namespace tutrace::app
