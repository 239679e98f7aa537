// The status bar and the worker's progress overlay.
#include "editor/status_bar.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "editor/editor.h"
#include "editor/error_figures.h"
#include "editor/theme.h"

namespace tutrace::app {

void drawStatusBar(Editor& editor, float y, float height) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, y));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 4));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, theme::kStatusBar);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##status", nullptr, flags)) {
    const WorkerStatus status = editor.worker().status();
    const PipelineSnapshot* snapshot = editor.snapshot();
    if (status.busy) {
      ImGui::TextColored(theme::kAccent, "Computing: %s", status.stage.c_str());
    } else if (editor.lastError()) {
      ImGui::TextColored(theme::kError, "Error: %s", editor.lastError()->c_str());
    } else if (const Notice* notice = editor.latestNotice()) {
      ImGui::TextColored(notice->error ? theme::kError : theme::kTextDim, "%s", notice->text.c_str());
    } else if (snapshot) {
      ImGui::TextColored(theme::kTextDim, "Ready");
    } else {
      ImGui::TextColored(theme::kTextDim, "Open a mask sequence: File > Open Sequence, or drop a folder here");
    }
    if (snapshot) {
      const AnimatedShape& s = editor.shape();
      const int frame = editor.frame();
      // With several shapes the points and keys are the selected shape's.
      char shapes[64] = "";
      if (snapshot->shapes.size() > 1)
        std::snprintf(shapes, sizeof shapes, "%s (%d of %zu):  ", s.name.c_str(), editor.selectedShape() + 1,
                      snapshot->shapes.size());
      const std::string error = errorText(errorFigures(*snapshot, editor.figures(), editor.selectedShape()));
      char right[400];
      std::snprintf(right, sizeof right, "%d x %d   |   %s%d points  %d keys   |   %s   |   frame %d  (file %lld)   |   %.0f%%",
                    snapshot->masks->width, snapshot->masks->height, shapes, s.vertexCount(), s.keyframeCount(),
                    error.c_str(), frame, snapshot->masks->source_first_frame + frame,
                    100.0 * editor.viewport().view.zoom);
      const float w = ImGui::CalcTextSize(right).x;
      // Right-aligned; where the window is too narrow, after the state and cut at the edge.
      const float after_state = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + 24;
      ImGui::SameLine(std::max(io.DisplaySize.x - w - 12, after_state));
      ImGui::TextColored(theme::kTextDim, "%s", right);
    }
  }
  ImGui::End();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar();
}

void drawProgressOverlay(PipelineWorker& worker, ImVec2 canvas_min, ImVec2 canvas_max) {
  const WorkerStatus status = worker.status();
  if (!status.busy) return;
  const ImVec2 size(300, 62);
  ImGui::SetCursorScreenPos(ImVec2(canvas_max.x - size.x - 12, canvas_min.y + 12));
  ImGui::PushStyleColor(ImGuiCol_ChildBg, theme::kPanelOverlay);
  ImGui::PushStyleVar(ImGuiStyleVar_ChildRounding, 4.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 8));
  if (ImGui::BeginChild("progress", size, true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_AlwaysUseWindowPadding)) {
    std::string stage = status.stage.empty() ? "queued" : status.stage;
    if (!stage.empty()) stage[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(stage[0])));
    ImGui::Text("%s", stage.c_str());
    ImGui::SameLine(ImGui::GetWindowWidth() - 70);
    if (ImGui::SmallButton("Cancel")) worker.cancel();
    char overlay[32];
    std::snprintf(overlay, sizeof overlay, "%.0f%%", 100.0 * status.fraction);
    ImGui::ProgressBar(static_cast<float>(status.fraction), ImVec2(-1, 14), overlay);
  }
  ImGui::EndChild();
  ImGui::PopStyleVar(2);
  ImGui::PopStyleColor();
}

}  // namespace tutrace::app
