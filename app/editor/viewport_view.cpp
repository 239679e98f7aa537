// The viewport: image layers (GPU), vector overlays (ImDrawList), pan/zoom, point
// selection and drags (pins), key-vertex picking for the complex debugger, and a click
// on a shape's outline to select it. The overlays of a pipeline stage (contour, complex,
// trajectories, onion skin) are the selected shape's. The shapes themselves and the
// Bezier handles are viewport_shape.cpp's.
#include "editor/views.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "editor/document.h"
#include "editor/edit_model.h"
#include "editor/keys.h"
#include "editor/pipeline_worker.h"
#include "editor/shape_style.h"
#include "editor/theme.h"
#include "editor/viewport_draw.h"

namespace tutrace::app {

void ViewportView::fit(ImVec2 canvas_size, int width, int height) {
  const float margin = 24.0f;
  const float zx = (canvas_size.x - 2 * margin) / static_cast<float>(width);
  const float zy = (canvas_size.y - 2 * margin) / static_cast<float>(height);
  view.zoom = std::max(0.05f, std::min(zx, zy));
  view.pan = ImVec2((canvas_size.x - view.zoom * static_cast<float>(width)) * 0.5f,
                    (canvas_size.y - view.zoom * static_cast<float>(height)) * 0.5f);
}

void ViewportView::draw(const ViewSnapshot& shown, EditSink& edits, ViewportRenderer& image) {
  ImGuiIO& io = ImGui::GetIO();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  canvas_min = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  canvas_max = ImVec2(canvas_min.x + size.x, canvas_min.y + size.y);
  view.origin = canvas_min;
  dl->AddRectFilled(canvas_min, canvas_max, IM_COL32(30, 31, 34, 255));

  ImGui::InvisibleButton("canvas", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  const PipelineSnapshot* snap = shown.pipeline;
  if (!snap) {
    const char* text = shown.computing ? "Loading the sequence..." : "No sequence";
    const ImVec2 t = ImGui::CalcTextSize(text);
    dl->AddText(ImVec2(canvas_min.x + (size.x - t.x) * 0.5f, canvas_min.y + (size.y - t.y) * 0.5f),
                ImGui::GetColorU32(theme::kTextDim), text);
    return;
  }
  const MaskSequence& masks = *snap->masks;
  if (fit_pending || (last_size.x != size.x || last_size.y != size.y)) {
    if (fit_pending || last_size.x == 0) fit(size, masks.width, masks.height);
    fit_pending = false;
    last_size = size;
  }

  // Pan: middle drag, or left drag with Space held.
  const bool space = ImGui::IsKeyDown(keys::kSpace);
  if (hovered || ImGui::IsItemActive()) {
    if (space && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) space_panned = true;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) || (space && ImGui::IsMouseDragging(ImGuiMouseButton_Left))) {
      view.pan.x += io.MouseDelta.x;
      view.pan.y += io.MouseDelta.y;
    }
  }
  // Zoom at the cursor: the image point under the mouse stays put.
  if (hovered && io.MouseWheel != 0.0f) {
    const Vec2 before = view.toImage(io.MousePos);
    view.zoom = std::clamp(view.zoom * std::pow(1.15f, io.MouseWheel), 0.05f, 64.0f);
    const ImVec2 after = view.toScreen(before);
    view.pan.x += io.MousePos.x - after.x;
    view.pan.y += io.MousePos.y - after.y;
  }

  const ImVec2 image_min = view.toScreen({0, 0});
  const ImVec2 image_max = view.toScreen({static_cast<double>(masks.width), static_cast<double>(masks.height)});
  dl->PushClipRect(canvas_min, canvas_max, true);
  dl->AddRect(ImVec2(image_min.x - 1, image_min.y - 1), ImVec2(image_max.x + 1, image_max.y + 1),
              IM_COL32(70, 72, 78, 255));
  const LayerToggles& layers = shown.layers;
  CompositeSettings composite = shown.composite;
  if (!layers.mask) composite.mask_opacity = 0.0f;
  if (!layers.plate || !shown.plate_loaded) composite.plate_opacity = 0.0f;
  composite.mask_outline = layers.matte == MatteStyle::Outline ||
                           (layers.matte == MatteStyle::Automatic && shown.plate_loaded && layers.plate);
  composite.qc = layers.qc;
  image.draw(dl, image_min, image_max, composite);

