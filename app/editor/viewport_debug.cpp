// The viewport's debugging overlays: the Tutrace complex around the frame with the
// picked key vertex and the untangling's marks, picking a key vertex, the point
// numbers, and the marks where the shape on screen crosses itself.
#include <algorithm>
#include <cstdio>

#include "editor/pipeline_worker.h"
#include "editor/theme.h"
#include "editor/viewport_draw.h"

namespace tutrace::app {

namespace {
const ImU32 kPickedColor = IM_COL32(250, 160, 50, 255);
}  // namespace

void ViewportView::drawComplex(ImDrawList* dl, const ViewSnapshot& shown, int f) const {
  if (!shown.part || !shown.part->result.complex) return;
  const TutraceComplex& cx = *shown.part->result.complex;
  // Temporal edges to the neighbouring frames, then the three key cycles.
  for (int g = std::max(0, f - 1); g <= std::min(f, cx.frameCount() - 2); ++g)
    for (const TemporalEdge& e : cx.temporal[g])
      dl->AddLine(view.toScreen(cx.key_cycles[g][e.from]), view.toScreen(cx.key_cycles[g + 1][e.to]),
                  theme::kTemporalEdge, 1.0f);
  for (int d = -1; d <= 1; ++d) {
    const int g = f + d;
    if (g < 0 || g >= cx.frameCount()) continue;
    const ImU32 color = theme::kFrameColors[d + 1];
    polyline(dl, view, cx.key_cycles[g], withAlpha(color, d == 0 ? 1.0f : 0.7f), d == 0 ? 1.4f : 1.0f);
    for (Vec2 p : cx.key_cycles[g]) dl->AddCircleFilled(view.toScreen(p), d == 0 ? 2.6f : 2.0f, color, 8);
  }
  for (const ComplexMark& mark : complexMarks(shown.part->result, f)) drawMark(dl, view.toScreen(mark.at), mark.kind, 6.0f);
  const int picked_frame = shown.picked.frame, picked_key = shown.picked.key;
  if (picked_frame >= 0 && picked_frame < cx.frameCount() && picked_key >= 0 && picked_key < cx.cycleSize(picked_frame)) {
    const ImVec2 p = view.toScreen(cx.key_cycles[picked_frame][picked_key]);
    if (picked_frame + 1 < cx.frameCount())
      for (auto* e = cx.outBegin(picked_frame, picked_key); e != cx.outEnd(picked_frame, picked_key); ++e)
        dl->AddLine(p, view.toScreen(cx.key_cycles[picked_frame + 1][e->to]), kPickedColor, 2.0f);
    if (picked_frame > 0)
      for (const TemporalEdge& e : cx.temporal[picked_frame - 1])
        if (e.to == picked_key) dl->AddLine(view.toScreen(cx.key_cycles[picked_frame - 1][e.from]), p, kPickedColor, 2.0f);
    dl->AddCircle(p, 7.0f, kPickedColor, 16, 2.0f);
  }
}

int ViewportView::pickKeyVertex(const ViewSnapshot& shown, int f, ImVec2 mouse, float* d2) const {
  if (!shown.layers.complex || !shown.part || !shown.part->result.complex) return -1;
  const TutraceComplex& cx = *shown.part->result.complex;
  if (f < 0 || f >= cx.frameCount()) return -1;
  int pick = -1;
  float best = kKeyPickRadius * kKeyPickRadius;
  for (int i = 0; i < cx.cycleSize(f); ++i) {
    const float d = squaredDistance(view.toScreen(cx.key_cycles[f][i]), mouse);
    if (d < best) best = d, pick = i;
  }
  *d2 = best;
  return pick;
}

void ViewportView::drawPointMarks(ImDrawList* dl, const ViewSnapshot& shown, const Polygon& points) const {
  if (shown.layers.point_numbers && shown.layers.shape) {
    char label[24];
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::snprintf(label, sizeof label, "%zu", i);
      const ImVec2 at = view.toScreen(points[i]);
      const ImVec2 text(at.x + 6.0f, at.y - ImGui::GetFontSize() - 2.0f);
      const ImVec2 size = ImGui::CalcTextSize(label);
      dl->AddRectFilled(ImVec2(text.x - 2, text.y), ImVec2(text.x + size.x + 2, text.y + size.y), IM_COL32(20, 21, 24, 190),
                        2.0f);
      dl->AddText(text, IM_COL32(235, 236, 240, 255), label);
    }
  }
  // Where the shape on screen crosses itself, whatever the layers: the failure Diagnostics reports.
  if (shown.layers.shape && shown.shape->vertexCount() > 0)
    for (Vec2 p : crossingPoints(shown.shape->outline(shown.frame))) drawCrossingMark(dl, view.toScreen(p), 7.0f);
}

}  // namespace tutrace::app
