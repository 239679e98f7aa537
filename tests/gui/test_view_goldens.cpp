// Goldens of the views that judge motion and show the plate: the timeline of a
// 300-frame shot with selected keys (ticks, not a strip of diamonds), the matte's
// outline over a plate, the onion skin and the trajectories of selected points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../core/mask_test_support.h"
#include "gui_test_support.h"
#include "screenshot_support.h"

namespace tutrace::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A blob that wanders and breathes over `frames` frames, so the shape has many keys.
std::string writeLongShot(int frames) {
  const std::string folder = freshDirectory("long_shot");
  for (int f = 0; f < frames; ++f) {
    testing::Image mask(120, 90, 1, 0);
    const double t = f;
    const double cx = 60 + 22 * std::sin(2 * kPi * t / 97), cy = 45 + 14 * std::sin(2 * kPi * t / 61);
    const double rx = 20 + 6 * std::sin(2 * kPi * t / 37), ry = 14 + 4 * std::cos(2 * kPi * t / 29);
    for (int y = 0; y < 90; ++y)
      for (int x = 0; x < 120; ++x) {
        const double u = (x + 0.5 - cx) / rx, v = (y + 0.5 - cy) / ry;
        if (u * u + v * v <= 1.0) mask.setPixel(x, y, {255});
      }
    char name[32];
    std::snprintf(name, sizeof name, "/%04d.png", f);
    if (!testing::writePng(folder + name, mask)) return "";
  }
  return folder;
}

TEST(ViewGoldens, TimelineOf300FramesWithSelectedKeysMatchesGolden) {
  const std::string shot = writeLongShot(300);
  ASSERT_FALSE(shot.empty());
  EditorFixture fx(1280, 800);
  ASSERT_TRUE(fx.open(shot)) << fx.error();
  app::Editor& editor = fx.editor();
  ASSERT_EQ(editor.lastFrame() - editor.firstFrame() + 1, 300);
  const std::vector<Keyframe>& keys = editor.shape().keyframes;
  ASSERT_GE(keys.size(), 12u);
  editor.selectKeys({keys[4].frame, keys[5].frame, keys[6].frame, keys[10].frame});
  editor.setFrame(keys[5].frame);
  fx.mouseTo(0, 0, false);
  fx.host().settle(3);
  const app::TimelineView& tl = editor.timeline();
  EXPECT_LT(tl.xOf(1) - tl.xOf(0), 12.0f) << "dense enough for ticks";
  const Image whole = fx.capture();
  const int top = static_cast<int>(tl.keys_y) - 50;
  expectGolden(whole.crop(0, top, whole.width, std::min(whole.height - top, 150)), "timeline_300_frames");
}

class MotionViews : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    fx.editor().setFrame(10);
  }
  EditorFixture fx;
};

// A plate loaded: the matte is its outline (automatic style), so the plate shows through.
TEST_F(MotionViews, MatteOutlineOverAPlateMatchesGolden) {
  const std::string plate = freshDirectory("checker_plate");
  for (int k = 0; k < 24; ++k) {
    std::vector<std::uint8_t> rgba(160 * 120 * 4);
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) {
        std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * 160 + x) * 4];
        const bool light = ((x / 20) + (y / 20)) % 2 == 0;
        p[0] = light ? 150 : 90, p[1] = light ? 120 : 80, p[2] = static_cast<std::uint8_t>(60 + y), p[3] = 255;
      }
    char name[32];
    std::snprintf(name, sizeof name, "/plate.%04d.png", k);
    ASSERT_TRUE(app::OffscreenHost::writePng(plate + name, 160, 120, rgba));
  }
  app::Editor& editor = fx.editor();
  editor.setPlate(plate);
  editor.waitForPlate();
  fx.host().settle(3);
  ASSERT_TRUE(editor.renderer().hasPlate());
  expectGolden(viewportImage(fx), "viewport_outline_plate");
}

TEST_F(MotionViews, OnionSkinMatchesGolden) {
  app::LayerToggles& layers = fx.editor().layers();
  layers.onion = true;
  layers.onion_before = 3;
  layers.onion_after = 2;
  fx.host().settle(3);
  expectGolden(viewportImage(fx), "viewport_onion");
}

// The edited shape's selected points over +-6 frames.
TEST_F(MotionViews, TrajectoriesOfTheSelectedPointsMatchesGolden) {
  app::Editor& editor = fx.editor();
  editor.layers().trajectories = true;
  editor.layers().trajectory_frames = 6;
  editor.select({0, 3, 6});
  editor.layers().transform_box = false;  // the trajectories alone (the box has its own golden)
  fx.host().settle(3);
  expectGolden(viewportImage(fx), "viewport_trajectories");
}

}  // namespace
}  // namespace tutrace::test
