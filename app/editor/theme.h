// The editor's look: a dark, low-contrast theme in the manner of compositing tools
// (neutral greys, one accent), the embedded UI font, the overlay palette, and the
// mouse controls shown in Help > Mouse Controls.
#pragma once

#include "imgui.h"

namespace tutrace::app::theme {

inline const ImVec4 kAccent{0.98f, 0.62f, 0.20f, 1.0f};     // orange: selection, playhead, pins
inline const ImVec4 kError{0.95f, 0.36f, 0.33f, 1.0f};
inline const ImVec4 kWarning{0.95f, 0.78f, 0.30f, 1.0f};
inline const ImVec4 kTextDim{0.60f, 0.62f, 0.65f, 1.0f};
inline const ImVec4 kStatusBar{0.105f, 0.108f, 0.115f, 1.0f};
inline const ImVec4 kPanelOverlay{0.12f, 0.125f, 0.135f, 0.94f};

// Overlay colours (packed ABGR for ImDrawList).
inline constexpr ImU32 kShapeLine = IM_COL32(255, 214, 64, 255);     // roto yellow
inline constexpr ImU32 kShapePoint = IM_COL32(255, 240, 170, 255);
inline constexpr ImU32 kKeyPoint = IM_COL32(255, 196, 40, 255);
inline constexpr ImU32 kPinned = IM_COL32(250, 128, 40, 255);
inline constexpr ImU32 kSelected = IM_COL32(90, 200, 255, 255);
inline constexpr ImU32 kHandle = IM_COL32(225, 232, 240, 235);       // Bezier tangent handles
inline constexpr ImU32 kContour = IM_COL32(120, 230, 140, 230);
inline constexpr ImU32 kTrajectory = IM_COL32(180, 140, 255, 210);
inline constexpr ImU32 kOnionPrev = IM_COL32(255, 110, 90, 235);
inline constexpr ImU32 kOnionNext = IM_COL32(90, 170, 255, 235);
inline constexpr ImU32 kTemporalEdge = IM_COL32(200, 200, 210, 110);
// Key cycles of frames f-1, f, f+1.
inline constexpr ImU32 kFrameColors[3] = {IM_COL32(255, 110, 90, 220), IM_COL32(120, 230, 140, 255),
                                          IM_COL32(90, 170, 255, 220)};

// Style colours and metrics, sizes times `scale` (a high-DPI screen's content scale).
void apply(float scale = 1.0f);
// The embedded fonts at the UI size times `scale` (call before the backend builds the atlas).
void loadFonts(float scale = 1.0f);
// Both again at a new `scale`, from ImGui's default style (between frames; the font
// texture, whose name the atlas keeps, must then be filled again).
void rescale(float scale);
ImFont* monoFont();  // monospace font for numbers (may be the UI font)
void controlsTable();  // the mouse reference

}  // namespace tutrace::app::theme
