// Side panels: layers with legend, and diagnostics.
#include "editor/views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor/document.h"
#include "editor/edit_model.h"
#include "editor/error_figures.h"
#include "editor/pipeline_worker.h"
#include "editor/shortcuts.h"
#include "editor/theme.h"
#include "editor/viewport_draw.h"
#include "tutrace/parameters.h"

namespace tutrace::app {

namespace {

void sectionTitle(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, theme::kTextDim);
  ImGui::TextUnformatted(text);
  ImGui::PopStyleColor();
  ImGui::Separator();
}

void legendSwatch(ImU32 color, bool square = true) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (square) dl->AddRectFilled(ImVec2(p.x, p.y + 3), ImVec2(p.x + h - 4, p.y + h - 1), color, 2.0f);
  else dl->AddLine(ImVec2(p.x, p.y + h * 0.5f + 1), ImVec2(p.x + h - 4, p.y + h * 0.5f + 1), color, 2.0f);
  ImGui::Dummy(ImVec2(h - 2, h));
  ImGui::SameLine();
}

ImU32 toU32(const ImVec4& c) { return ImGui::ColorConvertFloat4ToU32(c); }

// A glyph of the viewer's debugging marks, in the legend's column.
template <class Glyph>
void legendGlyph(Glyph glyph) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  glyph(ImGui::GetWindowDrawList(), ImVec2(p.x + (h - 4) * 0.5f, p.y + h * 0.5f + 1), h * 0.36f);
  ImGui::Dummy(ImVec2(h - 2, h));
  ImGui::SameLine();
}
void legendMark(MarkKind kind) {
  legendGlyph([kind](ImDrawList* dl, ImVec2 c, float r) { drawMark(dl, c, kind, r); });
}
void legendCrossing() { legendGlyph(&drawCrossingMark); }

}  // namespace

namespace {

// The matte's style; Automatic says what it gives now.
bool matteStyleCombo(const ViewSnapshot& shown, LayerToggles& l) {
  const bool outline = shown.plate_loaded && l.plate;
  const char* automatic = outline ? "Matte: auto (outline over the plate)" : "Matte: auto (overlay)";
  const char* names[] = {automatic, "Matte: overlay", "Matte: outline"};
  int style = static_cast<int>(l.matte);
  ImGui::SetNextItemWidth(-1);
  if (!ImGui::Combo("##matte_style", &style, names, 3)) return false;
  l.matte = static_cast<MatteStyle>(style);
  return true;
}

bool framesSlider(const char* id, int* frames, int least, const char* format) {
  ImGui::Indent(28);
  ImGui::SetNextItemWidth(-1);
  const bool changed = ImGui::SliderInt(id, frames, least, 50, format);
  ImGui::Unindent(28);
  return changed;
}

}  // namespace

