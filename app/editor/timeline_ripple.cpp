// The timeline's ripple range, the frames a drag or transform on this frame applies to:
// its row, where a drag spans the range and the weight profile is drawn (full over the
// range, ramps down over the falloff), its band behind the keys, and the transport's
// Ripple button with the panel that sets the range's numbers, from the selected keys'
// span or over the whole shot.
#include "editor/views.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "editor/edit_model.h"
#include "editor/theme.h"
#include "tutrace/animated_shape.h"

namespace tutrace::app {

namespace {

constexpr ImU32 kRippleLine = IM_COL32(120, 220, 170, 230);
constexpr ImU32 kRippleFill = IM_COL32(120, 220, 170, 70);
constexpr ImU32 kRippleBand = IM_COL32(120, 220, 170, 34);
constexpr ImU32 kRippleClear = IM_COL32(120, 220, 170, 0);

// The span of the selected keys (those the shape still has), with `falloff`; none when
// no key is selected.
std::optional<RippleRange> selectedKeysSpan(const ViewSnapshot& shown, int falloff) {
  std::optional<RippleRange> range;
  for (int f : *shown.key_selection) {
    if (!shown.shape->hasKeyAt(f)) continue;
    if (!range) range = RippleRange{f, f, falloff};
    range->from = std::min(range->from, f);
    range->to = std::max(range->to, f);
  }
  return range;
}

// Where a click lands in the text of the number field about to be drawn.
ImVec2 fieldText() {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  return ImVec2(at.x + 16, at.y + ImGui::GetFrameHeight() * 0.5f);
}

}  // namespace

bool TimelineView::rippleRow(const ViewSnapshot& shown, EditSink& edits, ImDrawList* dl, float keys_top, float row_y,
                             float row_h, bool activated) {
  const ImGuiIO& io = ImGui::GetIO();
  ripple_y = row_y + row_h * 0.5f;
  const int falloff = shown.ripple ? shown.ripple->falloff : ripple_falloff;
  auto frameUnderMouse = [&] {
    return std::clamp(static_cast<int>(std::lround(frameAt(io.MousePos.x))), track_first, track_last);
  };
  const bool pressed = activated && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && io.MousePos.y >= row_y &&
                       io.MousePos.y < row_y + row_h;
  if (pressed) {
    range_dragging = true;
    range_press_frame = frameUnderMouse();
    press_x = io.MousePos.x;
  }
  std::optional<RippleRange> range;
  if (shown.ripple) range = *shown.ripple;
  if (range_dragging) {
    const int now = frameUnderMouse();
    const bool moved = std::abs(io.MousePos.x - press_x) > 3.0f;
    range = RippleRange{std::min(range_press_frame, now), std::max(range_press_frame, now), falloff};
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      range_dragging = false;
      // A click without a drag ends ripple editing; a drag makes its span the range.
      if (moved) {
        edits.setRipple(&*range);
      } else {
        if (shown.ripple) ripple_falloff = shown.ripple->falloff;
        edits.setRipple(nullptr);
        range.reset();
      }
    } else if (!moved) {
      range = shown.ripple ? std::optional<RippleRange>(*shown.ripple) : std::nullopt;
    }
  }
  if (!range) return pressed || range_dragging;

  // Behind the keys a band over the range, fading out over the falloff; in the row the
  // weight each frame takes (rippleWeight), 1 at the top.
  const float x_from = xOf(range->from), x_to = xOf(range->to);
  const float ramp_from = xOf(range->from - range->falloff - 1), ramp_to = xOf(range->to + range->falloff + 1);
  const float band_top = keys_top + 1, band_bottom = row_y;
  dl->AddRectFilledMultiColor(ImVec2(ramp_from, band_top), ImVec2(x_from, band_bottom), kRippleClear, kRippleBand,
                              kRippleBand, kRippleClear);
  dl->AddRectFilled(ImVec2(x_from - 1, band_top), ImVec2(x_to + 1, band_bottom), kRippleBand);
  dl->AddRectFilledMultiColor(ImVec2(x_to, band_top), ImVec2(ramp_to, band_bottom), kRippleBand, kRippleClear,
                              kRippleClear, kRippleBand);
  const float top = row_y + 2, bottom = row_y + row_h - 2;
  const ImVec2 profile[4] = {{ramp_from, bottom}, {x_from, top}, {x_to, top}, {ramp_to, bottom}};
  dl->AddConvexPolyFilled(profile, 4, kRippleFill);
  dl->AddPolyline(profile, 4, kRippleLine, 0, 1.5f);
  for (float x : {x_from, x_to}) dl->AddLine(ImVec2(x, band_top), ImVec2(x, bottom), kRippleLine, 1.0f);
  return pressed || range_dragging;
}

