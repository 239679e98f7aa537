// The transform box around the selected points, driven with the mouse on the bundled
// sample: a drag inside moves them, a corner scales and the rotation handle turns them
// about the box's centre, a dragged pivot is the one the next turn is about; each drag
// lands exactly where SelectionTransform's arithmetic puts the points, is one undo step,
// and undo and redo restore the shape exactly. The box's golden, its toggle, and its
// handles at UI scale 2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "editor/edit_model.h"
#include "editor/keys.h"
#include "editor/shortcuts.h"
#include "gui_test_support.h"
#include "screenshot_support.h"
#include "tutrace/shape_json.h"

namespace tutrace::test {
namespace {

using app::keys::letter;

class TransformBox : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    // Keys copied from frames (a polygon, untracked): a pinned point is its pin exactly.
    ASSERT_EQ(runScript(fx, "set curve polygon\nset transform none\nset points untangled\n"), "");
    fx.host().settle(2);
    // A key mid-shot: the points left out of the selection stay where they are.
    const std::vector<int> keys = keyFramesOf(editor().shape());
    ASSERT_GE(keys.size(), 3u);
    frame_ = keys[keys.size() / 2];
    editor().setFrame(frame_);
    const int n = editor().shape().vertexCount();
    ASSERT_GE(n, 8);
    selection_ = {0, n / 4, n / 2, 3 * n / 4};
    editor().select(selection_);
    fx.mouseTo(0, 0, false);
    fx.host().settle(2);
    ASSERT_TRUE(box().shown);
    before_ = editor().shape().evaluate(frame_);
    original_ = shapeToJson(editor().shape());
    undo_size_ = editor().undoStack().size();
  }
  app::Editor& editor() { return fx.editor(); }
  const app::TransformBoxState& box() { return editor().viewport().box; }
  Vec2 image(ImVec2 s) { return editor().viewport().view.toImage(s); }
  // The box's centre in image px: its first pivot.
  Vec2 centre() const {
    Vec2 lo = before_[static_cast<std::size_t>(*selection_.begin())], hi = lo;
    for (int p : selection_) {
      const Vec2 at = before_[static_cast<std::size_t>(p)];
      lo = {std::min(lo.x, at.x), std::min(lo.y, at.y)};
      hi = {std::max(hi.x, at.x), std::max(hi.y, at.y)};
    }
    return 0.5 * (lo + hi);
  }
  // A left drag from `a` to `b` in a few moves, released at `b`, with the image
  // positions of both (ImGui puts the mouse on whole pixels).
  void drag(ImVec2 a, ImVec2 b, Vec2* image_a = nullptr, Vec2* image_b = nullptr) {
    a = ImVec2(std::floor(a.x), std::floor(a.y));
    b = ImVec2(std::floor(b.x), std::floor(b.y));
    if (image_a) *image_a = image(a);
    if (image_b) *image_b = image(b);
    fx.mouseTo(a.x, a.y, false);
    fx.mouseTo(a.x, a.y, true);
    for (int i = 1; i <= 3; ++i) fx.mouseTo(a.x + (b.x - a.x) * i / 4, a.y + (b.y - a.y) * i / 4, true);
    fx.mouseTo(b.x, b.y, true);
    fx.mouseTo(b.x, b.y, false);
    fx.host().settle(2);
  }
  // The selected points where `t` about `pivot` puts them, the others where they were.
  void expectTransformed(const app::SelectionTransform& t, Vec2 pivot) {
    const Polygon after = editor().shape().evaluate(frame_);
    ASSERT_EQ(after.size(), before_.size());
    for (std::size_t p = 0; p < after.size(); ++p) {
      const Vec2 expected =
          selection_.count(static_cast<int>(p)) ? app::transformedPoint(t, pivot, before_[p]) : before_[p];
      EXPECT_EQ(after[p].x, expected.x) << "point " << p;
      EXPECT_EQ(after[p].y, expected.y) << "point " << p;
    }
  }
  // One undo step, which undo and redo take back and bring again exactly.
  void expectOneExactUndoStep() {
    EXPECT_EQ(editor().undoStack().size(), undo_size_ + 1);
    const std::string edited = shapeToJson(editor().shape());
    EXPECT_NE(edited, original_);
    fx.key(letter('Z'), /*ctrl=*/true);
    fx.host().settle(2);
    EXPECT_EQ(shapeToJson(editor().shape()), original_);
    fx.key(letter('Z'), /*ctrl=*/true, /*shift=*/true);
    fx.host().settle(2);
    EXPECT_EQ(shapeToJson(editor().shape()), edited);
  }
  // A place inside the box clear of the points, the pivot and the handles.
  ImVec2 insideClearOfEverything() {
    const app::ViewTransform& view = editor().viewport().view;
    const ImVec2 a = box().corner_at[0], b = box().corner_at[2];
    for (float fy = 0.2f; fy <= 0.8f; fy += 0.05f)
      for (float fx_ = 0.2f; fx_ <= 0.8f; fx_ += 0.05f) {
        const ImVec2 at(a.x + (b.x - a.x) * fx_, a.y + (b.y - a.y) * fy);
        bool clear = squaredDistance(at, box().pivot_at) > 20 * 20;
        for (const Vec2& p : before_) clear = clear && squaredDistance(at, view.toScreen(p)) > 20 * 20;
        if (clear) return at;
      }
    ADD_FAILURE() << "no clear place in the box";
    return a;
  }
  static float squaredDistance(ImVec2 a, ImVec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }
  static double degreesBetween(Vec2 from, Vec2 to) {
    // Counter-clockwise on screen (y down) is SelectionTransform's positive angle.
    return -(std::atan2(to.y, to.x) - std::atan2(from.y, from.x)) * (180.0 / 3.14159265358979323846);
  }

