// The selection's transform box in the viewport, as Silhouette and Nuke draw one around
// several selected points: the bounding box with a handle on each corner and edge
// (scale), a stem above it ending in the rotation handle (a drag just outside a corner
// rotates too), the pivot's crosshair (the box's centre until dragged elsewhere), and
// its inside (a drag moves the selection). A drag previews live through movePoints
// and commits on release: one undo entry, the ripple range applied as to any drag.
#include <algorithm>
#include <cmath>

#include "editor/shape_style.h"
#include "editor/theme.h"
#include "editor/transform_box.h"
#include "editor/viewport_draw.h"
#include "tutrace/animated_shape.h"

namespace tutrace::app {

namespace {

// Screen px at UI scale 1; each grows with the scale.
constexpr float kBoxPadding = 10.0f;   // between the outermost points and the box
constexpr float kHandleHalf = 4.0f;    // half a square handle's side
constexpr float kHandlePick = 7.0f;    // around a handle
constexpr float kRotateStem = 24.0f;   // from the top edge's middle to the rotation handle
constexpr float kCornerRotate = 18.0f;  // outside a corner, within this, a drag rotates

// The box on screen: corners top-left, top-right, bottom-right, bottom-left (turned and
// scaled with a drag), the edges' middles top, right, bottom, left, the rotation handle,
// the stem's foot and the pivot.
struct ScreenBox {
  ImVec2 corners[4], edges[4];
  ImVec2 rotate, stem_foot, pivot;
};

ImVec2 middle(ImVec2 a, ImVec2 b) { return {(a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f}; }

float length(ImVec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

// The pivot a box at rest turns and scales about: the one the artist placed while the
// selection is the one it was placed for, else the box's centre.
Vec2 restingPivot(const TransformBoxState& box, const ViewSnapshot& shown, const ImageBox& bounds) {
  const bool placed = box.pivot_placed && box.pivot_shape == shown.selected_shape && box.pivot_for == *shown.selection;
  return placed ? box.pivot : bounds.centre();
}

ScreenBox screenBox(const ViewportView& viewport, const ViewSnapshot& shown, const CurveFrame& curve) {
  const TransformBoxState& box = viewport.box;
  const ViewTransform& view = viewport.view;
  const float u = shown.ui_scale;
  ScreenBox s;
  if (box.dragged != BoxPart::None) {
    // The box of the press, moved as the points are.
    const SelectionTransform t = boxDragTransform(box.dragged, box.drag_pivot, box.press, box.now);
    for (int i = 0; i < 4; ++i) s.corners[i] = view.toScreen(transformedPoint(t, box.drag_pivot, box.start_corners[i]));
    const bool pivot_moved = box.dragged == BoxPart::Pivot && box.moved;
    s.pivot = view.toScreen(pivot_moved ? box.drag_pivot + (box.now - box.press) : transformedPoint(t, box.drag_pivot, box.drag_pivot));
  } else {
    const ImageBox bounds = selectionBounds(curve.points, *shown.selection);
    const ImVec2 a = view.toScreen(bounds.min), b = view.toScreen(bounds.max);
    const float pad = kBoxPadding * u;
    s.corners[0] = {a.x - pad, a.y - pad};
    s.corners[1] = {b.x + pad, a.y - pad};
    s.corners[2] = {b.x + pad, b.y + pad};
    s.corners[3] = {a.x - pad, b.y + pad};
    s.pivot = view.toScreen(restingPivot(box, shown, bounds));
  }
  for (int i = 0; i < 4; ++i) s.edges[i] = middle(s.corners[i], s.corners[(i + 1) % 4]);
  // The stem stands on the top edge, pointing away from the box's centre.
  const ImVec2 centre = middle(s.corners[0], s.corners[2]);
  s.stem_foot = s.edges[0];
  ImVec2 up(s.edges[0].x - centre.x, s.edges[0].y - centre.y);
  const float l = length(up);
  up = l > 1e-3f ? ImVec2(up.x / l, up.y / l) : ImVec2(0, -1);
  s.rotate = {s.stem_foot.x + up.x * kRotateStem * u, s.stem_foot.y + up.y * kRotateStem * u};
  return s;
}

bool inside(const ScreenBox& s, ImVec2 p) {
  return p.x >= s.corners[0].x && p.x <= s.corners[2].x && p.y >= s.corners[0].y && p.y <= s.corners[2].y;
}

ImGuiMouseCursor cursorOf(BoxPart part, int index) {
  switch (part) {
    case BoxPart::Move: return ImGuiMouseCursor_ResizeAll;
    case BoxPart::Corner: return index % 2 == 0 ? ImGuiMouseCursor_ResizeNWSE : ImGuiMouseCursor_ResizeNESW;
    case BoxPart::EdgeX: return ImGuiMouseCursor_ResizeEW;
    case BoxPart::EdgeY: return ImGuiMouseCursor_ResizeNS;
    case BoxPart::Rotate:
    case BoxPart::Pivot: return ImGuiMouseCursor_Hand;
    case BoxPart::None: break;
  }
  return ImGuiMouseCursor_Arrow;
}

// The part under `mouse`, and which corner or edge it is in `index`.
BoxPart partAt(const ScreenBox& s, ImVec2 mouse, float u, int* index) {
  const float pick2 = kHandlePick * u * kHandlePick * u;
  *index = -1;
  if (squaredDistance(s.rotate, mouse) <= pick2) return BoxPart::Rotate;
  for (int i = 0; i < 4; ++i)
    if (squaredDistance(s.corners[i], mouse) <= pick2) return *index = i, BoxPart::Corner;
  for (int i = 0; i < 4; ++i)
    if (squaredDistance(s.edges[i], mouse) <= pick2) return *index = i, i % 2 == 0 ? BoxPart::EdgeY : BoxPart::EdgeX;
  if (squaredDistance(s.pivot, mouse) <= pick2) return BoxPart::Pivot;
  if (inside(s, mouse)) return BoxPart::Move;
  const float rotate2 = kCornerRotate * u * kCornerRotate * u;
  for (int i = 0; i < 4; ++i)
    if (squaredDistance(s.corners[i], mouse) <= rotate2) return *index = i, BoxPart::Rotate;
  return BoxPart::None;
}

}  // namespace

bool ViewportView::boxAvailable(const ViewSnapshot& shown, const CurveFrame& curve) const {
  if (!shown.layers.transform_box || !shown.layers.shape || !shown.can_edit || !shown.part ||
      !shapeDrawn(shown, shown.selected_shape, shown.frame))
    return false;
  const int n = static_cast<int>(curve.points.size());
  return std::count_if(shown.selection->begin(), shown.selection->end(), [&](int p) { return p >= 0 && p < n; }) >= 2;
}

BoxPart ViewportView::pickBox(const ViewSnapshot& shown, const CurveFrame& curve, ImVec2 mouse) const {
  if (box.dragged != BoxPart::None || !boxAvailable(shown, curve)) return BoxPart::None;
  int index = -1;
  return partAt(screenBox(*this, shown, curve), mouse, shown.ui_scale, &index);
}

void ViewportView::startBoxDrag(const ViewSnapshot& shown, const CurveFrame& curve, BoxPart part, ImVec2 mouse) {
  const ScreenBox s = screenBox(*this, shown, curve);
  // The pivot exactly as kept (not through the screen's floats).
  box.drag_pivot = restingPivot(box, shown, selectionBounds(curve.points, *shown.selection));
  box.dragged = part;
  box.moved = false;
  box.press = box.now = view.toImage(mouse);
  for (int i = 0; i < 4; ++i) box.start_corners[i] = view.toImage(s.corners[i]);
  box.start_points = curve.points;
  box.start_in = curve.in;
  box.start_out = curve.out;
}

void ViewportView::dragBox(const ViewSnapshot& shown, EditSink& edits) {
  if (box.dragged == BoxPart::None) return;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    const BoxPart part = box.dragged;
    box.dragged = BoxPart::None;
    if (!box.moved) return;
    const Vec2 offset = box.now - box.press;
    if (part == BoxPart::Pivot || (part == BoxPart::Move && box.pivot_placed)) {
      // A placed pivot goes where it was dragged, or along with the points it belongs to.
      box.pivot = box.drag_pivot + offset;
      box.pivot_placed = true;
      box.pivot_for = *shown.selection;
      box.pivot_shape = shown.selected_shape;
    }
    if (part != BoxPart::Pivot) edits.commit();  // one undo entry per drag
    return;
  }
  const Vec2 now = view.toImage(ImGui::GetIO().MousePos);
  if (!box.moved && now.x == box.press.x && now.y == box.press.y) return;
  box.moved = true;
  box.now = now;
  if (box.dragged == BoxPart::Pivot) return;
  const SelectionTransform t = boxDragTransform(box.dragged, box.drag_pivot, box.press, box.now);
  const bool tangents = shown.shape->isBezier() && box.start_in.size() == box.start_points.size();
  edits.movePoints(
      transformedMoves(box.start_points, box.start_in, box.start_out, tangents, *shown.selection, t, box.drag_pivot));
}

void ViewportView::drawBox(ImDrawList* dl, const ViewSnapshot& shown, const CurveFrame& curve, BoxPart hovered) {
  box.shown = box.dragged != BoxPart::None || boxAvailable(shown, curve);
  if (!box.shown) return;
  const float u = shown.ui_scale;
  const ScreenBox s = screenBox(*this, shown, curve);
  const ImU32 halo = IM_COL32(0, 0, 0, 140), line = theme::kSelected;
  const ImU32 pivot_colour = ImGui::GetColorU32(theme::kAccent);
  const BoxPart active = box.dragged != BoxPart::None ? box.dragged : hovered;
  dl->AddPolyline(s.corners, 4, halo, ImDrawFlags_Closed, 3.0f * u);
  dl->AddPolyline(s.corners, 4, line, ImDrawFlags_Closed, 1.0f * u);
  dl->AddLine(s.stem_foot, s.rotate, halo, 3.0f * u);
  dl->AddLine(s.stem_foot, s.rotate, line, 1.0f * u);
  const float r = kHandleHalf * u;
  auto square = [&](ImVec2 c, bool hot) {
    dl->AddRectFilled(ImVec2(c.x - r - u, c.y - r - u), ImVec2(c.x + r + u, c.y + r + u), halo);
    dl->AddRectFilled(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), hot ? line : IM_COL32(30, 31, 34, 255));
    dl->AddRect(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), line, 0.0f, 0, 1.0f * u);
  };
  for (int i = 0; i < 4; ++i) square(s.corners[i], active == BoxPart::Corner);
  for (int i = 0; i < 4; ++i) square(s.edges[i], active == (i % 2 == 0 ? BoxPart::EdgeY : BoxPart::EdgeX));
  const bool rotating = active == BoxPart::Rotate;
  dl->AddCircleFilled(s.rotate, r + 1.5f * u, halo, 16);
  dl->AddCircleFilled(s.rotate, r + 0.5f * u, rotating ? line : IM_COL32(30, 31, 34, 255), 16);
  dl->AddCircle(s.rotate, r + 0.5f * u, line, 16, 1.0f * u);
  // The pivot: a ring with a cross through it, in the playhead's orange.
  const float pr = 5.0f * u, arm = 9.0f * u;
  const float thick = active == BoxPart::Pivot ? 2.0f * u : 1.2f * u;
  for (const auto& [colour, width] : {std::pair{halo, thick + 2.0f * u}, std::pair{pivot_colour, thick}}) {
    dl->AddCircle(s.pivot, pr, colour, 16, width);
    dl->AddLine(ImVec2(s.pivot.x - arm, s.pivot.y), ImVec2(s.pivot.x + arm, s.pivot.y), colour, width);
    dl->AddLine(ImVec2(s.pivot.x, s.pivot.y - arm), ImVec2(s.pivot.x, s.pivot.y + arm), colour, width);
  }
  std::copy(std::begin(s.corners), std::end(s.corners), std::begin(box.corner_at));
  std::copy(std::begin(s.edges), std::end(s.edges), std::begin(box.edge_at));
  box.rotate_at = s.rotate;
  box.pivot_at = s.pivot;
  if (ImGui::IsWindowHovered() || box.dragged != BoxPart::None) {
    int index = -1;
    const BoxPart under = box.dragged != BoxPart::None ? box.dragged : partAt(s, ImGui::GetIO().MousePos, u, &index);
    if (under != BoxPart::None) ImGui::SetMouseCursor(cursorOf(under, index));
  }
}

}  // namespace tutrace::app
