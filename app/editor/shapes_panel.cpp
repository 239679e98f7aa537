// The Shapes panel: which parts of the matte become shapes (the `shapes` row of the
// parameter table), and a row per shape of the set, each fill followed by its holes,
// with its visibility, lock, colour, name, role, lifetime, N and K. A click selects the
// shape the single-shape views work on; a double-click or F2 renames it.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "editor/document.h"
#include "editor/pipeline_worker.h"
#include "editor/shape_style.h"
#include "editor/theme.h"
#include "editor/views.h"
#include "tutrace/parameters.h"

namespace tutrace::app {

namespace {

// The set's shapes as listed: each fill, then its holes (a hole with no fill listed last).
std::vector<int> listOrder(const ShapeSet& set) {
  const int count = static_cast<int>(set.shapes.size());
  std::vector<int> order;
  std::vector<char> listed(set.shapes.size(), 0);
  for (int i = 0; i < count; ++i) {
    if (set.shapes[static_cast<std::size_t>(i)].role != ShapeRole::Fill) continue;
    order.push_back(i);
    listed[static_cast<std::size_t>(i)] = 1;
    for (int h = 0; h < count; ++h) {
      const AnimatedShape& hole = set.shapes[static_cast<std::size_t>(h)];
      if (hole.role == ShapeRole::Hole && hole.parent == i && !listed[static_cast<std::size_t>(h)]) {
        order.push_back(h);
        listed[static_cast<std::size_t>(h)] = 1;
      }
    }
  }
  for (int i = 0; i < count; ++i)
    if (!listed[static_cast<std::size_t>(i)]) order.push_back(i);
  return order;
}

// A square of the shape's colour, filled for a fill, an outline for a hole.
void swatch(ImU32 color, bool hole) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 a(p.x, p.y + 3), b(p.x + h - 6, p.y + h - 3);
  if (hole) dl->AddRect(a, b, color, 1.0f, 0, 1.5f);
  else dl->AddRectFilled(a, b, color, 2.0f);
  ImGui::Dummy(ImVec2(h - 4, h));
  ImGui::SameLine(0, 2);
}

void modeCombo(EditSink& edits) {
  const Parameter* row = findParameter("shapes");
  if (!row) return;
  PipelineParams& params = edits.liveParameters();
  const int mode = static_cast<int>(row->field.get(params));
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Shapes of the matte");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", row->help);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (!ImGui::BeginCombo("##shapes_mode", row->choices[static_cast<std::size_t>(mode)].name)) return;
  for (std::size_t k = 0; k < row->choices.size(); ++k) {
    if (ImGui::Selectable(row->choices[k].name, static_cast<int>(k) == mode) && static_cast<int>(k) != mode) {
      row->field.set(params, static_cast<double>(k));
      edits.parametersChanged(false);
      edits.commit();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", row->choices[k].help);
  }
  ImGui::EndCombo();
}

}  // namespace

void ShapesPanel::startRenaming(int shape, const std::string& current) {
  renaming = shape;
  focus_name = true;
  std::snprintf(name, sizeof name, "%s", current.c_str());
}

void ShapesPanel::draw(const ViewSnapshot& shown, EditSink& edits) {
  modeCombo(edits);
  const ShapeSet& set = *shown.set;
  const std::size_t count = set.shapes.size();
  name_at.assign(count, ImVec2(-1, -1));
  show_at.assign(count, ImVec2(-1, -1));
  lock_at.assign(count, ImVec2(-1, -1));
  if (!shown.pipeline || count == 0) {
    ImGui::TextColored(theme::kTextDim, "No shapes yet.");
    return;
  }
  if (renaming >= static_cast<int>(count)) renaming = -1;
  // Asked for once the table is drawn: an edit recomposes the set the rows read.
  enum class Ask { None, Select, Show, Hide, Lock, Unlock, Rename } ask = Ask::None;
  int asked = -1;
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("shapes", 7, flags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("Show");
  ImGui::TableSetupColumn("Lock");
  ImGui::TableSetupColumn("Name", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("Role");
  ImGui::TableSetupColumn("Frames");
  ImGui::TableSetupColumn("N");
  ImGui::TableSetupColumn("K");
  ImGui::TableHeadersRow();
  for (const int i : listOrder(set)) {
    const auto k = static_cast<std::size_t>(i);
    const AnimatedShape& shape = set.shapes[k];
    const ShapeEdits& state = shownEdits(shown, i);
    const bool alive = set.alive(k, shown.frame);  // outside its lifetime it is greyed
    ImGui::PushID(i);
    ImGui::TableNextRow();
    if (!alive) ImGui::PushStyleColor(ImGuiCol_Text, theme::kTextDim);
    // A checkbox column: its box's centre kept in `at`, its change asked as `on` or `off`.
    const auto box = [&](const char* id, bool value, Ask on, Ask off, const char* tip, ImVec2& at) {
      ImGui::TableNextColumn();
      if (ImGui::Checkbox(id, &value)) {
        ask = value ? on : off;
        asked = i;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
      at = itemCentre();
    };
    box("##show", !state.hidden, Ask::Show, Ask::Hide, "Show the shape in the viewer (it is exported either way)",
        show_at[k]);
    box("##lock", state.locked, Ask::Lock, Ask::Unlock, "Lock the shape: no edits of its points or keys", lock_at[k]);
    ImGui::TableNextColumn();
    const bool hole = shape.role == ShapeRole::Hole;
    if (hole) ImGui::Indent(14.0f);
    swatch(shapeColour(set, i), hole);
    if (renaming == i) {
      if (focus_name) ImGui::SetKeyboardFocusHere();
      focus_name = false;
      ImGui::SetNextItemWidth(-1);
      if (ImGui::InputText("##name", name, sizeof name, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
        ask = Ask::Rename;
        asked = i;
        renaming = -1;
      } else if (ImGui::IsItemDeactivated()) {
        renaming = -1;  // Escape or a click elsewhere: the name stays
      }
    } else {
      if (ImGui::Selectable(shape.name.c_str(), i == shown.selected_shape, ImGuiSelectableFlags_AllowDoubleClick)) {
        ask = Ask::Select;
        asked = i;
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) startRenaming(i, shape.name);
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Click to edit this shape; double-click or F2 to rename it");
    }
    name_at[k] = itemCentre();
    if (hole) ImGui::Unindent(14.0f);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(shapeRoleName(shape.role));
    ImGui::TableNextColumn();
    ImGui::Text("%d-%d", shape.first_frame, shape.last_frame);
    ImGui::TableNextColumn();
    ImGui::Text("%d", shape.vertexCount());
    ImGui::TableNextColumn();
    ImGui::Text("%d", shape.keyframeCount());
    if (!alive) ImGui::PopStyleColor();
    ImGui::PopID();
  }
  ImGui::EndTable();
  switch (ask) {
    case Ask::None: break;
    case Ask::Select: edits.selectShape(asked); break;
    case Ask::Show: edits.setShapeHidden(asked, false); break;
    case Ask::Hide: edits.setShapeHidden(asked, true); break;
    case Ask::Lock: edits.setShapeLocked(asked, true); break;
    case Ask::Unlock: edits.setShapeLocked(asked, false); break;
    case Ask::Rename: edits.renameShape(asked, name); break;
  }
}

}  // namespace tutrace::app