  EditorFixture fx;
  int frame_ = 0;
  std::set<int> selection_;
  Polygon before_;
  std::string original_;
  std::size_t undo_size_ = 0;
};

TEST_F(TransformBox, DraggingInsideMovesTheSelection) {
  const ImVec2 a = insideClearOfEverything(), b(a.x + 37, a.y - 21);
  Vec2 ia, ib;
  drag(a, b, &ia, &ib);
  app::SelectionTransform t;
  t.offset = ib - ia;
  expectTransformed(t, centre());
  expectOneExactUndoStep();
}

TEST_F(TransformBox, ACornerScalesAboutTheCentre) {
  const ImVec2 a = box().corner_at[2], b(a.x + 30, a.y + 22);
  const Vec2 pivot = centre();
  Vec2 ia, ib;
  drag(a, b, &ia, &ib);
  app::SelectionTransform t;
  t.scale = norm(ib - pivot) / norm(ia - pivot);
  EXPECT_GT(t.scale, 1.05);
  expectTransformed(t, pivot);
  expectOneExactUndoStep();
}

TEST_F(TransformBox, AnEdgeScalesUniformlyByItsAxis) {
  const ImVec2 a = box().edge_at[1], b(a.x - 25, a.y + 9);  // the right edge, inwards
  const Vec2 pivot = centre();
  Vec2 ia, ib;
  drag(a, b, &ia, &ib);
  app::SelectionTransform t;
  t.scale = (ib.x - pivot.x) / (ia.x - pivot.x);
  EXPECT_LT(t.scale, 0.95);
  expectTransformed(t, pivot);
  expectOneExactUndoStep();
}

TEST_F(TransformBox, TheRotationHandleTurnsAboutTheCentre) {
  const ImVec2 a = box().rotate_at, b(a.x + 60, a.y + 35);
  const Vec2 pivot = centre();
  Vec2 ia, ib;
  drag(a, b, &ia, &ib);
  app::SelectionTransform t;
  t.degrees = degreesBetween(ia - pivot, ib - pivot);
  EXPECT_LT(t.degrees, -20.0) << "clockwise on screen";
  expectTransformed(t, pivot);
  expectOneExactUndoStep();
}

TEST_F(TransformBox, AMovedPivotIsWhatTheNextTurnIsAbout) {
  const ImVec2 from = box().pivot_at, to(box().corner_at[0].x + 14, box().corner_at[0].y + 14);
  Vec2 image_from, image_to;
  drag(from, to, &image_from, &image_to);
  const Vec2 pivot = centre() + (image_to - image_from);
  EXPECT_EQ(editor().undoStack().size(), undo_size_) << "the pivot is not an edit";
  EXPECT_EQ(shapeToJson(editor().shape()), original_);
  const ImVec2 placed = editor().viewport().view.toScreen(pivot);
  EXPECT_NEAR(box().pivot_at.x, placed.x, 1e-3);
  EXPECT_NEAR(box().pivot_at.y, placed.y, 1e-3);
  const ImVec2 a = box().rotate_at, b(a.x - 40, a.y + 30);
  Vec2 ia, ib;
  drag(a, b, &ia, &ib);
  app::SelectionTransform t;
  t.degrees = degreesBetween(ia - pivot, ib - pivot);
  expectTransformed(t, pivot);
  // The pivot stays where it was put while the selection is the same.
  const ImVec2 kept = editor().viewport().view.toScreen(pivot);
  EXPECT_NEAR(box().pivot_at.x, kept.x, 1e-3);
  EXPECT_NEAR(box().pivot_at.y, kept.y, 1e-3);
  expectOneExactUndoStep();
  // Another selection starts again from its box's centre.
  editor().select({0, 1});
  fx.host().settle(2);
  EXPECT_GT(squaredDistance(box().pivot_at, kept), 4.0f);
}

