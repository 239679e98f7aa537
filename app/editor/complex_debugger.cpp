// The complex debugger: the picked key vertex (in the viewer or by number) with its
// temporal edges and the animated vertices through it, the untangling's marks of this
// frame, and the frame pairs, by default only those with events.
#include <algorithm>
#include <cstdio>

#include "editor/complex_marks.h"
#include "editor/edit_model.h"
#include "editor/pipeline_worker.h"
#include "editor/theme.h"
#include "editor/views.h"

namespace tutrace::app {

namespace {

void pickedVertex(const ViewSnapshot& shown, EditSink& edits) {
  const PipelineResult& result = shown.part->result;
  const TutraceComplex& cx = *result.complex;
  const AnimatedCycle& cycle = result.untangled->cycle;
  const int first = shown.part->masks->first_frame;
  const int pf = shown.picked.frame, pk = shown.picked.key;
  const Vec2 pos = cx.key_cycles[pf][pk];
  ImGui::Text("Key vertex %d of frame %d", pk, pf + first);
  ImGui::TextColored(theme::kTextDim, "at (%.1f, %.1f)", pos.x, pos.y);
  if (pf + first != shown.frame && ImGui::SmallButton("Go to its frame")) edits.seekFrame(pf + first);
  if (ImGui::BeginTable("edges", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("direction");
    ImGui::TableSetupColumn("frame");
    ImGui::TableSetupColumn("key vertex");
    ImGui::TableHeadersRow();
    auto row = [](const char* direction, int frame, int key) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn(); ImGui::TextUnformatted(direction);
      ImGui::TableNextColumn(); ImGui::Text("%d", frame);
      ImGui::TableNextColumn(); ImGui::Text("%d", key);
    };
    if (pf > 0)
      for (const TemporalEdge& e : cx.temporal[pf - 1])
        if (e.to == pk) row("from", pf - 1 + first, e.from);
    if (pf + 1 < cx.frameCount())
      for (auto* e = cx.outBegin(pf, pk); e != cx.outEnd(pf, pk); ++e) row("to", pf + 1 + first, e->to);
    ImGui::EndTable();
  }
  ImGui::Spacing();
  ImGui::TextUnformatted("Animated vertices through it");
  const std::vector<int> none;
  const std::vector<int>& kept = result.spatial ? result.spatial->kept : none;
  int through = 0;
  for (int v = 0; v < cycle.vertexCount(); ++v) {
    if (cycle.at(v, pf) != pk) continue;
    ++through;
    const int point = controlPointOf(result, v);
    ImGui::PushID(v);
    char label[96];
    if (point >= 0) std::snprintf(label, sizeof label, "animated %d  ->  control point %d", v, point);
    else if (std::find(kept.begin(), kept.end(), v) != kept.end())
      std::snprintf(label, sizeof label, "animated %d  (kept, not an anchor)", v);
    else std::snprintf(label, sizeof label, "animated %d  (pruned)", v);
    if (ImGui::Selectable(label, point >= 0 && shown.selection->count(point) > 0) && point >= 0) edits.select({point});
    ImGui::PopID();
  }
  if (through == 0) ImGui::TextColored(theme::kWarning, "none: this key vertex is skipped by the animated cycle");
}

}  // namespace

void ComplexDebugger::draw(const ViewSnapshot& shown, EditSink& edits) {
  pairs_listed = 0;
  const SnapshotShape* part = shown.part;  // the selected shape's
  if (!part || !part->result.complex || !part->result.untangled) return;
  const PipelineResult& result = part->result;
  const TutraceComplex& cx = *result.complex;
  const UntangleResult& untangled = *result.untangled;
  const int first = part->masks->first_frame;
  const int f = shown.frame - first;
  const bool inside = f >= 0 && f < cx.frameCount();
  if (inside)
    ImGui::TextColored(theme::kTextDim, "Frame %d: %d key vertices, %d animated vertices", shown.frame, cx.cycleSize(f),
                       untangled.cycle.vertexCount());
  else
    ImGui::TextColored(theme::kTextDim, "Frame %d: outside the shape's frames %d - %d", shown.frame, first,
                       part->masks->lastFrame());
  if (!shown.layers.complex) {
    ImGui::TextWrapped("Turn on the complex layer and click a key vertex in the viewer.");
    if (ImGui::Button("Show complex")) {
      LayerToggles layers = shown.layers;
      layers.complex = true;
      edits.setLayers(layers);
    }
  }
  // Untangling's events: on the whole shot, and marked on this frame in the viewer.
  int splits_here = 0;
  if (inside)
    for (const ComplexMark& m : complexMarks(result, f)) splits_here += m.kind == MarkKind::Split;
  ImGui::TextColored(theme::kTextDim, "Shot: %d splits, %d retired, %d repaired; %d splits on this frame",
                     untangled.splits, untangled.retired, untangled.repaired, splits_here);
  // A key vertex of this frame by number, whatever is near it in the viewer.
  if (inside) {
    ImGui::SetNextItemWidth(110);
    typed_key = std::clamp(typed_key, 0, std::max(0, cx.cycleSize(f) - 1));
    ImGui::InputInt("##key", &typed_key);
    ImGui::SameLine();
    if (ImGui::Button("Pick key vertex")) edits.inspectKeyVertex(f, std::clamp(typed_key, 0, cx.cycleSize(f) - 1));
  }
  ImGui::Separator();
  const KeyVertexPick& picked = shown.picked;
  if (picked.frame < 0 || picked.frame >= cx.frameCount() || picked.key < 0 || picked.key >= cx.cycleSize(picked.frame))
    ImGui::TextColored(theme::kTextDim, "No key vertex picked.");
  else
    pickedVertex(shown, edits);

  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextUnformatted("Frame pairs");
  ImGui::SameLine();
  ImGui::Checkbox("only with events", &events_only);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A pair has events when its matching is unusually far from one-to-one, a vertex splits, or the "
                      "shape crosses itself on its second frame");
  const std::vector<int> counts = nonOneToOneCounts(cx);
  const std::vector<char> attention = attentionPairs(counts);
  const std::vector<int> splits = splitCounts(untangled.cycle);
  std::vector<int> crossings(counts.size(), 0);
  for (const FrameMetrics& m : part->metrics.frames) {
    const int g = m.frame - first - 1;
    if (g >= 0 && g < static_cast<int>(crossings.size())) crossings[static_cast<std::size_t>(g)] = m.crossings;
  }
  if (ImGui::BeginTable("pairs", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                        ImVec2(0, std::max(60.0f, ImGui::GetContentRegionAvail().y)))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("frames");
    ImGui::TableSetupColumn("not 1:1");
    ImGui::TableSetupColumn("splits");
    ImGui::TableSetupColumn("crossings");
    ImGui::TableHeadersRow();
    for (std::size_t g = 0; g < counts.size(); ++g) {
      const bool events = attention[g] || splits[g] > 0 || crossings[g] > 0;
      if (events_only && !events) continue;
      ++pairs_listed;
      const int from = first + static_cast<int>(g);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      char label[32];
      std::snprintf(label, sizeof label, "%d -> %d", from, from + 1);
      if (ImGui::Selectable(label, shown.frame == from, ImGuiSelectableFlags_SpanAllColumns)) edits.seekFrame(from);
      ImGui::TableNextColumn();
      ImGui::TextColored(attention[g] ? theme::kWarning : ImGui::GetStyleColorVec4(ImGuiCol_Text), "%d", counts[g]);
      ImGui::TableNextColumn();
      ImGui::Text("%d", splits[g]);
      ImGui::TableNextColumn();
      ImGui::TextColored(crossings[g] ? theme::kError : ImGui::GetStyleColorVec4(ImGuiCol_Text), "%d", crossings[g]);
    }
    ImGui::EndTable();
  }
}

}  // namespace tutrace::app
