// The shortcut table and its handler. Key presses are read from io.KeysDown[] through
// the GLFW key codes of keys.h. Layer toggles take Alt: plain letters stay free for
// the habits artists bring from Nuke and Silhouette (and Q never toggles a layer next
// to Ctrl+Q's quit).
#include "editor/shortcuts.h"

#include <cstring>

#include "editor/editor.h"
#include "editor/keys.h"
#include "editor/theme.h"

namespace tutrace::app {

namespace {

using keys::letter;

// Up / Down: the previous / next keyframe of the shape on screen.
void stepToKeyframe(Editor& editor, bool next) {
  const int frame = editor.frame();
  int target = frame;
  for (const Keyframe& k : editor.shape().keyframes) {
    if (next && k.frame > frame) { target = k.frame; break; }
    if (!next && k.frame < frame) target = k.frame;
  }
  editor.setFrame(target);
}

std::vector<Shortcut> makeTable() {
  return {
      {"open_sequence", letter('O'), kCtrl, false, "File", "open a mask sequence",
       [](Editor& e) { e.browser().open(FileBrowser::Mode::OpenSequence, ""); }},
      {"open_project", letter('O'), kCtrl | kShift, false, "File", "open a project",
       [](Editor& e) { e.browser().open(FileBrowser::Mode::OpenProject, ""); }},
      {"save", letter('S'), kCtrl, false, "File", "save the project", [](Editor& e) { e.saveProjectOrAsk(); }},
      {"save_as", letter('S'), kCtrl | kShift, false, "File", "save the project as...",
       [](Editor& e) { e.askWhereToSaveProject(); }},
      {"export", letter('E'), kCtrl, false, "File", "export the shapes", [](Editor& e) { e.askWhereToExport(0); }},
      {"quit", letter('Q'), kCtrl, false, "File", "quit (asks about unsaved edits)",
       [](Editor& e) { e.requestQuit(); }},
      {"undo", letter('Z'), kCtrl, true, "Edit", "undo (edits and parameters)", [](Editor& e) { e.undo(); }},
      {"redo", letter('Z'), kCtrl | kShift, true, "Edit", "redo", [](Editor& e) { e.redo(); }},
      {"redo_y", letter('Y'), kCtrl, true, "Edit", "redo", [](Editor& e) { e.redo(); }},
      {"select_all", letter('A'), kCtrl, false, "Edit", "select every point", [](Editor& e) { e.selectAllPoints(); }},
      {"clear_selection", keys::kEscape, 0, false, "Edit", "clear the selection",
       [](Editor& e) { e.clearSelection(); }},
      {"delete_points", keys::kDelete, 0, false, "Edit", "delete the selected points (over the timeline: the selected keys)",
       [](Editor& e) {
         // Over the timeline, Delete removes the selected keys instead.
         if (e.timeline().hovered) e.notifyRefusal(e.deleteKeyframes(e.keySelection()));
         else e.deleteSelectedPoints();
       }},
      {"copy_shape", letter('C'), kCtrl, false, "Edit", "copy the shape on this frame",
       [](Editor& e) { e.notifyRefusal(e.copyShapeHere()); }},
      {"paste_shape", letter('V'), kCtrl, false, "Edit", "paste the copied shape as a key here",
       [](Editor& e) { e.notifyRefusal(e.pasteShapeHere()); }},
      {"unpin", keys::kBackspace, 0, false, "Edit", "remove the selected points' pins on this frame",
       [](Editor& e) { e.unpinSelectionHere(); }},
      {"add_key", letter('K'), 0, false, "Edit", "add a keyframe here", [](Editor& e) { e.addKeyframeHere(); }},
      {"delete_key", letter('K'), kShift, false, "Edit", "delete the keyframe here",
       [](Editor& e) { e.deleteKeyframeHere(); }},
      {"smooth", letter('Z'), 0, false, "Edit", "make the selected anchors smooth",
       [](Editor& e) { e.convertSelection(false); }},
      {"corner", letter('Z'), kShift, false, "Edit", "make the selected anchors corners",
       [](Editor& e) { e.convertSelection(true); }},
      {"transform_box", letter('T'), 0, false, "Edit", "transform box on / off: handles around 2 or more selected points",
       [](Editor& e) { e.layers().transform_box = !e.layers().transform_box; }},
      {"rename", keys::kF2, 0, false, "Edit", "rename the selected shape", [](Editor& e) { e.startRenaming(); }},
      {"play", keys::kSpace, 0, false, "Playback", "play / pause (hold and drag: pan)",
       [](Editor& e) { if (!e.viewport().space_panned) e.setPlaying(!e.playing()); }, true},
      {"previous_frame", keys::kLeft, 0, true, "Playback", "previous frame",
       [](Editor& e) { e.setFrame(e.frame() - 1); }},
      {"next_frame", keys::kRight, 0, true, "Playback", "next frame", [](Editor& e) { e.setFrame(e.frame() + 1); }},
      {"first_frame", keys::kHome, 0, false, "Playback", "first frame", [](Editor& e) { e.setFrame(e.firstFrame()); }},
      {"last_frame", keys::kEnd, 0, false, "Playback", "last frame", [](Editor& e) { e.setFrame(e.lastFrame()); }},
      {"previous_key", keys::kUp, 0, true, "Playback", "previous keyframe", [](Editor& e) { stepToKeyframe(e, false); }},
      {"next_key", keys::kDown, 0, true, "Playback", "next keyframe", [](Editor& e) { stepToKeyframe(e, true); }},
      {"fit", letter('F'), 0, false, "View", "fit the image to the view", [](Editor& e) { e.fitView(); }},
      {"qc", letter('Q'), kAlt, false, "View", "QC: shape vs mask",
       [](Editor& e) { e.layers().qc = !e.layers().qc; }},
      {"complex", letter('C'), kAlt, false, "View", "Tutrace complex (the debugger's layer)",
       [](Editor& e) { e.layers().complex = !e.layers().complex; }},
      {"trajectories", letter('T'), kAlt, false, "View", "trajectories",
       [](Editor& e) { e.layers().trajectories = !e.layers().trajectories; }},
      {"onion", letter('O'), kAlt, false, "View", "onion skin", [](Editor& e) { e.layers().onion = !e.layers().onion; }},
      {"contour", letter('D'), kAlt, false, "View", "dense contour",
       [](Editor& e) { e.layers().contour = !e.layers().contour; }},
      {"all_handles", letter('H'), kAlt, false, "View", "every anchor's Bezier handles",
       [](Editor& e) { e.layers().all_handles = !e.layers().all_handles; }},
      {"point_numbers", letter('N'), kAlt, false, "View", "point numbers (as Diagnostics names them)",
       [](Editor& e) { e.layers().point_numbers = !e.layers().point_numbers; }},
      {"side_panel", letter('P'), kAlt, false, "View", "show / hide the side panel",
       [](Editor& e) { e.toggleSidePanel(); }},
      {"shortcuts", keys::kF1, 0, false, "Help", "this list", [](Editor& e) { e.showShortcuts(); }},
  };
}

int heldModifiers(const ImGuiIO& io) {
  return (io.KeyCtrl || io.KeySuper ? kCtrl : 0) | (io.KeyShift ? kShift : 0) | (io.KeyAlt ? kAlt : 0);
}

}  // namespace

const std::vector<Shortcut>& shortcutTable() {
  static const std::vector<Shortcut> table = makeTable();
  return table;
}

std::string keyName(int key) {
  switch (key) {
    case keys::kSpace: return "Space";
    case keys::kEscape: return "Esc";
    case keys::kDelete: return "Delete";
    case keys::kBackspace: return "Backspace";
    case keys::kLeft: return "Left";
    case keys::kRight: return "Right";
    case keys::kUp: return "Up";
    case keys::kDown: return "Down";
    case keys::kHome: return "Home";
    case keys::kEnd: return "End";
    case keys::kF1: return "F1";
    case keys::kF2: return "F2";
    default: break;
  }
  if (key >= 'A' && key <= 'Z') return std::string(1, static_cast<char>(key));
  return "key " + std::to_string(key);
}

std::string shortcutKeys(const Shortcut& s) {
  std::string text;
  if (s.modifiers & kCtrl) text += "Ctrl+";
  if (s.modifiers & kShift) text += "Shift+";
  if (s.modifiers & kAlt) text += "Alt+";
  return text + keyName(s.key);
}

std::string shortcutKeys(const char* id) {
  for (const Shortcut& s : shortcutTable())
    if (std::strcmp(s.id, id) == 0) return shortcutKeys(s);
  return "";
}

void handleShortcuts(Editor& editor) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
  // A press of Space starts a possible pan; its release toggles play unless it panned.
  if (ImGui::IsKeyPressed(keys::kSpace, false)) editor.viewport().space_panned = false;
  const int held = heldModifiers(io);
  for (const Shortcut& s : shortcutTable()) {
    if (s.modifiers != held) continue;
    const bool fired = s.on_release ? ImGui::IsKeyReleased(s.key) : ImGui::IsKeyPressed(s.key, s.repeats);
    if (fired) s.run(editor);
  }
}

std::vector<std::string> drawShortcutList() {
  std::vector<std::string> listed;
  const char* groups[] = {"File", "Edit", "Playback", "View", "Help"};
  if (!ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return listed;
  for (const char* group : groups) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored(theme::kTextDim, "%s", group);
    for (const Shortcut& s : shortcutTable()) {
      if (std::strcmp(s.group, group) != 0) continue;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(theme::kAccent, "%s", shortcutKeys(s).c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.what);
      listed.push_back(s.id);
    }
  }
  ImGui::EndTable();
  return listed;
}

}  // namespace tutrace::app
