// The timeline's key row and its view: keys drawn as diamonds, or as thin ticks where
// frames are too close for diamonds; click, Shift-click, Ctrl-click and box selection;
// a drag moving the selected keys by whole frames (never onto a key that stays); the
// right-click menu; wheel zoom about the mouse and middle-drag pan.
#include "editor/views.h"

#include <algorithm>
#include <cmath>

#include "editor/document.h"
#include "editor/pipeline_worker.h"
#include "editor/theme.h"

namespace tutrace::app {

namespace {

// Screen px at UI scale 1, grown with the scale as the rows are.
constexpr float kKeyPickRadius = 6.0f;
constexpr float kDiamondSpacing = 12.0f;  // px per frame under which keys become ticks
constexpr float kDiamondRadius = 5.0f, kSelectedDiamondRadius = 6.0f;

void diamond(ImDrawList* dl, ImVec2 c, float r, ImU32 fill, ImU32 outline, float thickness) {
  const ImVec2 pts[4] = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
  dl->AddConvexPolyFilled(pts, 4, fill);
  dl->AddPolyline(pts, 4, outline, ImDrawFlags_Closed, thickness);
}

// Whether every key of `keys` can move by `delta`: inside the shape's frames, and not
// onto a key that is not moving.
bool canShift(const ViewSnapshot& shown, const std::set<int>& keys, int delta) {
  if (!shown.part) return false;
  const int first = shown.part->masks->first_frame, last = shown.part->masks->lastFrame();
  for (int f : keys) {
    const int to = f + delta;
    if (to < first || to > last || (!keys.count(to) && shown.shape->hasKeyAt(to))) return false;
  }
  return true;
}

}  // namespace

float TimelineView::xOf(double frame) const {
  const double span = std::max(1e-6, view_last - view_first);
  return track_x0 + static_cast<float>((frame - view_first) / span) * (track_x1 - track_x0);
}

double TimelineView::frameAt(float x) const {
  const double width = std::max(1.0f, track_x1 - track_x0);
  return view_first + (x - track_x0) / width * (view_last - view_first);
}

void TimelineView::zoomAndPan(int first, int last) {
  const double full_first = first, full_last = std::max(last, first + 1);
  const double full_span = full_last - full_first;
  if (view_last <= view_first || first != track_first || last != track_last) {
    view_first = full_first;
    view_last = full_last;
  }
  const ImGuiIO& io = ImGui::GetIO();
  double span = view_last - view_first;
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
    const double at = frameAt(io.MousePos.x);
    const double next = std::clamp(span * std::pow(0.8, io.MouseWheel), std::min(10.0, full_span), full_span);
    view_first = at - (at - view_first) / span * next;
    span = next;
  }
  const float width = std::max(1.0f, track_x1 - track_x0);
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Middle))
    view_first -= io.MouseDelta.x / width * span;
  if (scrollbar_dragging) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) view_first += io.MouseDelta.x / width * full_span;
    else scrollbar_dragging = false;
  }
  view_first = std::clamp(view_first, full_first, full_last - span);
  view_last = view_first + span;
}