// Shift held, a drag inside the box selects more points instead of moving them.
TEST_F(TransformBox, AShiftDragInsideTheBoxSelectsMore) {
  // The two points farthest apart: their box holds others.
  double farthest = 0;
  for (std::size_t i = 0; i < before_.size(); ++i)
    for (std::size_t j = i + 1; j < before_.size(); ++j)
      if (const double d = norm(before_[i] - before_[j]); d > farthest)
        farthest = d, selection_ = {static_cast<int>(i), static_cast<int>(j)};
  editor().select(selection_);
  fx.host().settle(2);
  const ImVec2 from = insideClearOfEverything();
  ImVec2 to = box().corner_at[0];
  for (const ImVec2& c : box().corner_at)
    if (squaredDistance(c, from) > squaredDistance(to, from)) to = c;
  to = ImVec2(to.x + (from.x < to.x ? 30.0f : -30.0f), to.y + (from.y < to.y ? 30.0f : -30.0f));  // past it
  std::set<int> expected = selection_;
  const app::ViewTransform& view = editor().viewport().view;
  const ImVec2 lo(std::min(from.x, to.x), std::min(from.y, to.y)), hi(std::max(from.x, to.x), std::max(from.y, to.y));
  for (std::size_t p = 0; p < before_.size(); ++p) {
    const ImVec2 s = view.toScreen(before_[p]);
    if (s.x >= std::floor(lo.x) && s.x <= std::floor(hi.x) && s.y >= std::floor(lo.y) && s.y <= std::floor(hi.y))
      expected.insert(static_cast<int>(p));
  }
  ASSERT_GT(expected.size(), selection_.size()) << "no other point in the box";
  ImGui::GetIO().KeyShift = true;
  drag(from, to);
  ImGui::GetIO().KeyShift = false;
  EXPECT_EQ(shapeToJson(editor().shape()), original_);
  EXPECT_EQ(editor().undoStack().size(), undo_size_);
  EXPECT_EQ(editor().selection(), expected);
}

TEST_F(TransformBox, TheShortcutTogglesTheBoxAndOnePointHasNone) {
  EXPECT_EQ(app::shortcutKeys("transform_box"), "T");
  fx.key(letter('T'));
  fx.host().frame();
  EXPECT_FALSE(box().shown);
  EXPECT_FALSE(editor().layers().transform_box);
  fx.key(letter('T'));
  fx.host().frame();
  EXPECT_TRUE(box().shown);
  editor().select({0});
  fx.host().frame();
  EXPECT_FALSE(box().shown);
}

TEST_F(TransformBox, HandlesGrowWithTheUiScale) {
  // The box's padding around the points and the rotation stem, in screen px.
  auto padding = [&] {
    float left = std::numeric_limits<float>::infinity();
    for (int p : selection_)
      left = std::min(left, editor().viewport().view.toScreen(before_[static_cast<std::size_t>(p)]).x);
    return left - box().corner_at[0].x;
  };
  const float pad = padding(), stem = box().edge_at[0].y - box().rotate_at.y;
  EXPECT_GT(pad, 5.0f);
  EXPECT_GT(stem, 10.0f);
  editor().setUiScale(2.0f);
  fx.host().settle(3);
  ASSERT_TRUE(box().shown);
  EXPECT_NEAR(padding(), 2 * pad, 1e-2);
  EXPECT_NEAR(box().edge_at[0].y - box().rotate_at.y, 2 * stem, 1e-2);
}

// The box on the sample's Bezier shape: four selected anchors, the box, its handles,
// the rotation stem and the pivot at its centre.
TEST(TransformBoxView, BoxOnTheSampleMatchesGolden) {
  EditorFixture fx;
  ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
  app::Editor& editor = fx.editor();
  editor.setFrame(10);
  const int n = editor.shape().vertexCount();
  ASSERT_GE(n, 8);
  editor.select({0, n / 4, n / 2, 3 * n / 4});
  fx.mouseTo(0, 0, false);
  fx.host().settle(3);
  ASSERT_TRUE(editor.viewport().box.shown);
  expectGolden(viewportImage(fx), "viewport_transform_box");
}

}  // namespace
}  // namespace tutrace::test
