// Theme, embedded fonts (DejaVu Sans / Sans Mono from fonts-dejavu-core, linked into
// the binary with .incbin so screenshots never depend on installed fonts) and the
// controls reference.
#include "editor/theme.h"

namespace {

// The font files are placed in .rodata at build time (paths from CMake).
#define TUTRACE_INCBIN(symbol, path)                                         \
  __asm__(".section .rodata\n.balign 16\n.global " #symbol "_begin\n" #symbol \
          "_begin:\n.incbin \"" path "\"\n.global " #symbol "_end\n" #symbol "_end:\n.byte 0\n.previous\n")
TUTRACE_INCBIN(tutrace_font_sans, TUTRACE_FONT_SANS);
TUTRACE_INCBIN(tutrace_font_mono, TUTRACE_FONT_MONO);
extern "C" const unsigned char tutrace_font_sans_begin[], tutrace_font_sans_end[];
extern "C" const unsigned char tutrace_font_mono_begin[], tutrace_font_mono_end[];

ImFont* g_mono = nullptr;

ImVec4 grey(float v, float a = 1.0f) { return ImVec4(v, v * 1.01f, v * 1.06f, a); }

}  // namespace

namespace tutrace::app::theme {

void apply(float scale) {
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowPadding = ImVec2(10, 8);
  s.FramePadding = ImVec2(7, 4);
  s.ItemSpacing = ImVec2(8, 5);
  s.ItemInnerSpacing = ImVec2(6, 4);
  s.IndentSpacing = 14;
  s.ScrollbarSize = 11;
  s.GrabMinSize = 9;
  s.WindowBorderSize = 1;
  s.ChildBorderSize = 1;
  s.PopupBorderSize = 1;
  s.FrameBorderSize = 0;
  s.TabBorderSize = 0;
  s.WindowRounding = 0;
  s.ChildRounding = 3;
  s.FrameRounding = 3;
  s.PopupRounding = 3;
  s.ScrollbarRounding = 3;
  s.GrabRounding = 2;
  s.TabRounding = 3;
  s.WindowMenuButtonPosition = ImGuiDir_None;
  ImVec4* c = s.Colors;
  c[ImGuiCol_Text] = ImVec4(0.86f, 0.87f, 0.88f, 1.0f);
  c[ImGuiCol_TextDisabled] = ImVec4(0.47f, 0.48f, 0.50f, 1.0f);
  c[ImGuiCol_WindowBg] = grey(0.155f);
  c[ImGuiCol_ChildBg] = grey(0.135f);
  c[ImGuiCol_PopupBg] = grey(0.14f, 0.98f);
  c[ImGuiCol_Border] = grey(0.085f);
  c[ImGuiCol_BorderShadow] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_FrameBg] = grey(0.105f);
  c[ImGuiCol_FrameBgHovered] = grey(0.13f);
  c[ImGuiCol_FrameBgActive] = grey(0.16f);
  c[ImGuiCol_TitleBg] = grey(0.12f);
  c[ImGuiCol_TitleBgActive] = grey(0.14f);
  c[ImGuiCol_TitleBgCollapsed] = grey(0.12f);
  c[ImGuiCol_MenuBarBg] = grey(0.125f);
  c[ImGuiCol_ScrollbarBg] = grey(0.12f);
  c[ImGuiCol_ScrollbarGrab] = grey(0.28f);
  c[ImGuiCol_ScrollbarGrabHovered] = grey(0.34f);
  c[ImGuiCol_ScrollbarGrabActive] = grey(0.40f);
  c[ImGuiCol_CheckMark] = kAccent;
  c[ImGuiCol_SliderGrab] = ImVec4(0.55f, 0.56f, 0.58f, 1.0f);
  c[ImGuiCol_SliderGrabActive] = kAccent;
  c[ImGuiCol_Button] = grey(0.22f);
  c[ImGuiCol_ButtonHovered] = grey(0.28f);
  c[ImGuiCol_ButtonActive] = grey(0.33f);
  c[ImGuiCol_Header] = grey(0.21f);
  c[ImGuiCol_HeaderHovered] = grey(0.26f);
  c[ImGuiCol_HeaderActive] = grey(0.30f);
  c[ImGuiCol_Separator] = grey(0.09f);
  c[ImGuiCol_SeparatorHovered] = kAccent;
  c[ImGuiCol_SeparatorActive] = kAccent;
  c[ImGuiCol_ResizeGrip] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_ResizeGripHovered] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_ResizeGripActive] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_Tab] = grey(0.12f);
  c[ImGuiCol_TabHovered] = grey(0.26f);
  c[ImGuiCol_TabActive] = grey(0.21f);
  c[ImGuiCol_TabUnfocused] = grey(0.12f);
  c[ImGuiCol_TabUnfocusedActive] = grey(0.19f);
  c[ImGuiCol_PlotLines] = ImVec4(0.62f, 0.64f, 0.68f, 1.0f);
  c[ImGuiCol_PlotLinesHovered] = kAccent;
  c[ImGuiCol_PlotHistogram] = kAccent;
  c[ImGuiCol_PlotHistogramHovered] = kAccent;
  c[ImGuiCol_TableHeaderBg] = grey(0.12f);
  c[ImGuiCol_TableBorderStrong] = grey(0.09f);
  c[ImGuiCol_TableBorderLight] = grey(0.11f);
  c[ImGuiCol_TableRowBg] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.025f);
  c[ImGuiCol_TextSelectedBg] = ImVec4(kAccent.x, kAccent.y, kAccent.z, 0.35f);
  c[ImGuiCol_NavHighlight] = kAccent;
  c[ImGuiCol_ModalWindowDimBg] = ImVec4(0, 0, 0, 0.5f);
  if (scale != 1.0f) s.ScaleAllSizes(scale);
}

void loadFonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2027, 0x2190, 0x21FF,
                                   0x2200, 0x22FF, 0x25A0, 0x25FF, 0};
  ImFontConfig config;
  config.FontDataOwnedByAtlas = false;  // the data lives in .rodata
  config.OversampleH = 2;
  config.OversampleV = 1;
  config.PixelSnapH = true;
  io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(tutrace_font_sans_begin),
                                 static_cast<int>(tutrace_font_sans_end - tutrace_font_sans_begin), 14.0f * scale, &config,
                                 ranges);
  g_mono = io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(tutrace_font_mono_begin),
                                          static_cast<int>(tutrace_font_mono_end - tutrace_font_mono_begin), 13.0f * scale,
                                          &config, ranges);
}

void rescale(float scale) {
  ImGui::GetStyle() = ImGuiStyle();  // apply() scales the sizes it finds
  apply(scale);
  ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
  const ImTextureID texture = atlas.TexID;
  atlas.Clear();
  atlas.SetTexID(texture);  // the renderer's texture, filled again from the new atlas
  g_mono = nullptr;
  loadFonts(scale);
}

ImFont* monoFont() { return g_mono ? g_mono : ImGui::GetFont(); }

void controlsTable() {
  // The mouse; the keys are Help > Keyboard Shortcuts' (the shortcut table).
  static const char* rows[][2] = {
      {"Left click", "select a control point (Shift: add, Ctrl: toggle)"},
      {"Left drag on a point", "move the selection: pins it on this frame (a keyframe)"},
      {"Left drag on a handle", "set that tangent here (a smooth anchor's other handle turns with it)"},
      {"Alt + drag on a handle", "break the tangent: the anchor becomes a corner"},
      {"Ctrl + click on an edge", "insert a point there on every key (the shape does not move)"},
      {"Right click on an anchor", "make the selected anchors smooth / corners"},
      {"Left drag in the transform box", "move the selected points (2 or more; Edit > Transform Box)"},
      {"Left drag on a box handle", "corner or edge: scale about the pivot; stem or outside a corner: rotate"},
      {"Left drag on the pivot", "place the pivot (kept while the selection stays the same)"},
      {"Left drag on empty space", "box-select control points"},
      {"Middle drag / Space + drag", "pan"},
      {"Wheel", "zoom at the cursor"},
      {"Click a shape's outline", "edit that shape (the Shapes tab lists them all)"},
      {"Double-click in Shapes", "rename the shape"},
      {"Complex layer: click a key vertex", "inspect it in the Complex tab (the nearer of a point and a key vertex wins)"},
      {"Complex layer: Alt + click", "inspect the nearest key vertex, even under a control point"},
  };
  if (ImGui::BeginTable("controls", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    for (const auto& row : rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(kAccent, "%s", row[0]);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row[1]);
    }
    ImGui::EndTable();
  }
}

}  // namespace tutrace::app::theme
