// Screenshot tests: the viewport against committed goldens (screenshot_support.h), and
// structural checks of the whole window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bezier_test_support.h"
#include "gui_test_support.h"
#include "screenshot_support.h"

namespace tutrace::test {
namespace {

class Screenshots : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    fx.editor().setFrame(10);
  }
  EditorFixture fx;
};

TEST_F(Screenshots, ViewportShapeMatchesGolden) {
  fx.host().settle(3);
  expectGolden(viewportImage(fx), "viewport_shape");
}

TEST_F(Screenshots, ViewportQcMatchesGolden) {
  fx.editor().layers().qc = true;
  fx.host().settle(3);
  expectGolden(viewportImage(fx), "viewport_qc");
}

// The timeline: transport with the key readout, keys, flags with their legend, error curve.
TEST_F(Screenshots, TimelineMatchesGolden) {
  fx.host().settle(3);
  const Image whole = fx.capture();
  const int top = static_cast<int>(fx.editor().timeline().keys_y) - 50;
  expectGolden(whole.crop(0, top, whole.width, std::min(whole.height - top, 150)), "timeline");
}

// The layer texture is updated in place: a live edit redraws the shape raster only,
// a frame change the masks too; undoing either gives the golden back.
TEST_F(Screenshots, ViewportQcFollowsLiveEditsAndFrameChanges) {
  app::Editor& editor = fx.editor();
  editor.layers().qc = true;
  fx.host().settle(3);
  expectGolden(viewportImage(fx), "viewport_qc");
  ASSERT_TRUE(editor.canEdit());
  const Vec2 p = editor.shape().evaluate(10)[3];
  editor.pinPoint(3, {p.x + 15.0, p.y + 10.0});  // live: no re-run, the raster changes
  fx.host().frame();
  Image golden;
  ASSERT_TRUE(loadPng(sourcePath("tests/gui/golden/viewport_qc.png"), &golden));
  EXPECT_GT(compareImages(viewportImage(fx), golden, kTolerance).differing, 20) << "the QC layer shows the moved point";
  editor.liveDocument().project.edits(0).pins.clear();
  editor.touch();
  fx.host().frame();
  expectGolden(viewportImage(fx), "viewport_qc");
  editor.setFrame(11);
  fx.host().frame();
  EXPECT_GT(compareImages(viewportImage(fx), golden, kTolerance).differing, 20) << "frame 11 differs from frame 10";
  editor.setFrame(10);
  fx.host().frame();
  expectGolden(viewportImage(fx), "viewport_qc");
}

TEST_F(Screenshots, ViewportComplexMatchesGolden) {
  fx.editor().layers().complex = true;
  fx.editor().layers().shape = false;
  fx.host().settle(3);
  expectGolden(viewportImage(fx), "viewport_complex");
}

// A Bezier shape (the sample's anchors with known tangents, bezier_test_support.h): the curve,
// smooth anchors as dots and corners as squares, and the handles of two selected anchors.
TEST_F(Screenshots, ViewportBezierHandlesMatchesGolden) {
  ASSERT_TRUE(openAsBezier(fx, sourcePath("assets/sample"))) << fx.error();
  fx.editor().setFrame(10);
  fx.host().settle(3);
  ASSERT_TRUE(fx.editor().shape().isBezier());
  const std::set<int> selected = {3, 7};  // smooth, corner
  app::Editor& editor = fx.editor();
  editor.clearSelection();
  for (int point : selected) {
    const ImVec2 s = editor.viewport().view.toScreen(editor.shape().evaluate(10)[point]);
    ImGui::GetIO().KeyShift = true;
    fx.click(s);
    ImGui::GetIO().KeyShift = false;
  }
  ASSERT_EQ(editor.selection(), selected);
  // Closer, about the two: the handles are short at the fitted zoom.
  app::ViewportView& viewport = editor.viewport();
  const Polygon anchors = editor.shape().evaluate(10);
  const Vec2 middle = 0.5 * (anchors[3] + anchors[7]);
  viewport.view.zoom *= 2.5f;
  const ImVec2 at = viewport.view.toScreen(middle);
  viewport.view.pan.x += 0.5f * (viewport.canvas_min.x + viewport.canvas_max.x) - at.x;
  viewport.view.pan.y += 0.5f * (viewport.canvas_min.y + viewport.canvas_max.y) - at.y;
  editor.layers().transform_box = false;  // the handles alone (the box has its own golden)
  fx.mouseTo(0, 0, false);  // nothing hovered
  fx.host().settle(3);
  expectGolden(viewportImage(fx), "viewport_bezier");
}

TEST_F(Screenshots, WindowHasPanelsAndTimelineMarkersAtKeyframes) {
  fx.host().settle(3);
  const Image image = fx.capture();
  app::Editor& editor = fx.editor();
  // The viewer, the inspector and the timeline tile the window below the menu bar.
  const app::ViewportView& vp = editor.viewport();
  EXPECT_GT(vp.canvas_max.x - vp.canvas_min.x, 600);
  EXPECT_GT(vp.canvas_max.y - vp.canvas_min.y, 400);
  const std::uint8_t* inspector = image.at(image.width - 20, 300);
  const std::uint8_t* viewer = image.at(static_cast<int>(vp.canvas_min.x) + 4, static_cast<int>(vp.canvas_min.y) + 200);
  EXPECT_NE(inspector[0], viewer[0]) << "inspector and viewer backgrounds should differ";
  // A key marker (orange-yellow diamond) at every keyframe's position on the timeline.
  const app::TimelineView& tl = editor.timeline();
  const AnimatedShape& shape = editor.shape();
  ASSERT_GE(shape.keyframeCount(), 2);
  const double span = std::max(1, tl.track_last - tl.track_first);
  for (const Keyframe& k : shape.keyframes) {
    const int x = static_cast<int>(std::lround(tl.track_x0 + (k.frame - tl.track_first) / span * (tl.track_x1 - tl.track_x0)));
    const int y = static_cast<int>(std::lround(tl.keys_y));
    // Skip the playhead column (the current frame may be a key): look beside it.
    const std::uint8_t* p = image.at(k.frame == editor.frame() ? x + 2 : x, y);
    EXPECT_GT(p[0], 200) << "no key marker at frame " << k.frame;
    EXPECT_GT(p[1], 150) << "no key marker at frame " << k.frame;
    EXPECT_LT(p[2], 120) << "no key marker at frame " << k.frame;
  }
  // And none halfway between two keys that are far apart.
  for (std::size_t i = 0; i + 1 < shape.keyframes.size(); ++i) {
    const int a = shape.keyframes[i].frame, b = shape.keyframes[i + 1].frame;
    if (b - a < 3 || (a + b) / 2 == editor.frame()) continue;
    const double mid = 0.5 * (a + b);
    const int x = static_cast<int>(std::lround(tl.track_x0 + (mid - tl.track_first) / span * (tl.track_x1 - tl.track_x0)));
    const std::uint8_t* p = image.at(x, static_cast<int>(std::lround(tl.keys_y)));
    EXPECT_LT(p[0], 120) << "unexpected marker between frames " << a << " and " << b;
  }
}

}  // namespace
}  // namespace tutrace::test
