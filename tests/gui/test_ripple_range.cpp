// The ripple range set from the timeline on the bundled sample, with the mouse and the
// keyboard: the selected keys' span through the right-click menu or the Ripple panel,
// a drag along the Ripple row, the panel's numbers; a drag in the viewport then moves
// exactly the keys of the range, the falloff's keys by their weights, in one undo step
// that undo and redo restore exactly. Setting the range is a view setting, not an edit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "editor/edit_model.h"
#include "editor/keys.h"
#include "gui_test_support.h"
#include "screenshot_support.h"
#include "tutrace/shape_json.h"

namespace tutrace::test {
namespace {

class RippleRangeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    // Keys copied from frames (a polygon, untracked): the keys a drag leaves are exactly
    // as they were, not fitted again.
    ASSERT_EQ(runScript(fx, "set curve polygon\nset transform none\nset points untangled\n"), "");
    fx.host().settle(2);
    original = shapeToJson(editor().shape());
    undo_size = editor().undoStack().size();
    keys = keyFramesOf(editor().shape());
    ASSERT_GE(keys.size(), 6u);
  }
  app::Editor& editor() { return fx.editor(); }
  const app::TimelineView& timeline() { return editor().timeline(); }
  ImVec2 keyAt(double frame) { return ImVec2(timeline().xOf(frame), timeline().keys_y); }
  ImVec2 rippleRowAt(double frame) { return ImVec2(timeline().xOf(frame), timeline().ripple_y); }
  // A left drag from `a` to `b` in a few moves.
  void drag(ImVec2 a, ImVec2 b) {
    fx.mouseTo(a.x, a.y, false);
    fx.mouseTo(a.x, a.y, true);
    for (int i = 1; i <= 3; ++i) fx.mouseTo(a.x + (b.x - a.x) * i / 3, a.y + (b.y - a.y) * i / 3, true);
    fx.mouseTo(b.x, b.y, false);
  }
  // Box-selects the keys keys[i] to keys[j] along the key row.
  void boxSelectKeys(std::size_t i, std::size_t j) {
    drag(keyAt(keys[i] - 0.4), keyAt(0.5 * (keys[j] + keys[j + 1])));
    ASSERT_EQ(editor().keySelection().size(), j - i + 1);
  }
  // A right click on the timeline's error curve at `frame` (the menu opens there).
  void openMenuAt(double frame) {
    fx.rightClick(ImVec2(timeline().xOf(frame), timeline().keys_y + 80));
    ASSERT_TRUE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
  }
  // Types `value` into the panel field at `at` (a click selects its text) and leaves it.
  void typeInto(ImVec2 at, int value) {
    fx.click(at);
    for (char c : std::to_string(value)) ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
    fx.host().frame();
    fx.key(app::keys::kEnter);
  }
  void openPanel() {
    fx.click(timeline().ripple_at.button);
    ASSERT_TRUE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
  }
  void closePopup() {
    fx.click(ImVec2(ImGui::GetIO().DisplaySize.x - 5, ImGui::GetIO().DisplaySize.y - 5));  // the status bar
    ASSERT_FALSE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
  }
  // Drags point `point` of the current frame by (dx, dy) screen px; the image offset.
  Vec2 dragPoint(int point, float dx, float dy) {
    const ImVec2 s = editor().viewport().view.toScreen(editor().shape().evaluate(editor().frame())[point]);
    drag(s, ImVec2(s.x + dx, s.y + dy));
    const float zoom = editor().viewport().view.zoom;
    return {dx / zoom, dy / zoom};
  }
  // Undo gives the shape back as it was before the edit, redo `edited`.
  void expectExactUndoRedo(const std::string& edited) {
    editor().undo();
    fx.host().settle(2);
    EXPECT_EQ(shapeToJson(editor().shape()), original);
    editor().redo();
    fx.host().settle(2);
    EXPECT_EQ(shapeToJson(editor().shape()), edited);
  }
  EditorFixture fx;
  std::string original;
  std::size_t undo_size = 0;
  std::vector<int> keys;
};

TEST_F(RippleRangeTest, SelectedKeysBecomeTheRangeAndADragMovesItsKeysByTheirWeights) {
  const AnimatedShape before = editor().shape();
  boxSelectKeys(2, 3);
  openMenuAt(0.5 * (keys[0] + keys[1]));
  fx.click(timeline().menu_at.ripple_keys);
  ASSERT_TRUE(editor().ripple().has_value());
  EXPECT_EQ(*editor().ripple(), (app::RippleRange{keys[2], keys[3], 0}));
  // The falloff typed into the panel reaches the next key but one beyond the range.
  const int falloff = keys[4] - keys[3] + 1;
  openPanel();
  typeInto(timeline().ripple_at.falloff, falloff);
  closePopup();
  const app::RippleRange range{keys[2], keys[3], falloff};
  ASSERT_EQ(*editor().ripple(), range);
  EXPECT_EQ(editor().undoStack().size(), undo_size) << "the range is a view setting";
  EXPECT_EQ(shapeToJson(editor().shape()), original);

  editor().setFrame(keys[2]);
  editor().select({1});
  fx.host().settle(2);
  const Vec2 moved = dragPoint(1, 18.0f, -10.0f);
  fx.host().settle(2);
  const AnimatedShape& after = editor().shape();
  EXPECT_EQ(keyFramesOf(after), keys) << "the drag keys no other frame";
  int partly = 0;
  for (int k : keys) {
    const double w = app::rippleWeight(range, k);
    partly += w > 0.0 && w < 1.0;
    const Polygon was = before.evaluate(k), now = after.evaluate(k);
    EXPECT_NEAR(norm(now[1] - (was[1] + w * moved)), 0.0, 1e-3) << "key " << k << " weight " << w;
    for (std::size_t p = 0; p < now.size(); ++p) {
      if (p == 1) continue;
      EXPECT_NEAR(norm(now[p] - was[p]), 0.0, 1e-6) << "key " << k << " point " << p;
    }
  }
  EXPECT_GE(partly, 1) << "a key takes part of the drag";
  expectExactUndoRedo(shapeToJson(after));
  EXPECT_TRUE(editor().ripple().has_value()) << "undo leaves the range";
}