  const int frame = shown.frame;
  const AnimatedShape& shape = *shown.shape;
  const std::set<int>& selection = *shown.selection;
  // The selected shape's pipeline, indexed from its own first frame; what it shows is
  // drawn while the shape is (in its lifetime, not hidden).
  static const PipelineResult kNoResult;
  const PipelineResult& result = shown.part ? shown.part->result : kNoResult;
  const int f = frame - (shown.part ? shown.part->masks->first_frame : masks.first_frame);
  const bool drawn = shown.part && shapeDrawn(shown, shown.selected_shape, frame);

  if (drawn && layers.onion) drawOnionSkin(dl, shown);
  if (drawn && layers.contour && result.contours && f < static_cast<int>(result.contours->size())) {
    const Polygon& dense = (*result.contours)[f].vertices;
    polyline(dl, view, dense, theme::kContour, 1.0f);
    for (Vec2 p : dense) dl->AddCircleFilled(view.toScreen(p), 2.0f, theme::kContour, 8);
  }
  if (drawn && layers.complex) drawComplex(dl, shown, f);
  if (drawn && layers.trajectories) drawTrajectories(dl, shown);

  // The animated shape at this frame, with edits.
  CurveFrame curve;
  if (drawn && shape.vertexCount() > 0) curve = shape.evaluateCurve(frame);
  const Polygon& points = curve.points;
  const bool on_key = shape.hasKeyAt(frame);
  std::vector<char> pinned(points.size(), 0);
  for (const Pin& pin : shown.edits->pins)
    if (!pin.orphaned && pin.frame == frame) {
      const int point = shownPointOf(result, *shown.edits, controlPointOf(result, pin.vertex));
      if (point >= 0 && point < static_cast<int>(pinned.size())) pinned[point] = 1;
    }

