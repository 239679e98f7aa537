// The shapes in the viewport: the selected one as a polygon, or a Bezier curve with its
// anchors (smooth round, corner square) and the handles of the selected anchors (of all
// with View > All Handles), the others as outlines; handle and shape picks, handle
// drags, and the anchors' context menu.
#include <cmath>
#include <limits>

#include "editor/edit_model.h"
#include "editor/shape_style.h"
#include "editor/theme.h"
#include "editor/viewport_draw.h"
#include "tutrace/animated_shape.h"

namespace tutrace::app {

namespace {

bool handlesShown(const ViewSnapshot& shown, int point) {
  return shown.shape->isBezier() && (shown.layers.all_handles || shown.selection->count(point) > 0);
}

bool isCorner(const AnimatedShape& shape, int point) {
  return point >= 0 && point < static_cast<int>(shape.corner.size()) && shape.corner[static_cast<std::size_t>(point)];
}

// A point's glyph with a dark rim: a square or a dot, filled or an outline.
void glyph(ImDrawList* dl, ImVec2 s, float r, ImU32 color, bool square, bool filled) {
  const ImU32 rim = IM_COL32(0, 0, 0, 160);
  if (square) {
    dl->AddRectFilled(ImVec2(s.x - r - 1, s.y - r - 1), ImVec2(s.x + r + 1, s.y + r + 1), rim);
    if (filled) dl->AddRectFilled(ImVec2(s.x - r, s.y - r), ImVec2(s.x + r, s.y + r), color);
    else dl->AddRect(ImVec2(s.x - r, s.y - r), ImVec2(s.x + r, s.y + r), color, 0.0f, 0, 1.5f);
  } else {
    dl->AddCircleFilled(s, r + 1.0f, rim, 12);
    if (filled) dl->AddCircleFilled(s, r, color, 12);
    else dl->AddCircle(s, r, color, 12, 1.5f);
  }
}

}  // namespace

HandlePick ViewportView::pickHandle(const ViewSnapshot& shown, ImVec2 mouse, float anchor_d2) const {
  HandlePick pick;
  const AnimatedShape& shape = *shown.shape;
  if (!shown.layers.shape || !shape.isBezier() || shape.vertexCount() == 0 ||
      !shapeDrawn(shown, shown.selected_shape, shown.frame))
    return pick;
  const CurveFrame curve = shape.evaluateCurve(shown.frame);
  // Strictly nearer than the anchor: a handle of zero length leaves its anchor pickable.
  float best = std::min(anchor_d2, kPickRadius * kPickRadius);
  for (int i = 0; i < static_cast<int>(curve.points.size()); ++i) {
    if (!handlesShown(shown, i)) continue;
    for (bool out : {false, true}) {
      const Vec2 end = curve.points[i] + (out ? curve.out[i] : curve.in[i]);
      const float d2 = squaredDistance(view.toScreen(end), mouse);
      if (d2 < best) { best = d2; pick = {i, out}; }
    }
  }
  return pick;
}

EdgePick ViewportView::pickEdge(const ViewSnapshot& shown, ImVec2 mouse) const {
  EdgePick pick;
  const AnimatedShape& shape = *shown.shape;
  if (!shown.layers.shape || shape.vertexCount() < 2 || !shapeDrawn(shown, shown.selected_shape, shown.frame)) return pick;
  const CurveFrame curve = shape.evaluateCurve(shown.frame);
  const int n = static_cast<int>(curve.points.size());
  const bool bezier = shape.isBezier() && static_cast<int>(curve.in.size()) == n;
  constexpr int kSamples = 48;  // per edge; the ends are left out (a click there is on a point)
  float best = kPickRadius * kPickRadius;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const Vec2 p0 = curve.points[i], p3 = curve.points[j];
    const Vec2 p1 = bezier ? p0 + curve.out[i] : p0, p2 = bezier ? p3 + curve.in[j] : p3;
    for (int k = 1; k < kSamples; ++k) {
      const double t = static_cast<double>(k) / kSamples, u = 1.0 - t;
      const Vec2 at = (u * u * u) * p0 + (3 * u * u * t) * p1 + (3 * u * t * t) * p2 + (t * t * t) * p3;
      const float d2 = squaredDistance(view.toScreen(at), mouse);
      if (d2 < best) { best = d2; pick = {i, t}; }
    }
  }
  return pick;
}

void ViewportView::startHandleDrag(const ViewSnapshot& shown, HandlePick handle, ImVec2 mouse) {
  const CurveFrame curve = shown.shape->evaluateCurve(shown.frame);
  if (handle.point < 0 || handle.point >= static_cast<int>(curve.points.size())) return;
  handle_dragging = true;
  drag_moved = false;
  handle_broken = false;
  dragged_handle = handle;
  handle_anchor = curve.points[handle.point];
  handle_start_in = curve.in[handle.point];
  handle_start_out = curve.out[handle.point];
  drag_start_image = view.toImage(mouse);
  handle_grab = handle_anchor + (handle.out ? handle_start_out : handle_start_in) - drag_start_image;
}

void ViewportView::dragHandle(const ViewSnapshot& shown, EditSink& edits) {
  if (!handle_dragging) return;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    handle_dragging = false;
    if (drag_moved) edits.commit();  // one undo entry per drag, the corner flag with it
    return;
  }
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 now = view.toImage(io.MousePos);
  if (!drag_moved && now.x == drag_start_image.x && now.y == drag_start_image.y) return;
  drag_moved = true;
  const int point = dragged_handle.point;
  if (io.KeyAlt && !handle_broken) {
    handle_broken = true;  // from here on the handle moves alone, the other back where it was
    edits.setCorners({point}, true);
  }
  const bool smooth = !handle_broken && !isCorner(*shown.shape, point);
  const Tangents t =
      draggedTangents({handle_start_in, handle_start_out}, dragged_handle.out, now + handle_grab - handle_anchor, smooth);
  PointMove move;
  move.point = point;
  move.position = handle_anchor;
  move.tangents = true;
  move.in = t.in;
  move.out = t.out;
  edits.movePoints({move});
}

