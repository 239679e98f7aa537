// Key presses read from io.KeysDown[] through the GLFW key codes of keys.h.
#include "editor/shortcuts.h"

#include "editor/editor.h"
#include "editor/keys.h"

namespace tutrace::app {

namespace {

bool keyPressed(int key) { return ImGui::IsKeyPressed(key, true); }  // repeats while held
bool keyPressedOnce(int key) { return ImGui::IsKeyPressed(key, false); }

// Ctrl (or Cmd) with a letter: true when one ran.
bool commandShortcut(Editor& editor, const ImGuiIO& io) {
  if (keyPressed(keys::letter('Z'))) { io.KeyShift ? editor.redo() : editor.undo(); return true; }
  if (keyPressed(keys::letter('Y'))) { editor.redo(); return true; }
  if (keyPressedOnce(keys::letter('Q'))) { editor.quit(); return true; }
  if (keyPressedOnce(keys::letter('S'))) { editor.saveProjectOrAsk(); return true; }
  if (keyPressedOnce(keys::letter('O'))) { editor.browser().open(FileBrowser::Mode::OpenSequence, ""); return true; }
  if (keyPressedOnce(keys::letter('E'))) { editor.browser().open(FileBrowser::Mode::Export, ""); return true; }
  if (keyPressedOnce(keys::letter('A'))) { editor.selectAllPoints(); return true; }
  if (keyPressedOnce(keys::letter('C'))) { editor.notifyRefusal(editor.copyShapeHere()); return true; }
  if (keyPressedOnce(keys::letter('V'))) { editor.notifyRefusal(editor.pasteShapeHere()); return true; }
  return false;
}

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

}  // namespace

void handleShortcuts(Editor& editor) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
  if (io.KeyCtrl || io.KeySuper) {
    commandShortcut(editor, io);
    return;  // Ctrl+letter never doubles as the plain letter's shortcut
  }
  // Space toggles play on release, unless it was held to pan the viewer.
  ViewportView& viewport = editor.viewport();
  if (keyPressedOnce(keys::kSpace)) viewport.space_panned = false;
  if (ImGui::IsKeyReleased(keys::kSpace) && !viewport.space_panned) editor.setPlaying(!editor.playing());
  if (keyPressed(keys::kLeft)) editor.setFrame(editor.frame() - 1);
  if (keyPressed(keys::kRight)) editor.setFrame(editor.frame() + 1);
  if (keyPressed(keys::kHome)) editor.setFrame(editor.firstFrame());
  if (keyPressed(keys::kEnd)) editor.setFrame(editor.lastFrame());
  if (keyPressed(keys::kUp) || keyPressed(keys::kDown)) stepToKeyframe(editor, ImGui::IsKeyDown(keys::kDown));
  if (keyPressedOnce(keys::letter('F'))) editor.fitView();
  if (keyPressedOnce(keys::kF2)) editor.startRenaming();
  if (keyPressedOnce(keys::letter('K'))) io.KeyShift ? editor.deleteKeyframeHere() : editor.addKeyframeHere();
  LayerToggles& layers = editor.layers();
  if (keyPressedOnce(keys::letter('Q'))) layers.qc = !layers.qc;
  if (keyPressedOnce(keys::letter('C'))) layers.complex = !layers.complex;
  if (keyPressedOnce(keys::letter('T'))) layers.trajectories = !layers.trajectories;
  if (keyPressedOnce(keys::letter('O'))) layers.onion = !layers.onion;
  if (keyPressedOnce(keys::letter('D'))) layers.contour = !layers.contour;
  if (keyPressedOnce(keys::letter('H'))) layers.all_handles = !layers.all_handles;
  if (keyPressedOnce(keys::letter('Z'))) editor.convertSelection(/*corner=*/io.KeyShift);
  if (keyPressedOnce(keys::kEscape)) editor.clearSelection();
  // Delete removes the selected points from the shape; Backspace only their pins here.
  // Over the timeline, Delete removes the selected keys.
  if (keyPressedOnce(keys::kDelete)) {
    if (editor.timeline().hovered) editor.notifyRefusal(editor.deleteKeyframes(editor.keySelection()));
    else editor.deleteSelectedPoints();
  }
  if (keyPressedOnce(keys::kBackspace)) editor.unpinSelectionHere();
}

}  // namespace tutrace::app
