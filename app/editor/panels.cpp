// Side panels: parameters, layers with legend, diagnostics, complex debugger.
#include "editor/views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor/document.h"
#include "editor/edit_model.h"
#include "editor/pipeline_worker.h"
#include "editor/theme.h"
#include "tutrace/parameters.h"

namespace tutrace::app {

namespace {

// One parameter row of the table: label with unit, slider (Ctrl+click types a value
// anywhere in the accepted range; NaN and infinities are ignored), tooltip. Pruning
// parameters re-run live while dragging; upstream ones on release. Each drag or typed
// edit is one undo entry.
void parameterRow(EditSink& editor, PipelineParams& params, const Parameter& row, float label_width, float unit_width) {
  ImGui::PushID(row.key);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(row.key);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", row.help);
  ImGui::SameLine(label_width);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - unit_width);
  const bool narrower = row.slider.min != 0.0 || row.slider.max != 0.0;
  const double lo = narrower ? row.slider.min : row.min, hi = narrower ? row.slider.max : row.max;
  const double before = row.field.get(params);
  double value = before;
  bool changed = false;
  if (row.type == ParameterType::Integer) {
    int v = static_cast<int>(before);
    const int v_lo = static_cast<int>(lo), v_hi = static_cast<int>(hi);
    changed = ImGui::SliderScalar("##v", ImGuiDataType_S32, &v, &v_lo, &v_hi, row.slider.format);
    value = v;
  } else {
    changed = ImGui::SliderScalar("##v", ImGuiDataType_Double, &value, &lo, &hi, row.slider.format);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\nCtrl+click to type a value: %s", row.help, describeRange(valueRange(row)).c_str());
  if (changed && std::isfinite(value)) {
    row.field.set(params, std::clamp(value, row.min, row.max));
    editor.parametersChanged(row.stage >= Stage::PruneSpatial);
  } else if (changed) {
    row.field.set(params, before);
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) editor.commit();
  ImGui::SameLine();
  ImGui::TextColored(theme::kTextDim, "%s", row.unit);
  ImGui::PopID();
}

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

}  // namespace

void ParameterPanel::draw(const ViewSnapshot& shown, EditSink& editor) {
  PipelineParams& p = editor.liveParameters();
  const PipelineSnapshot* snap = shown.pipeline;
  // Section title with the stage's state from the last run: cached on every shape, or
  // the time all shapes spent in it.
  auto header = [&](const char* title, Stage s) {
    ImGui::TextColored(theme::kTextDim, "%s", title);
    if (snap) {
      const int i = static_cast<int>(s);
      bool cached = true;
      double seconds = 0.0;
      for (const SnapshotShape& shape : snap->shapes) {
        cached &= shape.result.stage_cached[i];
        seconds += shape.result.stage_seconds[i];
      }
      char badge[32];
      if (cached) std::snprintf(badge, sizeof badge, "cached");
      else if (shown.screenshot_mode) std::snprintf(badge, sizeof badge, "ran");
      else std::snprintf(badge, sizeof badge, "%.2f s", seconds);
      ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(badge).x);
      ImGui::TextColored(theme::kTextDim, "%s", badge);
    }
    ImGui::Separator();
  };
  // The table's rows with a slider, by stage; a section without any is not drawn.
  struct Section {
    const char* title;
    Stage badge;  // the stage whose state the title shows
    Stage first, last;
  };
  static constexpr Section kSections[] = {{"DENSE CONTOUR", Stage::Contour, Stage::Contour, Stage::Contour},
                                          {"MATCHING", Stage::Match, Stage::Match, Stage::Match},
                                          {"UNTANGLING", Stage::Untangle, Stage::Untangle, Stage::Untangle},
                                          {"SPATIAL PRUNING", Stage::PruneSpatial, Stage::PruneSpatial, Stage::Track},
                                          {"CURVES", Stage::Curve, Stage::Curve, Stage::Curve},
                                          {"TEMPORAL PRUNING", Stage::PruneTemporal, Stage::PruneTemporal,
                                           Stage::PruneTemporal}};
  // Columns as wide as the longest key and unit.
  float label_width = 96.0f, unit_width = 46.0f;
  for (const Parameter& row : parameterTable()) {
    if (!row.slider.shown) continue;
    label_width = std::max(label_width, ImGui::CalcTextSize(row.key).x + 16.0f);
    unit_width = std::max(unit_width, ImGui::CalcTextSize(row.unit).x + 12.0f);
  }
  bool first = true;
  for (const Section& section : kSections) {
    bool started = false;
    for (const Parameter& row : parameterTable()) {
      if (!row.slider.shown || row.stage < section.first || row.stage > section.last) continue;
      if (row.stage == Stage::Curve && p.curve.kind != CurveKind::Bezier) continue;  // a polygon has no curve to tune
      if (!started) {
        if (!first) ImGui::Spacing();
        header(section.title, section.badge);
        started = true;
        first = false;
      }
      parameterRow(editor, p, row, label_width, unit_width);
    }
  }
  if (snap) {
    ImGui::Spacing();
    const AnimatedShape& s = *shown.shape;
    ImGui::TextColored(theme::kTextDim, "%d points  x  %d keys  =  %d control points", s.vertexCount(),
                       s.keyframeCount(), s.vertexCount() * s.keyframeCount());
    ImGui::TextColored(theme::kTextDim, "error %.2f e-4   crossing frames %d", snap->metrics.error_cleaned_e4,
                       snap->metrics.crossing_frames);
  }
}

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
  changed |= ImGui::Checkbox("Dense contour  (D)", &l.contour);
  changed |= ImGui::Checkbox("Tutrace complex  (C)", &l.complex);
  changed |= ImGui::Checkbox("Trajectories  (T)", &l.trajectories);
  if (l.trajectories) changed |= framesSlider("##trajectory_frames", &l.trajectory_frames, 1, "+-%d frames");
  changed |= ImGui::Checkbox("Animated shape", &l.shape);
  changed |= ImGui::Checkbox("Onion skin  (O)", &l.onion);
  if (l.onion) {
    changed |= framesSlider("##onion_before", &l.onion_before, 0, "%d before");
    changed |= framesSlider("##onion_after", &l.onion_after, 0, "%d after");
  }
  changed |= ImGui::Checkbox("QC: shape vs mask  (Q)", &l.qc);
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
  }
  if (l.complex) {
    legendSwatch(theme::kFrameColors[0]); ImGui::TextUnformatted("key cycle, previous frame");
    legendSwatch(theme::kFrameColors[1]); ImGui::TextUnformatted("key cycle, this frame");
    legendSwatch(theme::kFrameColors[2]); ImGui::TextUnformatted("key cycle, next frame");
    legendSwatch(theme::kTemporalEdge, false); ImGui::TextUnformatted("temporal edges");
  }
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
      std::vector<int> worst_edge;
      double worst = -1.0;
      for (const FrameEdgeDistance& e : m.edge.frames)
        if (e.distance.max > worst) {
          worst = e.distance.max;
          worst_edge = {e.frame};
        }
      std::snprintf(text, sizeof text, "Edge distance to the masks: mean %.2f px, p99 %.2f, max %.2f", m.edge.shot.mean,
                    m.edge.shot.p99, m.edge.shot.max);
      line(Severity::Info, text, worst_edge);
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