void ViewportView::anchorMenu(const ViewSnapshot& shown, EditSink& edits, bool hovered) {
  if (!shown.shape->isBezier()) return;
  if (hovered && hovered_point >= 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    if (!shown.selection->count(hovered_point)) edits.select({hovered_point});
    ImGui::OpenPopup("anchor");
  }
  if (ImGui::BeginPopup("anchor")) {
    if (ImGui::MenuItem("Smooth", "Z", false, shown.can_edit)) edits.convertSelection(false);
    if (ImGui::MenuItem("Corner", "Shift+Z", false, shown.can_edit)) edits.convertSelection(true);
    ImGui::EndPopup();
  }
}

namespace {

// The outline with its dark halo (readable on white), dashed for a hole.
void outline(ImDrawList* dl, const ViewTransform& view, const Polygon& line, ImU32 color, bool dashed) {
  if (dashed) {
    dashedPolyline(dl, view, line, IM_COL32(0, 0, 0, 120), 3.2f);
    dashedPolyline(dl, view, line, color, 1.5f);
    return;
  }
  polyline(dl, view, line, IM_COL32(0, 0, 0, 120), 3.2f);
  polyline(dl, view, line, color, 1.5f);
}

bool isHole(const ViewSnapshot& shown, int shape) {
  return shown.set->shapes[static_cast<std::size_t>(shape)].role == ShapeRole::Hole;
}

}  // namespace

void ViewportView::drawOtherShapes(ImDrawList* dl, const ViewSnapshot& shown) const {
  if (!shown.layers.shape) return;
  for (int i = 0; i < static_cast<int>(shown.set->shapes.size()); ++i) {
    if (i == shown.selected_shape || !shapeDrawn(shown, i, shown.frame)) continue;
    const Polygon line = shown.set->shapes[static_cast<std::size_t>(i)].outline(shown.frame);
    outline(dl, view, line, shapeColour(*shown.set, i), isHole(shown, i));
  }
}

int ViewportView::pickShape(const ViewSnapshot& shown, ImVec2 mouse) const {
  if (!shown.layers.shape) return -1;
  int pick = -1;
  float best = kPickRadius * kPickRadius;
  const int count = static_cast<int>(shown.set->shapes.size());
  for (int k = 0; k < count; ++k) {
    const int i = (shown.selected_shape + k) % count;  // the selected one first
    if (!shapeDrawn(shown, i, shown.frame)) continue;
    const float d2 = squaredDistanceToOutline(view, shown.set->shapes[static_cast<std::size_t>(i)].outline(shown.frame), mouse);
    if (d2 < best) { best = d2; pick = i; }
  }
  return pick;
}

void ViewportView::drawShape(ImDrawList* dl, const ViewSnapshot& shown, const std::vector<char>& pinned,
                             bool on_key) const {
  const AnimatedShape& shape = *shown.shape;
  if (!shown.layers.shape || shape.vertexCount() == 0 || !shapeDrawn(shown, shown.selected_shape, shown.frame)) return;
  const std::set<int>& selection = *shown.selection;
  const CurveFrame curve = shape.evaluateCurve(shown.frame);
  const bool bezier = shape.isBezier();
  const Polygon line = bezier ? flattenBezier(curve.points, curve.in, curve.out) : curve.points;
  outline(dl, view, line, shapeColour(*shown.set, shown.selected_shape), isHole(shown, shown.selected_shape));
  const int n = static_cast<int>(curve.points.size());
  if (bezier) {
    // Handle lines first, then their dots, both under the anchors.
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i < n; ++i) {
        if (!handlesShown(shown, i)) continue;
        const ImVec2 s = view.toScreen(curve.points[i]);
        for (bool out : {false, true}) {
          const ImVec2 e = view.toScreen(curve.points[i] + (out ? curve.out[i] : curve.in[i]));
          if (pass == 0) {
            dl->AddLine(s, e, IM_COL32(0, 0, 0, 120), 2.6f);
            dl->AddLine(s, e, theme::kHandle, 1.0f);
            continue;
          }
          const bool hot = hovered_handle.point == i && hovered_handle.out == out;
          const float r = hot ? 3.5f : 2.6f;
          dl->AddCircleFilled(e, r + 1.0f, IM_COL32(0, 0, 0, 160), 10);
          dl->AddCircleFilled(e, r, hot ? theme::kSelected : theme::kHandle, 10);
        }
      }
  }
  for (int i = 0; i < n; ++i) {
    const ImVec2 s = view.toScreen(curve.points[i]);
    const bool sel = selection.count(i) > 0;
    const bool hot = i == hovered_point;
    const bool pin = static_cast<std::size_t>(i) < pinned.size() && pinned[static_cast<std::size_t>(i)];
    const bool marked = on_key || pin || sel;
    const ImU32 fill = sel ? theme::kSelected : pin ? theme::kPinned : on_key ? theme::kKeyPoint : theme::kShapePoint;
    // A polygon's keyed (or pinned) points are filled squares, in-between ones hollow
    // dots; a Bezier anchor is a square when a corner, a dot when smooth, filled when keyed.
    glyph(dl, s, hot ? 4.5f : 3.5f, fill, bezier ? isCorner(shape, i) : marked, marked);
  }
}

}  // namespace tutrace::app