void TimelineView::ripplePanel(const ViewSnapshot& shown, EditSink& edits) {
  const bool on = shown.ripple != nullptr;
  if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
  const bool open = ImGui::Button("Ripple");
  if (on) ImGui::PopStyleColor();
  ripple_at.button = itemCentre();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The frames a drag or transform applies to (a drag in the timeline's Ripple row spans them)");
  if (open) ImGui::OpenPopup("ripple_panel");
  if (!ImGui::BeginPopup("ripple_panel")) return;
  const int first = shown.first_frame, last = shown.last_frame;
  const int falloff_now = on ? shown.ripple->falloff : ripple_falloff;
  bool enabled = on;
  if (ImGui::Checkbox("Ripple edit", &enabled)) {
    if (enabled) {
      const RippleRange whole{first, last, falloff_now};
      edits.setRipple(&whole);
    } else {
      ripple_falloff = falloff_now;
      edits.setRipple(nullptr);
    }
  }
  ripple_at.enabled = itemCentre();
  // The numbers, each kept inside the shot with FROM <= TO (the other end follows).
  RippleRange range = on ? *shown.ripple : RippleRange{first, last, falloff_now};
  ImGui::BeginDisabled(!on);
  auto field = [](const char* label, int* value, ImVec2* at) {
    *at = fieldText();
    ImGui::SetNextItemWidth(110);
    return ImGui::InputInt(label, value);
  };
  const bool from = field("From", &range.from, &ripple_at.from);
  if (from) range.from = std::clamp(range.from, first, last), range.to = std::max(range.to, range.from);
  const bool to = field("To", &range.to, &ripple_at.to);
  if (to) range.to = std::clamp(range.to, first, last), range.from = std::min(range.from, range.to);
  const bool falloff = field("Falloff", &range.falloff, &ripple_at.falloff);
  if (falloff) range.falloff = std::clamp(range.falloff, 0, std::max(0, last - first));
  const bool changed = from || to || falloff;
  ImGui::EndDisabled();
  if (changed) edits.setRipple(&range);
  const std::optional<RippleRange> span = selectedKeysSpan(shown, falloff_now);
  ImGui::BeginDisabled(!span);
  if (ImGui::Button("Selected keys") && span) edits.setRipple(&*span);
  ripple_at.selected_keys = itemCentre();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Whole shot")) {
    const RippleRange whole{first, last, falloff_now};
    edits.setRipple(&whole);
  }
  ripple_at.whole_shot = itemCentre();
  ImGui::EndPopup();
}

void TimelineView::rippleMenuItems(const ViewSnapshot& shown, EditSink& edits) {
  const int falloff = shown.ripple ? shown.ripple->falloff : ripple_falloff;
  const std::optional<RippleRange> span = selectedKeysSpan(shown, falloff);
  if (ImGui::MenuItem("Ripple over selected keys", nullptr, false, span.has_value()) && span) edits.setRipple(&*span);
  menu_at.ripple_keys = itemCentre();
  if (ImGui::MenuItem("Ripple off", nullptr, false, shown.ripple != nullptr)) {
    ripple_falloff = falloff;
    edits.setRipple(nullptr);
  }
  menu_at.ripple_off = itemCentre();
}

}  // namespace tutrace::app
