// Recovery offer and controls reference: ImGui popups opened from the editor's state.
#include "editor/modals.h"

#include "editor/editor.h"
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
  if (show_controls) ImGui::OpenPopup("Controls");
  if (ImGui::BeginPopupModal("Controls", &show_controls, ImGuiWindowFlags_AlwaysAutoResize)) {
    theme::controlsTable();
    if (ImGui::Button("Close")) { show_controls = false; ImGui::CloseCurrentPopup(); }
    ImGui::EndPopup();
  }
}

}  // namespace tutrace::app
