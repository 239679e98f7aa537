// tutrace-bench-ui [FRAMES]: the editor's UI thread while an artist scrubs, the
// heaviest interactive path. A generated 1080p shot (the fast mover) is traced, its
// masks loaded again as the plate, every layer turned on with every point selected
// (trajectories and handles of all of them), then each frame is shown once in the
// offscreen host. Prints the UI thread's work per frame (editor draw, texture uploads,
// ImGui::Render; without the GL rasterisation) in wall and CPU time, against 8 ms.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "host/offscreen_host.h"
#include "synthetic_shots.h"

namespace {

struct Summary {
  double mean = 0, median = 0, p95 = 0, slowest = 0;
};

Summary summarize(std::vector<double> ms) {
  Summary s;
  if (ms.empty()) return s;
  for (double t : ms) s.mean += t;
  s.mean /= static_cast<double>(ms.size());
  std::sort(ms.begin(), ms.end());
  s.median = ms[ms.size() / 2];
  s.p95 = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
  s.slowest = ms.back();
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tutrace;
  const int frames = argc > 1 ? std::max(2, std::atoi(argv[1])) : 300;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tutrace_bench_ui";
  std::filesystem::remove_all(dir);
  std::printf("tutrace-bench-ui: writing %d frames of 1920x1080 to %s\n", frames, dir.c_str());
  std::fflush(stdout);
  synthetic::writePngSequence(synthetic::fastMover(frames, 1920, 1080), dir.string());

  app::EditorConfig config;
  config.screenshot_mode = true;  // no recent-file or autosave I/O
  app::OffscreenHost host;
  std::string error;
  if (!host.create(1920, 1080, config, &error)) {
    std::fprintf(stderr, "tutrace-bench-ui: %s\n", error.c_str());
    return 1;
  }
  app::Editor& editor = host.editor();
  editor.openSequence(dir.string());
  host.settle();
  if (!editor.snapshot() || editor.lastError()) {
    std::fprintf(stderr, "tutrace-bench-ui: the shot did not trace\n");
    return 1;
  }
  editor.setPlate(dir.string());
  editor.waitForPlate();
  app::LayerToggles& layers = editor.layers();
  layers.mask = layers.plate = layers.contour = layers.complex = layers.trajectories = layers.shape = true;
  layers.onion = layers.qc = layers.all_handles = true;
  editor.selectAllPoints();
  host.settle(4);

  std::vector<double> wall, cpu;
  for (int f = editor.firstFrame(); f <= editor.lastFrame(); ++f) {
    editor.setFrame(f);
    host.frame();
    wall.push_back(1e3 * host.lastUiSeconds());
    cpu.push_back(1e3 * host.lastUiCpuSeconds());
  }
  const Summary w = summarize(wall), c = summarize(cpu);
  std::printf("tutrace-bench-ui: %zu frames scrubbed at 1920x1080, %d points, every layer on\n", wall.size(),
              editor.shape().vertexCount());
  std::printf("  UI thread, wall: mean %.2f ms, median %.2f ms, p95 %.2f ms, slowest %.2f ms\n", w.mean, w.median,
              w.p95, w.slowest);
  std::printf("  UI thread, CPU:  mean %.2f ms, median %.2f ms, p95 %.2f ms, slowest %.2f ms\n", c.mean, c.median,
              c.p95, c.slowest);
  // On a loaded machine the wall time counts the waits for a core; the CPU time does not.
  std::printf("  target 8 ms a frame: median wall time %s, median CPU time %s\n", w.median <= 8.0 ? "met" : "missed",
              c.median <= 8.0 ? "met" : "missed");
  std::filesystem::remove_all(dir);
  return 0;
}
