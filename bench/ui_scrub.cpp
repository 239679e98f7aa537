// tutrace-bench-ui [FRAMES]: the editor's UI thread while an artist scrubs, the
// heaviest interactive path. A generated 1080p shot (the fast mover) is traced, its
// masks loaded again as the plate, every layer turned on with every point selected
// (trajectories and handles of all of them), then each frame is shown once in the
// offscreen host. Prints the UI thread's work per frame (editor draw, texture uploads,
// ImGui::Render; without the GL rasterisation) in wall and CPU time, against 8 ms.
//
// tutrace-bench-ui --parameter-latency [FRAMES]: a pruning parameter's result on screen.
// A generated 854x480 shot of FRAMES frames (100) is traced; then theta_kf is set again
// and again as the parameter panel's slider sets it (the live document, then a commit),
// and UI frames are drawn until the first one shows the new result (the snapshot's
// generation is the document's). Prints the frames drawn and the wall time per change.
#include <algorithm>
#include <chrono>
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

// The editor offscreen at width x height with the shot in `dir` traced; false (said) when not.
bool openShot(tutrace::app::OffscreenHost& host, int width, int height, const std::string& dir) {
  tutrace::app::EditorConfig config;
  config.screenshot_mode = true;  // no recent-file or autosave I/O
  std::string error;
  if (!host.create(width, height, config, &error)) {
    std::fprintf(stderr, "tutrace-bench-ui: %s\n", error.c_str());
    return false;
  }
  host.editor().openSequence(dir);
  host.settle();
  if (!host.editor().snapshot() || host.editor().lastError()) {
    std::fprintf(stderr, "tutrace-bench-ui: the shot did not trace\n");
    return false;
  }
  return true;
}

// From the change to the first frame drawn with its result, for each theta_kf in turn.
int parameterLatency(int frames) {
  using namespace tutrace;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tutrace_bench_ui_latency";
  std::filesystem::remove_all(dir);
  synthetic::writePngSequence(synthetic::fastMover(frames, 854, 480), dir.string());
  app::OffscreenHost host;
  if (!openShot(host, 1280, 800, dir.string())) return 1;
  app::Editor& editor = host.editor();
  std::printf("tutrace-bench-ui: theta_kf on a %d-frame 854x480 shot, %d points, %d keys\n", frames,
              editor.shape().vertexCount(), editor.shape().keyframeCount());
  std::vector<double> wall, drawn;
  for (double theta : {2.0, 4.0, 2.5, 5.0, 1.5, 3.5, 2.0, 4.5, 3.0, 6.0}) {
    const auto start = std::chrono::steady_clock::now();
    editor.liveDocument().project.params.temporal.theta_kf = theta;
    editor.commit();
    int count = 0;
    do {
      host.frame();
      ++count;
    } while (editor.stale() && count < 100000);
    const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    wall.push_back(ms);
    drawn.push_back(count);
    std::printf("  theta_kf %.1f: shown after %d frames, %.1f ms, %d keys\n", theta, count, ms,
                editor.shape().keyframeCount());
  }
  const Summary w = summarize(wall), f = summarize(drawn);
  std::printf("  change to result on screen: median %.1f ms (%.0f frames), p95 %.1f ms, slowest %.1f ms\n", w.median,
              f.median, w.p95, w.slowest);
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tutrace;
  if (argc > 1 && std::string(argv[1]) == "--parameter-latency")
    return parameterLatency(argc > 2 ? std::max(2, std::atoi(argv[2])) : 100);
  const int frames = argc > 1 ? std::max(2, std::atoi(argv[1])) : 300;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tutrace_bench_ui";
  std::filesystem::remove_all(dir);
  std::printf("tutrace-bench-ui: writing %d frames of 1920x1080 to %s\n", frames, dir.c_str());
  std::fflush(stdout);
  synthetic::writePngSequence(synthetic::fastMover(frames, 1920, 1080), dir.string());

  app::OffscreenHost host;
  if (!openShot(host, 1920, 1080, dir.string())) return 1;
  app::Editor& editor = host.editor();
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
