// Shared fixtures of the GUI tests: an offscreen editor on the bundled sample, a
// synthetic input driver (io.MousePos / io.MouseDown[] / io.KeysDown[], imgui 1.86
// has no event API), and image comparison with tolerance plus a diff image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/offscreen_host.h"
#include "tutrace/pipeline.h"

namespace tutrace::test {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first
  Image crop(int x, int y, int w, int h) const;
  const std::uint8_t* at(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};

bool loadPng(const std::string& path, Image* image);

struct Comparison {
  bool same_size = false;
  long long differing = 0;  // pixels with a channel off by more than the tolerance
  double fraction = 0.0;
  Image diff;  // red where pixels differ, dimmed actual elsewhere
};
Comparison compareImages(const Image& actual, const Image& expected, int tolerance);

// The editor, offscreen, on `input`, with the pipeline result on screen.
class EditorFixture {
 public:
  EditorFixture(int width = 1280, int height = 800);
  // With `config` as given (e.g. screenshot_mode off and a temp state_directory, to
  // test recent files and autosave).
  EditorFixture(int width, int height, app::EditorConfig config);
  bool open(const std::string& input);
  app::OffscreenHost& host() { return host_; }
  app::Editor& editor() { return host_.editor(); }
  const std::string& error() const { return error_; }
  Image capture();

  // Input: each call renders one frame with the given state.
  void mouseTo(float x, float y, bool left_down);
  void key(int key_index, bool ctrl = false, bool shift = false, bool alt = false);  // press and release
  void click(ImVec2 at);  // move there, press, release (three frames)
  void rightClick(ImVec2 at);  // the same with the right button

 private:
  app::OffscreenHost host_;
  std::string error_;
  bool ok_ = false;
};

// The animated vertex (a pin's id) of the pipeline shape's point `point`: the spatially
// pruned circuit's vertex, through the curve's anchors when the result is a Bezier one.
inline int animatedVertexOfPoint(const PipelineResult& result, int point) {
  return result.spatial->kept[result.curves ? result.curves->anchors[point] : point];
}

// An action script (host/action_script.h) run on the fixture's editor: "" when every
// line ran, else the parser's or the runner's refusal.
std::string runScript(EditorFixture& fx, const std::string& text);
// The frames of the shape's keys, in order.
std::vector<int> keyFramesOf(const AnimatedShape& shape);

std::string sourcePath(const std::string& relative);
std::string artifactPath(const std::string& name);  // created on demand
// A fresh empty folder under the artifacts (removed first if it exists).
std::string freshDirectory(const std::string& name);

}  // namespace tutrace::test
