// The complex debugger points at the failure: split, retired and repaired vertices
// marked on the complex, each crossing of the shape ringed where it is, key vertices
// picked under a control point, point numbers on demand, and the frame-pair list
// filtered to pairs with events. Goldens of the marks and of the whole window at
// 1024 x 640 (the side panel's lists unclipped).
#include <gtest/gtest.h>

#include <limits>

#include "editor/complex_marks.h"
#include "gui_test_support.h"
#include "screenshot_support.h"
#include "tutrace/pipeline.h"

namespace tutrace::test {
namespace {

class Debugger : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    fx.editor().setFrame(10);
    fx.editor().layers().complex = true;
    fx.host().settle(3);
  }
  const PipelineResult& result() { return fx.editor().selectedPart()->result; }
  int shapeFrame() { return fx.editor().frame() - fx.editor().selectedPart()->masks->first_frame; }
  EditorFixture fx;
};

TEST_F(Debugger, MarksFollowTheUntanglingsCounts) {
  const UntangleResult& u = *result().untangled;
  EXPECT_EQ(u.retired_cycle.vertexCount(), u.retired);
  EXPECT_EQ(static_cast<int>(u.repaired_vertices.size()), u.repaired);
  int splits = 0;
  for (int s : app::splitCounts(u.cycle)) splits += s;
  int split_marks = 0;
  for (int f = 0; f < result().complex->frameCount(); ++f)
    for (const app::ComplexMark& m : app::complexMarks(result(), f)) split_marks += m.kind == app::MarkKind::Split;
  EXPECT_EQ(split_marks, splits);
}

TEST(ComplexMarks, CrossingPointIsWhereTheEdgesMeet) {
  const Polygon bow = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};  // a bow tie: edges 0 and 2 cross at (5, 5)
  const std::vector<Vec2> points = app::crossingPoints(bow);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x, 5.0, 1e-12);
  EXPECT_NEAR(points[0].y, 5.0, 1e-12);
  EXPECT_TRUE(app::crossingPoints({{0, 0}, {10, 0}, {10, 10}, {0, 10}}).empty());
}

// A key vertex under a control point: a plain click selects the point, Alt+click picks
// the key vertex, and the debugger picks one by number too.
TEST_F(Debugger, KeyVertexIsPickedUnderAControlPoint) {
  app::Editor& editor = fx.editor();
  const Polygon points = editor.shape().evaluate(editor.frame());
  const Polygon& keys = result().complex->key_cycles[static_cast<std::size_t>(shapeFrame())];
  // The control point nearest a key vertex: fitted keys need not sit on one exactly.
  int point = -1, key = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < keys.size(); ++k)
    for (std::size_t i = 0; i < points.size(); ++i)
      if (const double d = distance(keys[k], points[i]); d < nearest)
        nearest = d, point = static_cast<int>(i), key = static_cast<int>(k);
  ASSERT_LT(nearest * editor.viewport().view.zoom, 5.0) << "a control point over a key vertex (within the 7 px pick radius)";
  const ImVec2 at = editor.viewport().view.toScreen(points[static_cast<std::size_t>(point)]);
  fx.click(at);  // on the point: it is as near as any key vertex
  EXPECT_EQ(editor.selection(), std::set<int>{point});
  EXPECT_LT(editor.pickedKeyVertex().frame, 0);
  ImGui::GetIO().KeyAlt = true;
  fx.click(at);
  ImGui::GetIO().KeyAlt = false;
  EXPECT_EQ(editor.pickedKeyVertex().frame, shapeFrame());
  EXPECT_NEAR(distance(keys[static_cast<std::size_t>(editor.pickedKeyVertex().key)], keys[static_cast<std::size_t>(key)]),
              0.0, 10.0 / editor.viewport().view.zoom);
}

TEST_F(Debugger, FramePairListShowsOnlyPairsWithEventsByDefault) {
  app::Editor& editor = fx.editor();
  editor.setSideTab(app::kComplexTab);
  fx.host().settle(2);
  const int filtered = editor.debugger().pairs_listed;
  editor.debugger().events_only = false;
  fx.host().frame();
  const int all = editor.debugger().pairs_listed;
  EXPECT_EQ(all, result().complex->frameCount() - 1);
  EXPECT_LT(filtered, all);
}

// The marks, a picked key vertex, point numbers and a crossing made by dragging a point
// across the shape.
TEST_F(Debugger, ViewportDebuggerMarksMatchesGolden) {
  app::Editor& editor = fx.editor();
  int marked = -1;  // a frame with a split
  for (int f = 1; f < result().complex->frameCount() && marked < 0; ++f)
    for (const app::ComplexMark& m : app::complexMarks(result(), f))
      if (m.kind == app::MarkKind::Split) marked = f;
  ASSERT_GE(marked, 0);
  editor.setFrame(marked + editor.selectedPart()->masks->first_frame);
  editor.layers().point_numbers = true;
  editor.pickKeyVertex(marked, 0);
  const Polygon points = editor.shape().evaluate(editor.frame());
  const int across = static_cast<int>(points.size()) / 2;
  const Vec2 opposite = points[static_cast<std::size_t>(across)];
  editor.pinPoint(0, opposite + 0.3 * (opposite - points[0]));  // past the far side: its edges cross the shape
  fx.mouseTo(0, 0, false);
  fx.host().settle(3);
  ASSERT_FALSE(app::crossingPoints(editor.shape().outline(editor.frame())).empty()) << "the drag made a crossing";
  expectGolden(viewportImage(fx), "viewport_debugger");
}

TEST(SmallWindow, Window1024x640MatchesGolden) {
  EditorFixture fx(1024, 640);
  ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
  fx.editor().setFrame(10);
  fx.host().settle(3);
  const Image whole = fx.capture();
  ASSERT_EQ(whole.width, 1024);
  ASSERT_EQ(whole.height, 640);
  expectGolden(whole, "window_1024x640");
}

}  // namespace
}  // namespace tutrace::test