void ComplexDebugger::draw(const ViewSnapshot& shown, EditSink& edits) {
  const SnapshotShape* part = shown.part;  // the selected shape's
  if (!part || !part->result.complex || !part->result.untangled) return;
  const PipelineResult& result = part->result;
  const TutraceComplex& cx = *result.complex;
  const AnimatedCycle& cycle = result.untangled->cycle;
  const KeyVertexPick& picked = shown.picked;
  const std::set<int>& selection = *shown.selection;
  const int first = part->masks->first_frame;
  const int f = shown.frame - first;
  if (f >= 0 && f < cx.frameCount())
    ImGui::TextColored(theme::kTextDim, "Frame %d: %d key vertices, %d animated vertices", shown.frame,
                       cx.cycleSize(f), cycle.vertexCount());
  else
    ImGui::TextColored(theme::kTextDim, "Frame %d: outside the shape's frames %d - %d", shown.frame, first,
                       part->masks->lastFrame());
  if (!shown.layers.complex) {
    ImGui::TextWrapped("Turn on the complex layer (C) and click a key vertex in the viewer.");
    if (ImGui::Button("Show complex")) {
      LayerToggles layers = shown.layers;
      layers.complex = true;
      edits.setLayers(layers);
    }
  }
  if (picked.frame < 0 || picked.frame >= cx.frameCount() || picked.key >= cx.cycleSize(picked.frame)) {
    ImGui::TextColored(theme::kTextDim, "No key vertex picked.");
  } else {
    const int pf = picked.frame, pk = picked.key;
    const Vec2 pos = cx.key_cycles[pf][pk];
    ImGui::Separator();
    ImGui::Text("Key vertex %d of frame %d", pk, pf + first);
    ImGui::TextColored(theme::kTextDim, "at (%.1f, %.1f)", pos.x, pos.y);
    if (pf + first != shown.frame && ImGui::SmallButton("Go to its frame")) edits.seekFrame(pf + first);
    if (ImGui::BeginTable("edges", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
      ImGui::TableSetupColumn("direction");
      ImGui::TableSetupColumn("frame");
      ImGui::TableSetupColumn("key vertex");
      ImGui::TableHeadersRow();
      if (pf > 0)
        for (const TemporalEdge& e : cx.temporal[pf - 1])
          if (e.to == pk) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn(); ImGui::TextUnformatted("from");
            ImGui::TableNextColumn(); ImGui::Text("%d", pf - 1 + first);
            ImGui::TableNextColumn(); ImGui::Text("%d", e.from);
          }
      if (pf + 1 < cx.frameCount())
        for (auto* e = cx.outBegin(pf, pk); e != cx.outEnd(pf, pk); ++e) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn(); ImGui::TextUnformatted("to");
          ImGui::TableNextColumn(); ImGui::Text("%d", pf + 1 + first);
          ImGui::TableNextColumn(); ImGui::Text("%d", e->to);
        }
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
      if (ImGui::Selectable(label, point >= 0 && selection.count(point) > 0) && point >= 0) edits.select({point});
      ImGui::PopID();
    }
    if (through == 0) ImGui::TextColored(theme::kWarning, "none: this key vertex is skipped by the animated cycle");
  }
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextUnformatted("Frame pairs not one-to-one");
  const std::vector<int> counts = nonOneToOneCounts(cx);
  if (ImGui::BeginTable("pairs", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                        ImVec2(0, std::max(60.0f, ImGui::GetContentRegionAvail().y)))) {
    ImGui::TableSetupColumn("frames");
    ImGui::TableSetupColumn("vertices");
    ImGui::TableHeadersRow();
    for (std::size_t g = 0; g < counts.size(); ++g) {
      if (counts[g] == 0) continue;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      char label[32];
      std::snprintf(label, sizeof label, "%d -> %d", first + static_cast<int>(g), first + static_cast<int>(g) + 1);
      if (ImGui::Selectable(label, shown.frame == first + static_cast<int>(g), ImGuiSelectableFlags_SpanAllColumns))
        edits.seekFrame(first + static_cast<int>(g));
      ImGui::TableNextColumn();
      ImGui::Text("%d", counts[g]);
    }
    ImGui::EndTable();
  }
}

}  // namespace tutrace::app
