// The parameter panel: the table's everyday rows as sliders under their stage, the
// rest folded in an Advanced section, each named for what it does (the table's label)
// with the paper's symbol and the key in its tooltip.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor/error_figures.h"
#include "editor/pipeline_worker.h"
#include "editor/theme.h"
#include "editor/views.h"
#include "tutrace/parameters.h"

namespace tutrace::app {

namespace {

// Pruning parameters re-run live while dragging; upstream ones on release.
bool rerunsLive(const Parameter& row) { return row.stage >= Stage::PruneSpatial; }

// The row's value widget: a slider over its slider range (Ctrl+click types a value
// anywhere in the accepted range; NaN and infinities are ignored), a typed number when
// it has no slider range, a combo for a choice, a checkbox for a switch. Each drag or
// typed edit is one undo entry.
void valueWidget(EditSink& editor, PipelineParams& params, const Parameter& row) {
  const double before = row.field.get(params);
  double value = before;
  bool changed = false, done = false;
  if (row.type == ParameterType::Choice) {
    const int index = static_cast<int>(before);
    if (ImGui::BeginCombo("##v", formatParameterValue(row, before).c_str())) {
      for (int i = 0; i < static_cast<int>(row.choices.size()); ++i) {
        if (ImGui::Selectable(row.choices[static_cast<std::size_t>(i)].name, i == index) && i != index)
          value = i, changed = done = true;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", row.choices[static_cast<std::size_t>(i)].help);
      }
      ImGui::EndCombo();
    }
  } else if (row.type == ParameterType::Switch) {
    bool on = before != 0.0;
    if (ImGui::Checkbox("##v", &on)) value = on ? 1.0 : 0.0, changed = done = true;
  } else if (row.slider.shown) {
    const bool narrower = row.slider.min != 0.0 || row.slider.max != 0.0;
    const double lo = narrower ? row.slider.min : row.min, hi = narrower ? row.slider.max : row.max;
    if (row.type == ParameterType::Integer) {
      int v = static_cast<int>(before);
      const int v_lo = static_cast<int>(lo), v_hi = static_cast<int>(hi);
      changed = ImGui::SliderScalar("##v", ImGuiDataType_S32, &v, &v_lo, &v_hi, row.slider.format);
      value = v;
    } else {
      changed = ImGui::SliderScalar("##v", ImGuiDataType_Double, &value, &lo, &hi, row.slider.format);
    }
  } else {
    const bool integer = row.type == ParameterType::Integer;
    changed = ImGui::InputDouble("##v", &value, 0.0, 0.0, integer ? "%.0f" : "%.4g");
    if (integer) value = std::round(value);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", parameterTooltip(row).c_str());
  if (changed && std::isfinite(value)) {
    row.field.set(params, row.type == ParameterType::Real || row.type == ParameterType::Integer
                              ? std::clamp(value, row.min, row.max)
                              : value);
    editor.parametersChanged(rerunsLive(row));
  } else if (changed) {
    row.field.set(params, before);
  }
  if (done || ImGui::IsItemDeactivatedAfterEdit()) editor.commit();
}

void parameterRow(EditSink& editor, PipelineParams& params, const Parameter& row, float label_width) {
  ImGui::PushID(row.key);
  ImGui::AlignTextToFramePadding();
  const std::string label = parameterLabel(row);
  ImGui::TextUnformatted(label.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", parameterTooltip(row).c_str());
  ImGui::SameLine(label_width);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  valueWidget(editor, params, row);
  ImGui::PopID();
}

// Everyday rows: a slider, not marked advanced.
bool everyday(const Parameter& row) { return row.slider.shown && !row.advanced; }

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
  struct Section {
    const char* title;
    Stage badge;  // the stage whose state the title shows
    Stage first, last;
  };
  static constexpr Section kSections[] = {{"OUTLINE", Stage::Contour, Stage::Contour, Stage::Contour},
                                          {"MATCHING", Stage::Match, Stage::Match, Stage::Match},
                                          {"UNTANGLING", Stage::Untangle, Stage::Untangle, Stage::Untangle},
                                          {"POINTS", Stage::PruneSpatial, Stage::PruneSpatial, Stage::Track},
                                          {"CURVES", Stage::Curve, Stage::Curve, Stage::Curve},
                                          {"KEYFRAMES", Stage::PruneTemporal, Stage::PruneTemporal,
                                           Stage::PruneTemporal}};
  // The label column as wide as the longest label, within 55 % of the panel.
  float label_width = 96.0f;
  for (const Parameter& row : parameterTable())
    label_width = std::max(label_width, ImGui::CalcTextSize(parameterLabel(row).c_str()).x + 12.0f);
  label_width = std::min(label_width, 0.55f * ImGui::GetContentRegionAvail().x);
  bool first = true;
  for (const Section& section : kSections) {
    bool started = false;
    for (const Parameter& row : parameterTable()) {
      if (!everyday(row) || row.stage < section.first || row.stage > section.last) continue;
      if (row.stage == Stage::Curve && p.curve.kind != CurveKind::Bezier) continue;  // a polygon has no curve to tune
      if (!started) {
        if (!first) ImGui::Spacing();
        header(section.title, section.badge);
        started = true;
        first = false;
      }
      parameterRow(editor, p, row, label_width);
    }
    // Edits hold the keys: the key parameters apply inside edited spans only until the
    // artist asks for the whole shot again.
    if (section.first == Stage::PruneTemporal && started && shown.edits && !shown.edits->held_keyframes.empty()) {
      ImGui::TextColored(theme::kTextDim, "Keys held by your edits");
      ImGui::SameLine();
      if (ImGui::SmallButton("Re-key Whole Shot")) editor.rekeyWholeShot();
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Key the whole shot again with these parameters, keeping your edits");
    }
  }
  ImGui::Spacing();
  if (ImGui::CollapsingHeader("Advanced")) {
    for (const Parameter& row : parameterTable())
      if (!everyday(row)) parameterRow(editor, p, row, label_width);
  }
  if (snap) {
    const AnimatedShape& s = *shown.shape;
    ImGui::TextColored(theme::kTextDim, "%d points  x  %d keys  =  %d control points", s.vertexCount(),
                       s.keyframeCount(), s.vertexCount() * s.keyframeCount());
    const std::string error = errorText(errorFigures(*snap, shown.figures, shown.selected_shape));
    ImGui::TextColored(theme::kTextDim, "%s   crossing frames %d", error.c_str(), snap->metrics.crossing_frames);
  }
}

}  // namespace tutrace::app