  // Hover pick: the nearest anchor, unless a shown handle is nearer.
  hovered_point = -1;
  hovered_handle = {};
  float best = kPickRadius * kPickRadius;
  if (hovered && layers.shape) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const float d2 = squaredDistance(view.toScreen(points[i]), io.MousePos);
      if (d2 <= best) { best = d2; hovered_point = static_cast<int>(i); }
    }
    hovered_handle = pickHandle(shown, io.MousePos, hovered_point >= 0 ? best : std::numeric_limits<float>::infinity());
    if (hovered_handle.point >= 0) hovered_point = -1;
  }
  // The transform box's handles come before the points (its padding keeps them apart);
  // its pivot and inside after them.
  const BoxPart box_part = hovered && !dragging && !handle_dragging ? pickBox(shown, curve, io.MousePos) : BoxPart::None;
  const bool box_handle = box_part == BoxPart::Corner || box_part == BoxPart::EdgeX || box_part == BoxPart::EdgeY ||
                          box_part == BoxPart::Rotate;
  if (box_handle) {
    hovered_point = -1;
    hovered_handle = {};
  }

  // Mouse: click selects, drag on a point pins, drag on a handle sets that tangent,
  // drag on the transform box moves, scales or turns the selection (or moves its pivot),
  // drag on empty space box-selects; a key vertex of the complex nearer than the hovered
  // point, or under it with Alt held, is picked for the debugger.
  const bool press = !space && ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  float key_d2 = 0.0f;
  const int key_pick =
      press && drawn && hovered_handle.point < 0 && !box_handle ? pickKeyVertex(shown, f, io.MousePos, &key_d2) : -1;
  if (press && key_pick >= 0 && (io.KeyAlt || hovered_point < 0 || key_d2 < best)) {
    edits.inspectKeyVertex(f, key_pick);
  } else if (press && box_handle) {
    startBoxDrag(shown, curve, box_part, io.MousePos);
  } else if (press) {
    if (hovered_handle.point >= 0) {
      if (!selection.count(hovered_handle.point)) edits.select({hovered_handle.point});
      if (shown.can_edit) startHandleDrag(shown, hovered_handle, io.MousePos);
    } else if (hovered_point >= 0) {
      edits.select(clickedSelection(selection, hovered_point));
      if (shown.can_edit && selection.count(hovered_point)) {
        dragging = true;
        drag_moved = false;
        drag_start_image = view.toImage(io.MousePos);
        drag_start_positions.clear();
        drag_start_in.clear();
        drag_start_out.clear();
        for (int p : selection) drag_start_positions.push_back(points[p]);
        if (shape.isBezier())
          for (int p : selection) {
            drag_start_in.push_back(curve.in[p]);
            drag_start_out.push_back(curve.out[p]);
          }
      }
    } else if (const EdgePick edge = io.KeyCtrl && shown.can_edit ? pickEdge(shown, io.MousePos) : EdgePick{};
               edge.edge >= 0) {
      edits.addPoint(edge.edge, edge.t);  // Ctrl+click on an edge inserts a point, as in Silhouette and Nuke
    } else if (box_part == BoxPart::Pivot || (box_part == BoxPart::Move && !io.KeyShift && !io.KeyCtrl)) {
      // With Shift or Ctrl held a drag inside the box box-selects more points instead.
      startBoxDrag(shown, curve, box_part, io.MousePos);
    } else {
      // Another shape's outline (it becomes the selected shape), else a box selection.
      const int other = pickShape(shown, io.MousePos);
      if (other >= 0 && other != shown.selected_shape) {
        edits.selectShape(other);
      } else {
        boxing = true;
        box_start = io.MousePos;
      }
    }
  }
  if (dragging) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      const Vec2 now = view.toImage(io.MousePos);
      const Vec2 delta = now - drag_start_image;
      if (delta.x != 0.0 || delta.y != 0.0) {
        drag_moved = true;
        // A Bezier anchor takes its tangents along, as they were at the press.
        std::vector<PointMove> moves;
        std::size_t k = 0;
        for (int p : selection) {
          PointMove move{p, drag_start_positions[k] + delta};
          if (k < drag_start_in.size()) {
            move.tangents = true;
            move.in = drag_start_in[k];
            move.out = drag_start_out[k];
          }
          moves.push_back(move);
          ++k;
        }
        edits.movePoints(moves);
      }
    } else {
      dragging = false;
      if (drag_moved) edits.commit();  // one undo entry per drag
    }
  }
  dragHandle(shown, edits);
  dragBox(shown, edits);
  anchorMenu(shown, edits, hovered);
  if (boxing) {
    const ImVec2 a(std::min(box_start.x, io.MousePos.x), std::min(box_start.y, io.MousePos.y));
    const ImVec2 b(std::max(box_start.x, io.MousePos.x), std::max(box_start.y, io.MousePos.y));
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      dl->AddRectFilled(a, b, IM_COL32(90, 200, 255, 30));
      dl->AddRect(a, b, IM_COL32(90, 200, 255, 180));
    } else {
      boxing = false;
      const bool moved = b.x - a.x > 2 || b.y - a.y > 2;
      std::set<int> chosen = selection;
      if (!io.KeyShift && !io.KeyCtrl) chosen.clear();
      if (moved)
        for (std::size_t i = 0; i < points.size(); ++i) {
          const ImVec2 s = view.toScreen(points[i]);
          if (s.x >= a.x && s.x <= b.x && s.y >= a.y && s.y <= b.y) chosen.insert(static_cast<int>(i));
        }
      edits.select(std::move(chosen));
    }
  }

  drawOtherShapes(dl, shown);
  drawShape(dl, shown, pinned, on_key);
  drawBox(dl, shown, curve, box_part);
  if (drawn) drawPointMarks(dl, shown, points);
  if (shown.stale) {
    const char* text = "stale: showing the previous result";
    dl->AddText(ImVec2(canvas_min.x + 12, canvas_max.y - 22), ImGui::GetColorU32(theme::kWarning), text);
  }
  // Frame badge, top-left, like a viewer's HUD.
  char hud[96];
  std::snprintf(hud, sizeof hud, "frame %d   file %lld%s", frame, masks.source_first_frame + frame,
                on_key ? "   KEY" : "");
  dl->AddRectFilled(ImVec2(canvas_min.x + 10, canvas_min.y + 10),
                    ImVec2(canvas_min.x + 20 + ImGui::CalcTextSize(hud).x, canvas_min.y + 14 + ImGui::GetFontSize()),
                    IM_COL32(20, 21, 24, 200), 3.0f);
  dl->AddText(ImVec2(canvas_min.x + 15, canvas_min.y + 12), on_key ? theme::kKeyPoint : IM_COL32(210, 212, 216, 255),
              hud);
  dl->PopClipRect();
}

}  // namespace tutrace::app
