// Recovery offer, the unsaved-edits question, shortcuts and controls: ImGui popups
// opened from the editor's state.
#include "editor/modals.h"

#include "editor/editor.h"
#include "editor/keys.h"
#include "editor/shortcuts.h"
#include "editor/theme.h"

namespace tutrace::app {

namespace {

// A button whose screen centre is kept in `center` (tests click it there).
bool buttonAt(const char* label, ImVec2* center) {
  const bool pressed = ImGui::Button(label, ImVec2(120, 0));
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  *center = ImVec2((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
  return pressed;
}

}  // namespace

void Modals::draw(Editor& editor) {
  recover_button = discard_button = ImVec2(-1, -1);
  // Open while the editor offers an autosave: opening a document is what makes the offer.
  if (editor.recoveryOffered()) ImGui::OpenPopup("Recover unsaved edits?");
  if (ImGui::BeginPopupModal("Recover unsaved edits?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("An autosave newer than this document exists:");
    ImGui::TextColored(theme::kTextDim, "%s", editor.recoveryOffered() ? editor.recoveryOffered()->c_str() : "");
    ImGui::Spacing();
    if (buttonAt("Recover", &recover_button)) {
      editor.recoverAutosave();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (buttonAt("Discard", &discard_button)) {
      editor.discardAutosave();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  save_button = discard_edits_button = cancel_button = ImVec2(-1, -1);
  const PendingLeave& leave = editor.pendingLeave();
  if (leave.kind != PendingLeave::Kind::None && !leave.after_save) ImGui::OpenPopup("Unsaved edits");
  if (ImGui::BeginPopupModal("Unsaved edits", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(leave.kind == PendingLeave::Kind::Quit ? "Save the edits to this project before quitting?"
                                                                 : "Save the edits to this project before opening another?");
    if (leave.kind == PendingLeave::Kind::Open) ImGui::TextColored(theme::kTextDim, "%s", leave.path.c_str());
    ImGui::TextColored(theme::kTextDim, "Discarded edits are lost.");
    ImGui::Spacing();
    UnsavedAnswer answer = UnsavedAnswer::Cancel;
    bool answered = false;
    if (buttonAt("Save", &save_button)) answer = UnsavedAnswer::Save, answered = true;
    ImGui::SameLine();
    if (buttonAt("Discard", &discard_edits_button)) answer = UnsavedAnswer::Discard, answered = true;
    ImGui::SameLine();
    if (buttonAt("Cancel", &cancel_button) || ImGui::IsKeyPressed(keys::kEscape)) answered = true;
    if (answered) {
      ImGui::CloseCurrentPopup();
      editor.answerUnsaved(answer);
    }
    ImGui::EndPopup();
  }
  if (show_shortcuts) ImGui::OpenPopup("Keyboard shortcuts");
  if (ImGui::BeginPopupModal("Keyboard shortcuts", &show_shortcuts, ImGuiWindowFlags_AlwaysAutoResize)) {
    listed_shortcuts = drawShortcutList();
    if (ImGui::Button("Close") || ImGui::IsKeyPressed(keys::kEscape)) { show_shortcuts = false; ImGui::CloseCurrentPopup(); }
    ImGui::EndPopup();
  }
  if (show_controls) ImGui::OpenPopup("Controls");
  if (ImGui::BeginPopupModal("Controls", &show_controls, ImGuiWindowFlags_AlwaysAutoResize)) {
    theme::controlsTable();
    if (ImGui::Button("Close")) { show_controls = false; ImGui::CloseCurrentPopup(); }
    ImGui::EndPopup();
  }
}

}  // namespace tutrace::app