// A drag along the Ripple row spans the range either way round and keeps the falloff; a
// click there ends ripple editing; neither scrubs nor edits.
TEST_F(RippleRangeTest, ADragInTheRippleRowSpansTheRangeAndAClickEndsIt) {
  const int frame = editor().frame();
  drag(rippleRowAt(11), rippleRowAt(5));
  ASSERT_TRUE(editor().ripple().has_value());
  EXPECT_EQ(*editor().ripple(), (app::RippleRange{5, 11, 0}));
  EXPECT_EQ(editor().frame(), frame) << "the row does not scrub";
  openPanel();
  typeInto(timeline().ripple_at.falloff, 2);
  closePopup();
  drag(rippleRowAt(3), rippleRowAt(8));
  EXPECT_EQ(*editor().ripple(), (app::RippleRange{3, 8, 2}));
  fx.click(rippleRowAt(6));
  EXPECT_FALSE(editor().ripple().has_value());
  drag(rippleRowAt(7), rippleRowAt(9));
  EXPECT_EQ(*editor().ripple(), (app::RippleRange{7, 9, 2})) << "the falloff is remembered";
  EXPECT_EQ(editor().undoStack().size(), undo_size);
  EXPECT_EQ(shapeToJson(editor().shape()), original);
}

// The panel: on over the whole shot, FROM / TO typed (the other end follows), the
// selected keys' span; the menu's Ripple off.
TEST_F(RippleRangeTest, ThePanelSetsTheNumbersAndTheMenuEndsIt) {
  openPanel();
  fx.click(timeline().ripple_at.enabled);
  ASSERT_TRUE(editor().ripple().has_value());
  EXPECT_EQ(*editor().ripple(), (app::RippleRange{editor().firstFrame(), editor().lastFrame(), 0}));
  typeInto(timeline().ripple_at.from, 4);
  typeInto(timeline().ripple_at.to, 9);
  typeInto(timeline().ripple_at.falloff, 3);
  EXPECT_EQ(*editor().ripple(), (app::RippleRange{4, 9, 3}));
  typeInto(timeline().ripple_at.from, 12);
  EXPECT_EQ(*editor().ripple(), (app::RippleRange{12, 12, 3})) << "TO follows FROM";
  closePopup();
  boxSelectKeys(1, 2);
  openPanel();
  fx.click(timeline().ripple_at.selected_keys);
  EXPECT_EQ(*editor().ripple(), (app::RippleRange{keys[1], keys[2], 3}));
  closePopup();
  openMenuAt(0.5 * (keys[0] + keys[1]));
  fx.click(timeline().menu_at.ripple_off);
  EXPECT_FALSE(editor().ripple().has_value());
  EXPECT_EQ(editor().undoStack().size(), undo_size);
}

// A transform of the selection applies to the range as a drag does.
TEST_F(RippleRangeTest, ATransformAppliesToTheRangeInOneUndoStep) {
  const AnimatedShape before = editor().shape();
  drag(rippleRowAt(keys[1]), rippleRowAt(keys[3]));
  const app::RippleRange range = *editor().ripple();
  editor().setFrame(keys[2]);
  editor().select({0, 1, 2});
  app::SelectionTransform t;
  t.degrees = 10.0;
  t.scale = 1.2;
  editor().transformSelection(t);
  fx.host().settle(2);
  const AnimatedShape& after = editor().shape();
  const Polygon here_was = before.evaluate(keys[2]), here_now = after.evaluate(keys[2]);
  for (int k : keys)
    for (int p : {0, 1, 2}) {
      const Vec2 expected = before.evaluate(k)[p] + app::rippleWeight(range, k) * (here_now[p] - here_was[p]);
      EXPECT_NEAR(norm(after.evaluate(k)[p] - expected), 0.0, 1e-6) << "key " << k << " point " << p;
    }
  expectExactUndoRedo(shapeToJson(after));
}

// The range drawn: its band behind the keys and its weight profile in the Ripple row,
// full over the selected keys' span and ramping down over the falloff.
TEST_F(RippleRangeTest, TimelineWithRippleRangeMatchesGolden) {
  editor().setFrame(10);
  boxSelectKeys(2, 3);
  openMenuAt(0.5 * (keys[0] + keys[1]));
  fx.click(timeline().menu_at.ripple_keys);
  openPanel();
  typeInto(timeline().ripple_at.falloff, 3);
  closePopup();
  editor().setFrame(10);
  fx.mouseTo(0, 0, false);
  fx.host().settle(3);
  const Image whole = fx.capture();
  const int top = static_cast<int>(timeline().keys_y) - 50;
  expectGolden(whole.crop(0, top, whole.width, std::min(whole.height - top, 150)), "timeline_ripple_range");
}

}  // namespace
}  // namespace tutrace::test
