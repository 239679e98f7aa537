// `tutrace-gui --headless`: render the editor offscreen and write a screenshot.
#pragma once

#include <string>
#include <vector>

namespace tutrace::app {

struct HeadlessOptions {
  int width = 1280;
  int height = 800;
  int frame = -1;                 // -1: the first frame
  std::vector<std::string> layers;  // shape, complex, qc, contour, trajectories, onion, mask, handles
  std::string screenshot;         // PNG path
  std::string input;              // sequence or .tutrace project
  std::string plate;              // optional backdrop sequence (File > Load Plate)
  double zoom = 0.0;              // > 0: zoom on the picked key vertex (complex) or the image centre
  int bench_frames = 0;           // extra frames to time (reports the slowest)
  std::string actions;            // an action script run before the screenshot (host/action_script.h)
};

// Exit code: 0 ok, 1 bad input, 2 bad usage or a failing action, 4 output failed.
int runHeadless(const HeadlessOptions& options);

}  // namespace tutrace::app
