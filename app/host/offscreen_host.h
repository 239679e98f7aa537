// Runs the editor with no display: an OSMesa context, an ImGui context with the
// custom-loader OpenGL3 backend, fixed DeltaTime and no ini file, so frames are
// reproducible. Used by `tutrace-gui --headless` and by the GUI tests (which also
// drive io.MousePos / io.MouseDown[] / io.KeysDown[] between frames).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "editor/editor.h"
#include "gl/offscreen_context.h"

namespace tutrace::app {

class OffscreenHost {
 public:
  OffscreenHost() = default;
  ~OffscreenHost();
  OffscreenHost(const OffscreenHost&) = delete;
  OffscreenHost& operator=(const OffscreenHost&) = delete;

  // False with `error` set when no offscreen context could be made.
  bool create(int width, int height, EditorConfig config, std::string* error);
  Editor& editor() { return *editor_; }

  // One UI frame: NewFrame (DeltaTime `delta_seconds`), editor draw, render. Returns the
  // wall time of the frame in seconds (reported by benches, never asserted).
  // `delta_seconds` is the frame's io.DeltaTime, the editor's clock (playback,
  // autosave timer): tests pass 30 s to fire the autosave without waiting.
  double frame(double delta_seconds = 1.0 / 60.0);
  // Of the last frame: seconds spent building the UI (editor draw + ImGui::Render,
  // including texture uploads), without the GL rasterisation that follows.
  double lastUiSeconds() const { return last_ui_seconds_; }
  // The same span in CPU time of the UI thread: without the time other threads (the
  // worker, llvmpipe, other processes on the machine) held the cores.
  double lastUiCpuSeconds() const { return last_ui_cpu_seconds_; }
  // Waits for the worker, then renders frames until the result is on screen.
  void settle(int extra_frames = 3);
  std::vector<std::uint8_t> pixels() const { return context_.readPixels(); }
  int width() const { return context_.width(); }
  int height() const { return context_.height(); }
  // RGBA8 top row first; false on failure.
  static bool writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);

 private:
  gl::OffscreenContext context_;
  ImGuiContext* imgui_ = nullptr;
  bool backend_ = false;
  double last_ui_seconds_ = 0.0;
  double last_ui_cpu_seconds_ = 0.0;
  std::unique_ptr<Editor> editor_;
};

}  // namespace tutrace::app
