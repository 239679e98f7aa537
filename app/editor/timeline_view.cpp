// The timeline: transport, scrubbing, the selected shape's lifetime, its keys (drawn
// and edited by timeline_keys.cpp) and the pins of its selected points, the flags that
// need attention (matching that stands out, the input's warnings), the set's per-frame
// error curve with jump-to-worst, and the scrollbar of the frames in view.
#include "editor/views.h"

#include <algorithm>
#include <cmath>

#include "editor/document.h"
#include "editor/edit_model.h"
#include "editor/pipeline_worker.h"
#include "editor/theme.h"

namespace tutrace::app {

namespace {

// Transport button drawn as an icon (no icon font needed).
bool iconButton(const char* id, int icon, bool active = false) {
  const float h = ImGui::GetFrameHeight();
  if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
  const bool pressed = ImGui::Button(id, ImVec2(h * 1.25f, h));
  if (active) ImGui::PopStyleColor();
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const ImVec2 c((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 col = ImGui::GetColorU32(ImGuiCol_Text);
  const float s = h * 0.22f;
  auto tri = [&](float dir, float x) {
    dl->AddTriangleFilled(ImVec2(x - dir * s, c.y - s), ImVec2(x - dir * s, c.y + s), ImVec2(x + dir * s, c.y), col);
  };
  switch (icon) {
    case 0: dl->AddRectFilled(ImVec2(c.x - s - 2, c.y - s), ImVec2(c.x - s, c.y + s), col); tri(-1, c.x + 1); break;  // |<
    case 1: tri(-1, c.x); break;                                                                                   // <
    case 2: tri(1, c.x + 1); break;                                                                                // play
    case 3:                                                                                                         // pause
      dl->AddRectFilled(ImVec2(c.x - s, c.y - s), ImVec2(c.x - s * 0.3f, c.y + s), col);
      dl->AddRectFilled(ImVec2(c.x + s * 0.3f, c.y - s), ImVec2(c.x + s, c.y + s), col);
      break;
    case 4: tri(1, c.x); break;                                                                                    // >
    case 5: tri(1, c.x - 1); dl->AddRectFilled(ImVec2(c.x + s, c.y - s), ImVec2(c.x + s + 2, c.y + s), col); break;  // >|
  }
  return pressed;
}

// What the flags row marks: frame pairs whose matching stands out (by the pair's first
// frame) and frames with an input warning.
struct FlagMarks {
  std::vector<int> matching, input;
};

FlagMarks collectFlags(const ViewSnapshot& shown) {
  FlagMarks marks;
  const PipelineSnapshot& snap = *shown.pipeline;
  if (shown.part && shown.part->result.complex) {
    const std::vector<char> flagged = attentionPairs(nonOneToOneCounts(*shown.part->result.complex));
    for (std::size_t g = 0; g < flagged.size(); ++g)
      if (flagged[g]) marks.matching.push_back(shown.part->masks->first_frame + static_cast<int>(g));
  }
  const bool one_shape = snap.params.shapes.mode == ShapesMode::Largest;  // cleaning's news then
  for (const auto* report : {&snap.masks->report, &snap.masks->cleaning_report}) {
    if (report == &snap.masks->cleaning_report && !one_shape) continue;
    for (const Diagnostic& d : *report)
      if (d.severity != Severity::Info) marks.input.insert(marks.input.end(), d.frames.begin(), d.frames.end());
  }
  return marks;
}

constexpr ImU32 kMatchingFlag = IM_COL32(160, 120, 255, 200), kInputFlag = IM_COL32(240, 200, 80, 230);

// The flags' legend, right-aligned at `right` on the row at `y` of height `h`: what
// each mark present says, with its count; only the marks and counts where the words
// would reach left of `left` (the transport row's last item), nothing where those would.
void flagLegend(ImDrawList* dl, const FlagMarks& marks, float left, float right, float y, float h) {
  const ImU32 dim = ImGui::GetColorU32(theme::kTextDim);
  const float text_y = y + (h - ImGui::GetFontSize()) * 0.5f, box = 9.0f;
  float x = right;
  if (marks.matching.empty() && marks.input.empty()) {
    const char* none = "no flags";
    if (right - ImGui::CalcTextSize(none).x >= left) dl->AddText(ImVec2(x - ImGui::CalcTextSize(none).x, text_y), dim, none);
    return;
  }
  char input_words[48], matching_words[48];
  std::snprintf(input_words, sizeof input_words, "input warning (%zu)", marks.input.size());
  std::snprintf(matching_words, sizeof matching_words, "matching stands out (%zu)", marks.matching.size());
  const float words = (marks.input.empty() ? 0.0f : ImGui::CalcTextSize(input_words).x + 21) +
                      (marks.matching.empty() ? 0.0f : ImGui::CalcTextSize(matching_words).x + box + 4);
  const bool brief = right - words < left;
  if (brief && right - 2 * (box + 4 + 14 + ImGui::CalcTextSize("000").x) < left) return;  // no room even for the marks
  char text[48];
  if (!marks.input.empty()) {
    if (brief) std::snprintf(text, sizeof text, "%zu", marks.input.size());
    else std::snprintf(text, sizeof text, "%s", input_words);
    x -= ImGui::CalcTextSize(text).x;
    dl->AddText(ImVec2(x, text_y), dim, text);
    x -= 7;
    dl->AddRectFilled(ImVec2(x, y + h * 0.5f - 5), ImVec2(x + 3, y + h * 0.5f + 5), kInputFlag);
    x -= 14;
  }
  if (!marks.matching.empty()) {
    if (brief) std::snprintf(text, sizeof text, "%zu", marks.matching.size());
    else std::snprintf(text, sizeof text, "%s", matching_words);
    x -= ImGui::CalcTextSize(text).x;
    dl->AddText(ImVec2(x, text_y), dim, text);
    x -= box + 4;
    dl->AddRectFilled(ImVec2(x, y + h * 0.5f - 4), ImVec2(x + box, y + h * 0.5f + 1), kMatchingFlag);
  }
}

}  // namespace

void TimelineView::draw(const ViewSnapshot& shown, EditSink& edits) {
  const PipelineSnapshot* snap = shown.pipeline;
  const int first = shown.first_frame, last = shown.last_frame;
  const int frame = shown.frame;

  // Transport row.
  if (iconButton("##first", 0)) edits.seekFrame(first);
  ImGui::SameLine(0, 2);
  if (iconButton("##prev", 1)) edits.seekFrame(frame - 1);
  ImGui::SameLine(0, 2);
  if (iconButton("##play", shown.playing ? 3 : 2, shown.playing)) edits.setPlaying(!shown.playing);
  ImGui::SameLine(0, 2);
  if (iconButton("##next", 4)) edits.seekFrame(frame + 1);
  ImGui::SameLine(0, 2);
  if (iconButton("##last", 5)) edits.seekFrame(last);
  ImGui::SameLine(0, 12);
  ImGui::SetNextItemWidth(90);
  int typed = frame;
  if (ImGui::InputInt("##frame", &typed, 1, 10)) edits.seekFrame(typed);
  ImGui::SameLine();
  if (snap) {
    ImGui::TextColored(theme::kTextDim, "%d - %d   file %lld   %.0f fps", first, last,
                       snap->masks->source_first_frame + frame, shown.shape->fps);
  } else {
    ImGui::TextColored(theme::kTextDim, "no sequence");
  }
  ImGui::SameLine(0, 20);
  if (ImGui::Button("Key +")) edits.addKeyframeHere();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Add a keyframe at this frame (K)");
  ImGui::SameLine(0, 4);
  if (ImGui::Button("Key -")) edits.deleteKeyframeHere();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Delete the keyframe at this frame and its pins (Shift+K)");
  ImGui::SameLine(0, 4);
  ripplePanel(shown, edits);
  int worst = -1;
  if (snap) {
    long long worst_error = -1;
    for (const FrameMetrics& m : snap->metrics.frames)
      if (m.error_pixels_cleaned > worst_error) { worst_error = m.error_pixels_cleaned; worst = m.frame; }
  }
  ImGui::SameLine(0, 20);
  if (ImGui::Button("Worst frame") && worst >= 0) edits.seekFrame(worst);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Jump to the frame with the largest shape-vs-mask error");
  if (snap && shown.shape->vertexCount() > 0) {
    ImGui::SameLine(0, 20);
    const std::size_t chosen = shown.key_selection->size();
    std::string readout = keyReadout(*shown.shape, frame);
    if (chosen > 0) readout += "   " + std::to_string(chosen) + " selected";
    ImGui::TextColored(theme::kTextDim, "%s", readout.c_str());
  }
  const FlagMarks marks = snap ? collectFlags(shown) : FlagMarks{};
  if (snap) {
    const float row_y = ImGui::GetItemRectMin().y, row_h = ImGui::GetItemRectSize().y;
    flagLegend(ImGui::GetWindowDrawList(), marks, ImGui::GetItemRectMax().x + 16,
               ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x - 8, row_y, row_h);
  }

  // Tracks.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float u = shown.ui_scale, label_w = 84.0f * u;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float ruler_h = 18 * u, key_h = 18 * u, ripple_h = 13 * u, sel_h = 17 * u, flag_h = 15 * u, scroll_h = 7 * u;
  const float curve_h = std::max(20.0f, avail.y - ruler_h - key_h - ripple_h - sel_h - flag_h - scroll_h - 8);
  const ImVec2 track_min(origin.x + label_w, origin.y);
  const ImVec2 track_max(origin.x + avail.x - 8, origin.y + avail.y - scroll_h - 4);
  dl->AddRectFilled(ImVec2(origin.x, origin.y), ImVec2(origin.x + avail.x, origin.y + avail.y),
                    IM_COL32(26, 27, 30, 255), 3.0f);
  ImGui::InvisibleButton("tracks", avail, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                              ImGuiButtonFlags_MouseButtonMiddle);
  hovered = ImGui::IsWindowHovered();
  if (!snap || last < first) return;
  const bool activated = ImGui::IsItemActivated();
  track_x0 = track_min.x;
  track_x1 = track_max.x;
  zoomAndPan(first, last);
  track_first = first;
  track_last = last;
  contextMenu(shown, edits);
  const float width = track_max.x - track_min.x;
  const float per_frame = width / static_cast<float>(view_last - view_first);
  auto xOf = [&](double f) { return this->xOf(f); };
  const float my = ImGui::GetIO().MousePos.y;
  const float keys_top = origin.y + ruler_h, scroll_top = track_max.y + 2;
  if (activated && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    scrollbar_dragging = my >= scroll_top;
    scrubbing = my < keys_top || my >= keys_top + key_h + ripple_h;
    scrubbing = scrubbing && !scrollbar_dragging;
  }
  if (scrubbing && ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    const float mx = ImGui::GetIO().MousePos.x;
    edits.seekFrame(static_cast<int>(std::lround(frameAt(std::clamp(mx, track_min.x, track_max.x)))));
  } else {
    scrubbing = false;
  }

  float y = origin.y;
  const ImU32 dim = ImGui::GetColorU32(theme::kTextDim);
  auto label = [&](const char* text, float row_y, float row_h) {
    dl->AddText(ImVec2(origin.x + 8, row_y + (row_h - ImGui::GetFontSize()) * 0.5f), dim, text);
  };
  dl->PushClipRect(ImVec2(track_min.x - 7, origin.y), ImVec2(track_max.x + 7, origin.y + avail.y), true);
  // Ruler: a tick per frame when there is room, labels every `step` frames.
  int step = 1;
  for (int s : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000})
    if (per_frame * s >= 42.0f) { step = s; break; }
  const int shown_first = std::max(first, static_cast<int>(std::floor(view_first)));
  const int shown_last = std::min(last, static_cast<int>(std::ceil(view_last)));
  for (int f = shown_first; f <= shown_last; ++f) {
    const float x = xOf(f);
    const bool major = (f - first) % step == 0;
    if (per_frame >= 4.0f || major)
      dl->AddLine(ImVec2(x, y + ruler_h - (major ? 7 : 3)), ImVec2(x, y + ruler_h), IM_COL32(90, 92, 98, 255));
    if (major) {
      char t[16];
      std::snprintf(t, sizeof t, "%d", f);
      dl->AddText(ImVec2(x + 2, y), dim, t);
    }
  }
  y += ruler_h;
  dl->AddLine(ImVec2(track_min.x, y), ImVec2(track_max.x, y), IM_COL32(50, 52, 56, 255));

  // Keyframes (pipeline keys, hand-added keys, pinned frames, the selected ones).
  keys_y = y + key_h * 0.5f;
  const AnimatedShape& shape = *shown.shape;
  const ShapeEdits& shape_edits = *shown.edits;
  // Outside the selected shape's lifetime the key rows are dimmed.
  if (shape.vertexCount() > 0 && (shape.first_frame > first || shape.last_frame < last)) {
    const ImU32 outside = IM_COL32(0, 0, 0, 90);
    const float y1 = y + key_h + ripple_h + sel_h;
    if (shape.first_frame > first) dl->AddRectFilled(ImVec2(track_min.x, y), ImVec2(xOf(shape.first_frame - 0.5), y1), outside);
    if (shape.last_frame < last) dl->AddRectFilled(ImVec2(xOf(shape.last_frame + 0.5), y), ImVec2(track_max.x, y1), outside);
  }
  rippleRow(shown, edits, dl, y, y + key_h, ripple_h, activated);
  keyRow(shown, edits, dl, y, key_h, activated);
  y += key_h + ripple_h;
  // Selected points: their own pins.
  const std::set<int>& selection = *shown.selection;
  for (const Pin& p : shape_edits.pins) {
    if (p.orphaned || !shown.part) continue;
    const int point = shownPointOf(shown.part->result, shape_edits, controlPointOf(shown.part->result, p.vertex));
    if (point >= 0 && selection.count(point)) {
      const ImVec2 c(xOf(p.frame), y + sel_h * 0.5f);
      dl->AddCircleFilled(c, per_frame < 8.0f ? 2.0f : 3.5f, theme::kSelected, 8);
    }
  }
  y += sel_h;
  // Flags: frame pairs whose matching stands out (between frames) and input warnings (on frames).
  for (int f : marks.matching) {
    const float x0 = xOf(f), x1 = xOf(f + 1);
    dl->AddRectFilled(ImVec2(x0 + 1, y + 2), ImVec2(std::max(x0 + 2, x1 - 1), y + flag_h * 0.5f), kMatchingFlag);
  }
  for (int f : marks.input) {
    const float x = xOf(f);
    dl->AddRectFilled(ImVec2(x - 1.5f, y + flag_h * 0.5f + 1), ImVec2(x + 1.5f, y + flag_h), kInputFlag);
  }
  dl->PopClipRect();
  label("Keys", y - key_h - ripple_h - sel_h, key_h);
  label("Ripple", y - ripple_h - sel_h, ripple_h);
  label("Selection", y - sel_h, sel_h);
  label("Flags", y, flag_h);
  y += flag_h + 2;
  // Error curve: pixels differing from the cleaned mask, per frame.
  label("Error", y, curve_h);
  dl->PushClipRect(ImVec2(track_min.x - 4, origin.y), ImVec2(track_max.x + 4, origin.y + avail.y), true);
  const auto& frames = snap->metrics.frames;
  long long max_error = 1;
  for (const FrameMetrics& m : frames) max_error = std::max(max_error, m.error_pixels_cleaned);
  const float base = y + curve_h - 2;
  if (!frames.empty()) {
    std::vector<ImVec2> line;
    for (const FrameMetrics& m : frames)
      line.push_back(ImVec2(xOf(m.frame), base - (curve_h - 8) * static_cast<float>(m.error_pixels_cleaned) /
                                                      static_cast<float>(max_error)));
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      dl->AddQuadFilled(ImVec2(line[i].x, base), line[i], line[i + 1], ImVec2(line[i + 1].x, base),
                        IM_COL32(100, 150, 220, 60));
    dl->AddPolyline(line.data(), static_cast<int>(line.size()), IM_COL32(120, 170, 240, 255), 0, 1.5f);
    if (worst >= 0) {
      const auto& w = frames[worst - first];
      const ImVec2 p(xOf(worst), base - (curve_h - 8) * static_cast<float>(w.error_pixels_cleaned) / max_error);
      dl->AddCircleFilled(p, 3.5f, IM_COL32(240, 90, 80, 255), 10);
    }
    char t[48];
    std::snprintf(t, sizeof t, "max %lld px", max_error);
    dl->AddText(ImVec2(track_max.x - ImGui::CalcTextSize(t).x - 4, y + 2), dim, t);
  }
  // Playhead across every track.
  const float px = xOf(frame);
  dl->AddLine(ImVec2(px, origin.y), ImVec2(px, track_max.y), ImGui::GetColorU32(theme::kAccent), 1.5f);
  dl->AddTriangleFilled(ImVec2(px - 5, origin.y), ImVec2(px + 5, origin.y), ImVec2(px, origin.y + 7),
                        ImGui::GetColorU32(theme::kAccent));
  dl->PopClipRect();
  // Scrollbar: the frames in view within the sequence.
  const float full = static_cast<float>(std::max(1, last - first));
  const float t0 = static_cast<float>(view_first - first) / full, t1 = static_cast<float>(view_last - first) / full;
  dl->AddRectFilled(ImVec2(track_min.x, scroll_top), ImVec2(track_max.x, scroll_top + scroll_h),
                    IM_COL32(38, 40, 44, 255), 3.0f);
  dl->AddRectFilled(ImVec2(track_min.x + t0 * width, scroll_top), ImVec2(track_min.x + t1 * width, scroll_top + scroll_h),
                    scrollbar_dragging ? IM_COL32(130, 134, 142, 255) : IM_COL32(92, 96, 104, 255), 3.0f);
}

}  // namespace tutrace::app
