// GUI test support: fixture, synthetic input, image comparison.
#include "gui_test_support.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <stb_image.h>

#include "host/action_script.h"

namespace tutrace::test {

Image Image::crop(int x, int y, int w, int h) const {
  Image out;
  out.width = w;
  out.height = h;
  out.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int r = 0; r < h; ++r)
    std::copy_n(at(x, y + r), static_cast<std::size_t>(w) * 4, out.rgba.data() + static_cast<std::size_t>(r) * w * 4);
  return out;
}

bool loadPng(const std::string& path, Image* image) {
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &image->width, &image->height, &channels, 4);
  if (!data) return false;
  image->rgba.assign(data, data + static_cast<std::size_t>(image->width) * image->height * 4);
  stbi_image_free(data);
  return true;
}

Comparison compareImages(const Image& actual, const Image& expected, int tolerance) {
  Comparison c;
  c.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!c.same_size) return c;
  c.diff = actual;
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const std::uint8_t* a = actual.at(x, y);
      const std::uint8_t* e = expected.at(x, y);
      int worst = 0;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int{a[k]} - int{e[k]}));
      std::uint8_t* d = c.diff.rgba.data() + (static_cast<std::size_t>(y) * actual.width + x) * 4;
      if (worst > tolerance) {
        ++c.differing;
        d[0] = 255, d[1] = 0, d[2] = 0;
      } else {
        d[0] = static_cast<std::uint8_t>(a[0] / 4), d[1] = static_cast<std::uint8_t>(a[1] / 4),
        d[2] = static_cast<std::uint8_t>(a[2] / 4);
      }
      d[3] = 255;
    }
  c.fraction = static_cast<double>(c.differing) / (static_cast<double>(actual.width) * actual.height);
  return c;
}

namespace {
app::EditorConfig screenshotConfig() {
  app::EditorConfig config;
  config.screenshot_mode = true;
  return config;
}
}  // namespace

EditorFixture::EditorFixture(int width, int height) : EditorFixture(width, height, screenshotConfig()) {}

EditorFixture::EditorFixture(int width, int height, app::EditorConfig config) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  ok_ = host_.create(width, height, std::move(config), &error_);
}

bool EditorFixture::open(const std::string& input) {
  if (!ok_) return false;
  editor().openSequence(input);
  host_.settle();
  return editor().snapshot() != nullptr && !editor().lastError();
}

Image EditorFixture::capture() {
  Image image;
  image.width = host_.width();
  image.height = host_.height();
  image.rgba = host_.pixels();
  return image;
}

void EditorFixture::mouseTo(float x, float y, bool left_down) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(x, y);
  io.MouseDown[0] = left_down;
  host_.frame();
}

void EditorFixture::key(int key_index, bool ctrl, bool shift, bool alt) {
  ImGuiIO& io = ImGui::GetIO();
  io.KeyCtrl = ctrl;
  io.KeyShift = shift;
  io.KeyAlt = alt;
  io.KeysDown[key_index] = true;
  host_.frame();
  io.KeysDown[key_index] = false;
  host_.frame();
  io.KeyCtrl = io.KeyShift = io.KeyAlt = false;
}

void EditorFixture::click(ImVec2 at) {
  mouseTo(at.x, at.y, false);
  mouseTo(at.x, at.y, true);
  mouseTo(at.x, at.y, false);
}

void EditorFixture::rightClick(ImVec2 at) {
  ImGuiIO& io = ImGui::GetIO();
  mouseTo(at.x, at.y, false);
  io.MouseDown[1] = true;
  host_.frame();
  io.MouseDown[1] = false;
  host_.frame();
}

std::string freshDirectory(const std::string& name) {
  const std::string path = artifactPath(name);
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

std::string runScript(EditorFixture& fx, const std::string& text) {
  const app::ParsedScript script = app::parseActionScript(text);
  return script.error.empty() ? app::runActionScript(fx.host(), script.actions) : script.error;
}

std::vector<int> keyFramesOf(const AnimatedShape& shape) {
  std::vector<int> frames(shape.keyframes.size());
  std::transform(shape.keyframes.begin(), shape.keyframes.end(), frames.begin(), [](const Keyframe& k) { return k.frame; });
  return frames;
}

std::string sourcePath(const std::string& relative) { return std::string(TUTRACE_SOURCE_DIR) + "/" + relative; }

std::string artifactPath(const std::string& name) {
  std::filesystem::create_directories(TUTRACE_GUI_ARTIFACTS);
  return std::string(TUTRACE_GUI_ARTIFACTS) + "/" + name;
}

}  // namespace tutrace::test