void LayersPanel::draw(const ViewSnapshot& shown, EditSink& edits) {
  // The widgets edit copies, sent back as one edit when one changed.
  LayerToggles l = shown.layers;
  CompositeSettings c = shown.composite;
  bool changed = ImGui::Checkbox("Mask", &l.mask);
  ImGui::SameLine(110);
  ImGui::SetNextItemWidth(-1);
  changed |= ImGui::SliderFloat("##mask_opacity", &c.mask_opacity, 0.0f, 1.0f, "opacity %.2f");
  changed |= matteStyleCombo(shown, l);
  // Without a plate its row is off and disabled: it shows what is drawn.
  ImGui::BeginDisabled(!shown.plate_loaded);
  bool plate = l.plate && shown.plate_loaded;
  if (ImGui::Checkbox("Plate", &plate)) l.plate = plate, changed = true;
  if (!shown.plate_loaded && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("No plate loaded (File > Load Plate)");
  ImGui::SameLine(110);
  ImGui::SetNextItemWidth(-1);
  changed |= ImGui::SliderFloat("##plate_opacity", &c.plate_opacity, 0.0f, 1.0f, "opacity %.2f");
  ImGui::EndDisabled();
  // Two columns, each toggle with its key from the shortcut table.
  auto toggle = [&](const char* name, const char* shortcut, bool* on, bool right) {
    if (right) ImGui::SameLine(0.5f * ImGui::GetContentRegionAvail().x + ImGui::GetStyle().ItemSpacing.x);
    const std::string keys = shortcut ? shortcutKeys(shortcut) : "";
    changed |= ImGui::Checkbox(name, on);
    if (!keys.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", keys.c_str());
  };
  toggle("Animated shape", nullptr, &l.shape, false);
  toggle("Point numbers", "point_numbers", &l.point_numbers, true);
  toggle("Dense contour", "contour", &l.contour, false);
  toggle("Complex", "complex", &l.complex, true);
  toggle("Trajectories", "trajectories", &l.trajectories, false);
  toggle("Onion skin", "onion", &l.onion, true);
  toggle("QC: shape vs mask", "qc", &l.qc, false);
  if (l.trajectories) changed |= framesSlider("##trajectory_frames", &l.trajectory_frames, 1, "trajectories +-%d frames");
  if (l.onion) {
    changed |= framesSlider("##onion_before", &l.onion_before, 0, "onion: %d before");
    changed |= framesSlider("##onion_after", &l.onion_after, 0, "onion: %d after");
  }
  if (changed) {
    edits.setLayers(l);
    edits.setComposite(c);
  }
  ImGui::Spacing();
  sectionTitle("LEGEND");
  legendSwatch(toU32(c.mask_color)); ImGui::TextUnformatted("mask (cleaned)");
  legendSwatch(toU32(c.cleaned_color)); ImGui::TextUnformatted("raw pixels the cleaning dropped");
  legendSwatch(theme::kShapeLine, false); ImGui::TextUnformatted("animated shape");
  legendSwatch(theme::kKeyPoint); ImGui::TextUnformatted("point on a keyframe (circle: in-between)");
  legendSwatch(theme::kPinned); ImGui::TextUnformatted("pinned point");
  legendSwatch(theme::kSelected); ImGui::TextUnformatted("selected");
  if (l.qc) {
    legendSwatch(toU32(c.added_color)); ImGui::TextUnformatted("QC: shape adds (not in the mask)");
    legendSwatch(toU32(c.missed_color)); ImGui::TextUnformatted("QC: shape misses (mask only)");
    if (shown.pipeline) {
      const ErrorFigures here = errorFigures(*shown.pipeline, shown.figures, shown.selected_shape, shown.frame);
      const ErrorFigures shot = errorFigures(*shown.pipeline, shown.figures, shown.selected_shape);
      ImGui::TextColored(theme::kTextDim, "QC error, shot: %s", errorText(shot).c_str());
      if (here.edge_measured)
        ImGui::TextColored(theme::kTextDim, "this frame: edge %.2f px mean, %.2f px worst", here.edge_mean,
                           here.edge_worst);
    }
  }
  if (l.complex) {
    legendSwatch(theme::kFrameColors[0]); ImGui::TextUnformatted("key cycle, previous frame");
    legendSwatch(theme::kFrameColors[1]); ImGui::TextUnformatted("key cycle, this frame");
    legendSwatch(theme::kFrameColors[2]); ImGui::TextUnformatted("key cycle, next frame");
    legendSwatch(theme::kTemporalEdge, false); ImGui::TextUnformatted("temporal edges");
    legendMark(MarkKind::Split); ImGui::TextUnformatted("split: a vertex leaves a shared key vertex");
    legendMark(MarkKind::Retired); ImGui::TextUnformatted("retired vertex (where it would stand)");
    legendMark(MarkKind::Repaired); ImGui::TextUnformatted("vertex inserted against a crossing");
  }
  legendCrossing(); ImGui::TextUnformatted("the shape crosses itself here");
  if (l.contour) { legendSwatch(theme::kContour, false); ImGui::TextUnformatted("dense contour"); }
  if (l.trajectories) {
    legendSwatch(theme::kOnionPrev, false); ImGui::TextUnformatted("trajectory: past frames (dot: a frame, large: a key)");
    legendSwatch(theme::kOnionNext, false); ImGui::TextUnformatted("trajectory: next frames");
  }
  if (l.onion) {
    legendSwatch(theme::kOnionPrev, false); ImGui::TextUnformatted("onion: previous frames");
    legendSwatch(theme::kOnionNext, false); ImGui::TextUnformatted("onion: next frames");
  }
}

void DiagnosticsPanel::draw(const ViewSnapshot& shown, EditSink& edits) {
  const PipelineSnapshot* snap = shown.pipeline;
  if (shown.last_error) {
    ImGui::PushTextWrapPos();
    ImGui::TextColored(theme::kError, "%s", shown.last_error->c_str());
    ImGui::PopTextWrapPos();
  }
  if (!snap || !shown.part) return;
  // Orphaned pins first: the artist decides (reattach or delete), never silent.
  const auto& pins = shown.edits->pins;
  int orphans = 0;
  for (std::size_t i = 0; i < pins.size(); ++i) {
    if (!pins[i].orphaned) continue;
    ++orphans;
    ImGui::PushID(static_cast<int>(i));
    ImGui::TextColored(theme::kWarning, "Orphaned pin: frame %d near (%.1f, %.1f)", pins[i].frame, pins[i].anchor.x,
                       pins[i].anchor.y);
    if (ImGui::SmallButton("Go")) edits.seekFrame(pins[i].frame);
    ImGui::SameLine();
    if (ImGui::SmallButton("Reattach")) edits.reattachOrphan(i);
    ImGui::SameLine();
    if (ImGui::SmallButton("Delete")) edits.deletePin(i);
    ImGui::PopID();
  }
  if (orphans) ImGui::Separator();
  if (ImGui::BeginTable("diagnostics", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerH,
                        ImVec2(0, ImGui::GetContentRegionAvail().y))) {
    ImGui::TableSetupColumn("message", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("go", ImGuiTableColumnFlags_WidthFixed, 44);
    int row = 0;
    auto line = [&](Severity severity, const std::string& text, const std::vector<int>& frames) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::PushTextWrapPos();
      const ImVec4 color = severity == Severity::Warning ? theme::kWarning
                           : severity == Severity::Error ? theme::kError
                                                         : ImGui::GetStyleColorVec4(ImGuiCol_Text);
      ImGui::TextColored(color, "%s", text.c_str());
      ImGui::PopTextWrapPos();
      ImGui::TableNextColumn();
      ImGui::PushID(row++);
      if (!frames.empty() && ImGui::SmallButton("Go")) {
        // Cycle through the listed frames on repeated clicks.
        const int frame = shown.frame;
        auto it = std::upper_bound(frames.begin(), frames.end(), frame);
        edits.seekFrame(it == frames.end() ? frames.front() : *it);
      }
      if (!frames.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%zu frame(s); click again for the next", frames.size());
      ImGui::PopID();
    };
    for (const Diagnostic& d : snap->masks->report) line(d.severity, d.message, d.frames);
    if (snap->params.shapes.mode == ShapesMode::Largest)  // what cleaning left out: news for one shape only
      for (const Diagnostic& d : snap->masks->cleaning_report) line(d.severity, d.message, d.frames);
    for (const Diagnostic& d : snap->report) line(d.severity, d.message, d.frames);
    // The rest is the selected shape's.
    const PipelineResult& r = shown.part->result;
    const int first = shown.part->masks->first_frame;
    if (snap->shapes.size() > 1) line(Severity::Info, "Shape: " + shown.shape->name, {});
    char text[256];
    if (r.untangled) {
      std::snprintf(text, sizeof text, "Untangling: %d animated vertices (%d splits, %d retired, %d repaired)",
                    r.untangled->cycle.vertexCount(), r.untangled->splits, r.untangled->retired, r.untangled->repaired);
      line(Severity::Info, text, {});
    }
    if (r.spatial) {
      std::snprintf(text, sizeof text, "Spatial pruning kept %zu of %d (%d shortcuts refused for crossings)",
                    r.spatial->kept.size(), r.untangled ? r.untangled->cycle.vertexCount() : 0,
                    r.spatial->forbidden_for_crossing);
      line(Severity::Info, text, {});
    }
    if (r.curves) {
      const CurveResult& c = *r.curves;
      std::snprintf(text, sizeof text,
                    "Curves: %zu anchors of %zu tracked vertices (%td corners), fitted within %.2f px, "
                    "%d anchors added against crossings",
                    c.anchors.size(), r.spatial ? r.spatial->kept.size() : 0,
                    std::count(c.corner.begin(), c.corner.end(), 1), c.max_fit_error, c.anchors_added);
      line(Severity::Info, text, {});
    }
    if (r.temporal || r.fitted_keys) {
      std::vector<int> added;
      for (int f : r.keysAddedForCrossing()) added.push_back(f + first);
      std::snprintf(text, sizeof text, "Temporal pruning: %zu keys, max deviation %.2f px, %zu added against crossings",
                    r.keyframeIndices().size(), r.maxKeyDeviation(), added.size());
      line(added.empty() ? Severity::Info : Severity::Warning, text, added);
    }
    std::vector<int> crossing;
    for (const FrameMetrics& m : shown.part->metrics.frames)
      if (m.crossings > 0) crossing.push_back(m.frame);
    if (!crossing.empty()) line(Severity::Warning, "The edited shape crosses itself on some frames", crossing);
    if (r.complex) {
      std::vector<int> flagged;
      const std::vector<int> counts = nonOneToOneCounts(*r.complex);
      for (std::size_t g = 0; g < counts.size(); ++g)
        if (counts[g] > 0) flagged.push_back(first + static_cast<int>(g));
      std::snprintf(text, sizeof text, "Matching not one-to-one between %zu frame pairs", flagged.size());
      line(Severity::Info, text, flagged);
    }
    if (!shown.figures || shown.selected_shape >= static_cast<int>(shown.figures->motion.size())) {
      // Published after the shape: the run is on screen before its slow figures.
      line(Severity::Info, shown.computing ? "Edge distance, keys, motion, jumps, half frames: measuring..."
                                           : "Edge distance, keys, motion, jumps, half frames: not measured", {});
    } else {
      const MotionMetrics& m = shown.figures->motion[static_cast<std::size_t>(shown.selected_shape)];
      const ErrorFigures error = errorFigures(*snap, shown.figures, shown.selected_shape);
      std::snprintf(text, sizeof text, "Error: %s (p99 %.2f px)", errorText(error).c_str(), m.edge.shot.p99);
      line(Severity::Info, text, error.worst_frame >= 0 ? std::vector<int>{error.worst_frame} : std::vector<int>{});
      std::snprintf(text, sizeof text, "Keys: K/F %.2f (%d of %d frames), transform keys %d", m.keys.keys_per_frame,
                    m.keys.point_keys, m.keys.frames, m.keys.transform_keys);
      line(Severity::Info, text, {});
      if (m.keys.stacked_points > 0) {
        std::snprintf(text, sizeof text, "Stacked points: %lld pairs of key points closer than %.1f px, on %zu keys",
                      m.keys.stacked_points, kStackedPointPx, m.keys.stacked_frames.size());
        line(Severity::Warning, text, m.keys.stacked_frames);
      }
      std::snprintf(text, sizeof text, "Vertex motion after the rigid motion: slide %.2f px/frame, swim %.2f px/frame",
                    m.motion.slide_px, m.motion.swim_px);
      line(Severity::Info, text, {});
      std::snprintf(text, sizeof text, "Jumps: %lld vertex moves past 2 p99 + 3 px of the boundary's motion, in %zu frame pairs",
                    m.jumps.count, m.jumps.frames.size());
      line(m.jumps.count > 0 ? Severity::Warning : Severity::Info, text, m.jumps.frames);
      const std::vector<int> half_failed = m.half_frames.failedFrames();
      std::snprintf(text, sizeof text, "Half frames: %zu of %d cross, %zu stray from the masks (worst by %.2f px)",
                    m.half_frames.crossing_frames.size(), m.half_frames.measured, m.half_frames.astray_frames.size(),
                    m.half_frames.worst_excess_px);
      line(half_failed.empty() ? Severity::Info : Severity::Warning, text, half_failed);
    }
    ImGui::EndTable();
  }
}

}  // namespace tutrace::app
