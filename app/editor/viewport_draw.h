// Drawing helpers the viewport's overlays share (ImDrawList in screen space).
#pragma once

#include <algorithm>
#include <vector>

#include "editor/complex_marks.h"
#include "editor/views.h"

namespace tutrace::app {

inline ImU32 withAlpha(ImU32 color, float alpha) {
  const ImU32 a = static_cast<ImU32>(std::clamp(alpha, 0.0f, 1.0f) * ((color >> IM_COL32_A_SHIFT) & 0xFF));
  return (color & ~IM_COL32_A_MASK) | (a << IM_COL32_A_SHIFT);
}

inline void polyline(ImDrawList* dl, const ViewTransform& view, const Polygon& polygon, ImU32 color, float thickness,
                     bool closed = true) {
  if (polygon.size() < 2) return;
  std::vector<ImVec2> points(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) points[i] = view.toScreen(polygon[i]);
  dl->AddPolyline(points.data(), static_cast<int>(points.size()), color, closed ? ImDrawFlags_Closed : 0, thickness);
}

inline float squaredDistance(ImVec2 a, ImVec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

constexpr float kPickRadius = 7.0f;  // screen px around a control point or handle
constexpr float kKeyPickRadius = 10.0f;  // screen px around a key vertex of the complex

// The complex debugger's marks, the same glyphs in the viewer and in the legend: a
// split is a triangle, a retired vertex a cross, a repaired one a diamond, a crossing
// of the shape a ring with a cross.
constexpr ImU32 kSplitMark = IM_COL32(90, 200, 255, 255);
constexpr ImU32 kRetiredMark = IM_COL32(185, 185, 195, 255);
constexpr ImU32 kRepairedMark = IM_COL32(245, 120, 245, 255);
constexpr ImU32 kCrossingMark = IM_COL32(255, 60, 60, 255);

inline void drawMark(ImDrawList* dl, ImVec2 c, MarkKind kind, float r) {
  switch (kind) {
    case MarkKind::Split:
      dl->AddTriangle(ImVec2(c.x, c.y - r), ImVec2(c.x + r * 0.87f, c.y + r * 0.5f), ImVec2(c.x - r * 0.87f, c.y + r * 0.5f),
                      kSplitMark, 1.8f);
      break;
    case MarkKind::Retired:
      dl->AddLine(ImVec2(c.x - r * 0.7f, c.y - r * 0.7f), ImVec2(c.x + r * 0.7f, c.y + r * 0.7f), kRetiredMark, 1.8f);
      dl->AddLine(ImVec2(c.x - r * 0.7f, c.y + r * 0.7f), ImVec2(c.x + r * 0.7f, c.y - r * 0.7f), kRetiredMark, 1.8f);
      break;
    case MarkKind::Repaired:
      dl->AddQuad(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y), kRepairedMark, 1.8f);
      break;
  }
}

inline void drawCrossingMark(ImDrawList* dl, ImVec2 c, float r) {
  dl->AddCircle(c, r, kCrossingMark, 16, 2.0f);
  dl->AddLine(ImVec2(c.x - r * 0.6f, c.y - r * 0.6f), ImVec2(c.x + r * 0.6f, c.y + r * 0.6f), kCrossingMark, 1.5f);
  dl->AddLine(ImVec2(c.x - r * 0.6f, c.y + r * 0.6f), ImVec2(c.x + r * 0.6f, c.y - r * 0.6f), kCrossingMark, 1.5f);
}

}  // namespace tutrace::app