bool TimelineView::keyRow(const ViewSnapshot& shown, EditSink& edits, ImDrawList* dl, float row_y, float row_h,
                          bool activated) {
  const ImGuiIO& io = ImGui::GetIO();
  const AnimatedShape& shape = *shown.shape;
  const ShapeEdits& shape_edits = *shown.edits;
  const std::set<int>& selected = *shown.key_selection;
  const float mx = io.MousePos.x, cy = row_y + row_h * 0.5f, u = shown.ui_scale;
  const float per_frame = (track_x1 - track_x0) / static_cast<float>(std::max(1e-6, view_last - view_first));

  // The press: on a key it selects and starts a drag, elsewhere in the row a box.
  const bool pressed = activated && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && io.MousePos.y >= row_y &&
                       io.MousePos.y < row_y + row_h;
  if (pressed) {
    press_x = mx;
    press_shift = io.KeyShift || io.KeyCtrl;
    drag_delta = 0;
    int hit = -1;
    float best = kKeyPickRadius * u;
    for (const Keyframe& k : shape.keyframes)
      if (const float d = std::abs(xOf(k.frame) - mx); d <= best) best = d, hit = k.frame;
    pressed_key = hit;
    if (hit >= 0) {
      std::set<int> next = clickedSelection(selected, hit);
      key_dragging = next.count(hit) > 0 && shown.can_edit;
      edits.selectKeys(std::move(next));
    } else {
      key_boxing = true;
    }
  }
  if (key_dragging) {
    // The nearest frame to the mouse the keys can go to, from where they are going now.
    const int wanted = static_cast<int>(std::lround((mx - press_x) / per_frame));
    for (int d = wanted; d != drag_delta; d += wanted > drag_delta ? -1 : 1)
      if (canShift(shown, selected, d)) {
        drag_delta = d;
        break;
      }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      key_dragging = false;
      if (drag_delta != 0) edits.moveKeyframes(selected, drag_delta);
      else if (!press_shift && selected.size() > 1) edits.selectKeys({pressed_key});  // a plain click picks one
      drag_delta = 0;
    }
  }
  if (key_boxing) {
    const float a = std::min(press_x, mx), b = std::max(press_x, mx);
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      dl->AddRectFilled(ImVec2(a, row_y + 1), ImVec2(b, row_y + row_h - 1), IM_COL32(90, 200, 255, 40));
      dl->AddRect(ImVec2(a, row_y + 1), ImVec2(b, row_y + row_h - 1), IM_COL32(90, 200, 255, 180));
    } else {
      key_boxing = false;
      if (b - a > 3) {
        std::set<int> next = press_shift ? selected : std::set<int>{};
        for (const Keyframe& k : shape.keyframes)
          if (const float x = xOf(k.frame); x >= a && x <= b) next.insert(k.frame);
        edits.selectKeys(std::move(next));
      } else {
        if (!press_shift) edits.selectKeys({});
        edits.seekFrame(static_cast<int>(std::lround(frameAt(mx))));
      }
    }
  }

  // The markers: pinned, added and the pipeline's keys in their colours, the selected
  // ones in the selection's colour (where they are going while dragged).
  const bool ticks = per_frame < kDiamondSpacing * u;
  const float tick_w = per_frame >= 3.0f ? 2.0f : 1.0f;
  // Under the selected ticks, a band the height of the row: they read among dense keys.
  if (ticks)
    for (int f : selected) {
      if (!shape.hasKeyAt(f)) continue;  // the selection may name keys an undo took away
      const float x = xOf(f + (key_dragging ? drag_delta : 0));
      dl->AddRectFilled(ImVec2(x - 2.5f, row_y), ImVec2(x + 2.5f, row_y + row_h), IM_COL32(90, 200, 255, 90));
    }
  const ImU32 outline = IM_COL32(0, 0, 0, 200);
  for (const Keyframe& k : shape.keyframes) {
    const bool is_selected = selected.count(k.frame) > 0;
    const double at = k.frame + (is_selected && key_dragging ? drag_delta : 0);
    const float x = xOf(at);
    if (x < track_x0 - 8 * u || x > track_x1 + 8 * u) continue;
    const bool pinned = std::any_of(shape_edits.pins.begin(), shape_edits.pins.end(),
                                    [&](const Pin& p) { return !p.orphaned && p.frame == k.frame; });
    const bool added = std::find(shape_edits.added_keyframes.begin(), shape_edits.added_keyframes.end(), k.frame) !=
                       shape_edits.added_keyframes.end();
    const ImU32 fill = is_selected ? theme::kSelected
                       : pinned    ? theme::kPinned
                       : added     ? IM_COL32(255, 236, 150, 255)
                                   : theme::kKeyPoint;
    if (is_selected && key_dragging && drag_delta != 0) {
      const float from = xOf(k.frame);  // where it was, faint
      dl->AddLine(ImVec2(from, cy - 4 * u), ImVec2(from, cy + 4 * u), IM_COL32(90, 200, 255, 110), tick_w);
    }
    if (ticks) {
      const float h = is_selected ? row_h * 0.5f - 1 : row_h * 0.32f, w = is_selected ? tick_w + 1 : tick_w;
      dl->AddRectFilled(ImVec2(x - w * 0.5f, cy - h), ImVec2(x + w * 0.5f, cy + h), fill);
    } else {
      diamond(dl, ImVec2(x, cy), (is_selected ? kSelectedDiamondRadius : kDiamondRadius) * u, fill,
              is_selected ? IM_COL32(255, 255, 255, 230) : outline, u);
    }
  }
  if (key_dragging && drag_delta != 0) {
    char t[24];
    std::snprintf(t, sizeof t, "%+d", drag_delta);
    dl->AddText(ImVec2(mx + 8, row_y - ImGui::GetFontSize()), ImGui::GetColorU32(theme::kSelected), t);
  }
  return pressed || key_dragging || key_boxing;
}

void TimelineView::contextMenu(const ViewSnapshot& shown, EditSink& edits) {
  const ImGuiIO& io = ImGui::GetIO();
  const std::set<int>& selected = *shown.key_selection;
  if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    // The menu acts on the frame under the mouse: the playhead goes there, and a key
    // there not selected becomes the selection.
    menu_frame = static_cast<int>(std::lround(frameAt(io.MousePos.x)));
    for (const Keyframe& k : shown.shape->keyframes)
      if (std::abs(xOf(k.frame) - io.MousePos.x) <= kKeyPickRadius * shown.ui_scale && !selected.count(k.frame)) {
        edits.selectKeys({k.frame});
        menu_frame = k.frame;
      }
    edits.seekFrame(menu_frame);
    ImGui::OpenPopup("timeline_menu");
  }
  if (!ImGui::BeginPopup("timeline_menu")) {
    menu_at = {};
    return;
  }
  if (ImGui::MenuItem("Set key here", "K", false, shown.can_edit)) edits.addKeyframeHere();
  menu_at.set_key = itemCentre();
  if (ImGui::MenuItem("Delete keys", "Del", false, !selected.empty())) edits.deleteKeyframes(selected);
  menu_at.delete_keys = itemCentre();
  ImGui::Separator();
  if (ImGui::MenuItem("Copy shape", "Ctrl+C")) edits.copyShapeHere();
  menu_at.copy = itemCentre();
  if (ImGui::MenuItem("Paste shape", "Ctrl+V", false, shown.can_paste && shown.can_edit)) edits.pasteShapeHere();
  menu_at.paste = itemCentre();
  ImGui::Separator();
  if (ImGui::MenuItem("Select all keys")) {
    std::set<int> all;
    for (const Keyframe& k : shown.shape->keyframes) all.insert(k.frame);
    edits.selectKeys(std::move(all));
  }
  menu_at.select_all = itemCentre();
  ImGui::Separator();
  rippleMenuItems(shown, edits);
  ImGui::EndPopup();
}

}  // namespace tutrace::app
