// Recovery offer and controls reference: ImGui popups opened from the editor's state.
#include "editor/modals.h"

#include "editor/editor.h"
#include "editor/theme.h"

namespace tutrace::app {

namespace {

ImVec2 itemCenter() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return ImVec2((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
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
    const bool recover = ImGui::Button("Recover", ImVec2(120, 0));
    recover_button = itemCenter();
    if (recover) {
      editor.recoverAutosave();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    const bool discard = ImGui::Button("Discard", ImVec2(120, 0));
    discard_button = itemCenter();
    if (discard) {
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
