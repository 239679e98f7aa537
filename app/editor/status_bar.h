// What the editor is doing, at a glance: the status bar (the worker's stage, the last
// error or notice, the frame's figures) and the progress overlay in the viewer's corner
// with its Cancel button.
#pragma once

#include "imgui.h"

namespace tutrace::app {

class Editor;
class PipelineWorker;

// The bar spans the display's width at height `y`.
void drawStatusBar(Editor& editor, float y, float height);
// In the top-right corner of the canvas [canvas_min, canvas_max] while a job runs.
void drawProgressOverlay(PipelineWorker& worker, ImVec2 canvas_min, ImVec2 canvas_max);

}  // namespace tutrace::app
