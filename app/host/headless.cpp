// Headless mode: OSMesa context, wait for the pipeline, a few frames, PNG out.
// Never calls glfwInit (it fails without a display).
#include "host/headless.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "host/action_script.h"

#include "host/offscreen_host.h"

namespace tutrace::app {

int runHeadless(const HeadlessOptions& o) {
  // The script is read and parsed first: a bad line is refused before the pipeline runs.
  ParsedScript script;
  if (!o.actions.empty()) {
    std::ifstream file(o.actions, std::ios::binary);
    if (!file) {
      std::fprintf(stderr, "tutrace-gui: cannot read the action script %s\n", o.actions.c_str());
      return 2;
    }
    std::ostringstream text;
    text << file.rdbuf();
    script = parseActionScript(text.str());
    if (!script.error.empty()) {
      std::fprintf(stderr, "tutrace-gui: %s: %s\n", o.actions.c_str(), script.error.c_str());
      return 2;
    }
  }
  EditorConfig config;
  config.screenshot_mode = true;
  OffscreenHost host;
  std::string error;
  if (!host.create(o.width, o.height, config, &error)) {
    std::fprintf(stderr, "tutrace-gui: headless: %s\n", error.c_str());
    return 1;
  }
  Editor& editor = host.editor();
  if (std::filesystem::path(o.input).extension() == ".tutrace") {
    if (!editor.openProject(o.input)) {
      const Notice* why = editor.latestNotice();  // openProject's error names the file and field
      std::fprintf(stderr, "tutrace-gui: cannot open the project %s: %s\n", o.input.c_str(),
                   why ? why->text.c_str() : "unknown reason");
      return 1;
    }
  } else {
    editor.openSequence(o.input);
  }
  if (!o.plate.empty()) editor.setPlate(o.plate);
  LayerToggles& layers = editor.layers();
  if (!o.layers.empty()) {
    layers = LayerToggles{};
    layers.shape = false;
    for (const std::string& l : o.layers) {
      if (l == "shape") layers.shape = true;
      else if (l == "complex") layers.complex = true;
      else if (l == "qc") layers.qc = true;
      else if (l == "contour") layers.contour = true;
      else if (l == "trajectories") layers.trajectories = true;
      else if (l == "onion") layers.onion = true;
      else if (l == "mask") layers.mask = true;
      else if (l == "handles") layers.all_handles = true;
      else if (l == "outline") layers.matte = MatteStyle::Outline;  // the matte's style, not a layer
      else if (l == "overlay") layers.matte = MatteStyle::Overlay;
      else {
        std::fprintf(stderr, "tutrace-gui: unknown layer '%s' (shape, complex, qc, contour, trajectories, onion, mask, handles, outline, overlay)\n",
                     l.c_str());
        return 2;
      }
    }
  }
  host.settle();
  if (editor.lastError() || !editor.snapshot()) {
    std::fprintf(stderr, "tutrace-gui: %s\n", editor.lastError() ? editor.lastError()->c_str() : "no result");
    return 1;
  }
  editor.setFrame(o.frame >= 0 ? o.frame : editor.firstFrame());
  // The side panel follows the main layer shown (for documentation screenshots).
  if (layers.complex) {
    editor.setSideTab(kComplexTab);
    // Pick the key vertex nearest the image centre so the debugger has content.
    const auto& cx = *editor.selectedPart()->result.complex;
    const int f = std::clamp(editor.frame() - editor.shapeFirstFrame(), 0, cx.frameCount() - 1);
    const auto& cycle = cx.key_cycles[f];
    int best = 0;
    double best_y = 1e18;
    for (int i = 0; i < static_cast<int>(cycle.size()); ++i)
      if (cycle[i].y < best_y) { best_y = cycle[i].y; best = i; }  // the topmost key vertex
    editor.pickKeyVertex(f, best);
  } else if (layers.qc) {
    editor.setSideTab(kLayersTab);
  }
  host.settle(1);
  if (o.zoom > 0.0) {
    ViewportView& vp = editor.viewport();
    Vec2 focus{editor.snapshot()->masks->width * 0.5, editor.snapshot()->masks->height * 0.5};
    const KeyVertexPick& picked = editor.pickedKeyVertex();
    if (picked.frame >= 0) focus = editor.selectedPart()->result.complex->key_cycles[picked.frame][picked.key];
    vp.view.zoom = static_cast<float>(o.zoom);
    vp.view.pan = ImVec2(vp.last_size.x * 0.5f - static_cast<float>(focus.x) * vp.view.zoom,
                         vp.last_size.y * 0.5f - static_cast<float>(focus.y) * vp.view.zoom);
  }
  host.settle(4);
  if (const std::string failed = runActionScript(host, script.actions); !failed.empty()) {
    std::fprintf(stderr, "tutrace-gui: %s: %s\n", o.actions.c_str(), failed.c_str());
    return 2;
  }
  // --bench: whole frames (UI + llvmpipe rasterisation + glFinish) and the UI thread's
  // own work (editor draw + uploads + ImGui::Render) in wall and thread-CPU time.
  struct Times {
    double total = 0, slowest = 0, ui_total = 0, ui_slowest = 0, cpu_total = 0, cpu_slowest = 0;
    int n = 0;
    void add(double t, const OffscreenHost& h) {
      ++n;
      total += t, slowest = std::max(slowest, t);
      ui_total += h.lastUiSeconds(), ui_slowest = std::max(ui_slowest, h.lastUiSeconds());
      cpu_total += h.lastUiCpuSeconds(), cpu_slowest = std::max(cpu_slowest, h.lastUiCpuSeconds());
    }
    void print(const char* what) const {
      if (n == 0) return;
      std::printf("tutrace-gui: %d frames %s: mean %.2f ms, slowest %.2f ms; UI thread work: mean %.2f ms, "
                  "slowest %.2f ms (CPU time: mean %.2f ms, slowest %.2f ms)\n",
                  n, what, 1e3 * total / n, 1e3 * slowest, 1e3 * ui_total / n, 1e3 * ui_slowest, 1e3 * cpu_total / n,
                  1e3 * cpu_slowest);
    }
  };
  Times still, scrubbed, busy;
  for (int i = 0; i < o.bench_frames; ++i) still.add(host.frame(), host);  // idle redraws
  const int frames = editor.lastFrame() - editor.firstFrame() + 1;
  for (int i = 0; i < o.bench_frames; ++i) {
    // Scrub through the shot while timing, the heaviest interactive path (upload + raster).
    editor.setFrame(editor.firstFrame() + i % frames);
    scrubbed.add(host.frame(), host);
  }
  // While the pipeline computes: an upstream change (d_max, so every stage re-runs)
  // whenever the worker is idle, scrubbing meanwhile; snapshots arrive between frames.
  int runs = 0;
  const double d_max = editor.document().project.params.contour.d_max;
  for (int i = 0; i < o.bench_frames; ++i) {
    if (!editor.worker().status().busy) {
      editor.liveDocument().project.params.contour.d_max = d_max * (runs % 2 ? 1.0 : 1.05);
      editor.commit();
      ++runs;
    }
    editor.setFrame(editor.firstFrame() + i % frames);
    busy.add(host.frame(), host);
  }
  if (o.bench_frames > 0) {
    editor.liveDocument().project.params.contour.d_max = d_max;
    editor.commit();
    editor.setFrame(o.frame >= 0 ? o.frame : editor.firstFrame());
    host.settle(2);
    still.print("still");
    scrubbed.print("scrubbed");
    const std::string what = "scrubbed while the pipeline computes (" + std::to_string(runs) + " runs from the contours)";
    busy.print(what.c_str());
    std::fflush(stdout);
  }
  if (!o.screenshot.empty()) {
    if (!OffscreenHost::writePng(o.screenshot, host.width(), host.height(), host.pixels())) {
      std::fprintf(stderr, "tutrace-gui: cannot write %s\n", o.screenshot.c_str());
      return 4;
    }
  }
  return 0;
}

}  // namespace tutrace::app
