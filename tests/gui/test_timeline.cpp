// The timeline's key edits on the bundled sample, driven by action scripts and by the
// mouse and keyboard: selecting keys (click, Shift-click, box), moving them in time,
// deleting them, copying the shape of one frame onto another, zoom and pan, each item
// of the right-click menu clicked; every edit is one undo step that undo and redo
// restore exactly. The key diamonds grow with the UI scale.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "editor/keys.h"
#include "gui_test_support.h"
#include "host/action_script.h"
#include "tutrace/shape_json.h"

namespace tutrace::test {
namespace {

class Timeline : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    fx.host().settle(2);
    original = shapeJson();
    keys = keyFrames();
    ASSERT_GE(keys.size(), 4u);
  }
  app::Editor& editor() { return fx.editor(); }
  const app::TimelineView& timeline() { return editor().timeline(); }
  std::string shapeJson() { return shapeToJson(editor().shape()); }
  std::string run(const std::string& text) { return runScript(fx, text); }
  std::vector<int> keyFrames() { return keyFramesOf(editor().shape()); }
  bool isKey(int frame) { return std::count(keys.begin(), keys.end(), frame) > 0; }
  // A key of the sample whose next `room` frames have no key, after the first key.
  int keyWithRoom(int room) {
    for (std::size_t i = 1; i + 1 < keys.size(); ++i)
      if (keys[i + 1] - keys[i] > room) return keys[i];
    return -1;
  }
  ImVec2 keyAt(double frame) { return ImVec2(timeline().xOf(frame), timeline().keys_y); }
  // A right click in the key row at `frame`: the menu opens, the playhead goes there.
  void openMenuAt(double frame) {
    fx.rightClick(keyAt(frame));
    ASSERT_TRUE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
  }
  // A click on a menu item (its centre in the last draw); the menu closes.
  void clickItem(ImVec2 item) {
    ASSERT_GT(item.x, 0.0f) << "the item was not drawn";
    fx.click(item);
    fx.host().settle(2);
    EXPECT_FALSE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
  }
  // Frame `to` is a key with the `copied` shape.
  void expectPastedKey(int to, const Polygon& copied) {
    const std::vector<int> now = keyFrames();
    EXPECT_EQ(std::count(now.begin(), now.end(), to), 1) << "the pasted shape is a key";
    const Polygon pasted = editor().shape().evaluate(to);
    ASSERT_EQ(pasted.size(), copied.size());
    for (std::size_t i = 0; i < pasted.size(); ++i) {
      EXPECT_NEAR(pasted[i].x, copied[i].x, 1e-6) << i;
      EXPECT_NEAR(pasted[i].y, copied[i].y, 1e-6) << i;
    }
  }
  // Undo gives the sample's shape back, redo `edited`.
  void expectExactUndoRedo(const std::string& edited) {
    ASSERT_EQ(run("undo\n"), "");
    EXPECT_EQ(shapeJson(), original);
    ASSERT_EQ(run("redo\n"), "");
    EXPECT_EQ(shapeJson(), edited);
  }
  EditorFixture fx;
  std::string original;
  std::vector<int> keys;
};

TEST_F(Timeline, ParserReadsTheKeyActions) {
  const app::ParsedScript s = app::parseActionScript("key-select 3 9\nkey-select\nkey-shift -2\nkeys-delete\ncopy\npaste 7\n");
  ASSERT_EQ(s.error, "");
  ASSERT_EQ(s.actions.size(), 6u);
  EXPECT_EQ(s.actions[0].indices, (std::vector<int>{3, 9}));
  EXPECT_TRUE(s.actions[1].indices.empty());
  EXPECT_EQ(s.actions[2].numbers, (std::vector<double>{-2}));
  EXPECT_EQ(s.actions[5].kind, app::Action::Kind::Paste);
  EXPECT_NE(app::parseActionScript("key-shift 1.5\n").error.find("not a whole number"), std::string::npos);
  EXPECT_NE(app::parseActionScript("paste\n").error.find("expected 'paste F'"), std::string::npos);
}

TEST_F(Timeline, KeyShiftMovesTheSelectedKeysTogetherInOneUndoStep) {
  const int a = keyWithRoom(2);
  ASSERT_GE(a, 0);
  const Polygon at_a = editor().shape().evaluate(a);
  ASSERT_EQ(run("key-select " + std::to_string(a) + "\nkey-shift 1\n"), "");
  const std::vector<int> moved = keyFrames();
  EXPECT_EQ(std::count(moved.begin(), moved.end(), a), 0);
  EXPECT_EQ(std::count(moved.begin(), moved.end(), a + 1), 1);
  EXPECT_EQ(editor().keySelection(), (std::set<int>{a + 1}));
  const Polygon now = editor().shape().evaluate(a + 1);
  for (std::size_t i = 0; i < now.size(); ++i) EXPECT_NEAR(now[i].x, at_a[i].x, 1e-6) << i;
  expectExactUndoRedo(shapeJson());
  // Two keys at once.
  int b = -1;
  for (int k : keys)
    if (k > a && !isKey(k + 1) && k + 1 <= editor().lastFrame()) { b = k; break; }
  ASSERT_GE(b, 0);
  ASSERT_EQ(run("undo\nkey-select " + std::to_string(a) + " " + std::to_string(b) + "\nkey-shift 1\n"), "");
  EXPECT_EQ(editor().keySelection(), (std::set<int>{a + 1, b + 1}));
  const std::string two = shapeJson();
  ASSERT_EQ(run("undo\n"), "");
  EXPECT_EQ(shapeJson(), original) << "one undo step for both keys";
  ASSERT_EQ(run("redo\n"), "");
  EXPECT_EQ(shapeJson(), two);
}

TEST_F(Timeline, AShiftOntoAKeyThatStaysIsRefusedAndChangesNothing) {
  const std::string script = "key-select " + std::to_string(keys[1]) + "\nkey-shift " +
                             std::to_string(keys[2] - keys[1]) + "\n";
  EXPECT_NE(run(script).find("already has a key"), std::string::npos);
  EXPECT_EQ(shapeJson(), original);
  EXPECT_FALSE(editor().undoStack().canUndo());
  EXPECT_NE(run("key-select " + std::to_string(keys[0] + 1) + "\n").find("no key on frame"), std::string::npos);
}

TEST_F(Timeline, KeysDeleteDeletesTheSelectionInOneUndoStep) {
  ASSERT_EQ(run("key-select " + std::to_string(keys[1]) + " " + std::to_string(keys[2]) + "\nkeys-delete\n"), "");
  const std::vector<int> left = keyFrames();
  EXPECT_EQ(std::count(left.begin(), left.end(), keys[1]), 0);
  EXPECT_EQ(std::count(left.begin(), left.end(), keys[2]), 0);
  EXPECT_TRUE(editor().keySelection().empty());
  expectExactUndoRedo(shapeJson());
  // Every key selected: one stays.
  std::string all = "undo\nkey-select";
  for (int k : keys) all += " " + std::to_string(k);
  EXPECT_NE(run(all + "\nkeys-delete\n").find("at least one key"), std::string::npos);
}

TEST_F(Timeline, CopyAndPasteMakeAKeyOfTheCopiedShape) {
  const int from = keys[1], to = keyWithRoom(3) + 2;
  ASSERT_FALSE(isKey(to));
  const Polygon copied = editor().shape().evaluate(from);
  ASSERT_EQ(run("frame " + std::to_string(from) + "\ncopy\npaste " + std::to_string(to) + "\n"), "");
  EXPECT_EQ(editor().frame(), to);
  expectPastedKey(to, copied);
  expectExactUndoRedo(shapeJson());
  EXPECT_NE(run("undo\nundo\n").find("nothing to undo"), std::string::npos);
}

// The mouse: a click picks a key, Shift-click adds one, a plain click on empty row
// space clears and seeks, a box over the row picks what it spans.
TEST_F(Timeline, ClickShiftClickAndBoxSelectKeys) {
  fx.click(keyAt(keys[1]));
  EXPECT_EQ(editor().keySelection(), (std::set<int>{keys[1]}));
  ImGui::GetIO().KeyShift = true;
  fx.click(keyAt(keys[3]));
  ImGui::GetIO().KeyShift = false;
  EXPECT_EQ(editor().keySelection(), (std::set<int>{keys[1], keys[3]}));
  const int empty = keyWithRoom(2) + 1;
  fx.click(keyAt(empty));
  EXPECT_TRUE(editor().keySelection().empty());
  EXPECT_EQ(editor().frame(), empty);
  // A box from before key 0 to between keys 2 and 3.
  const ImVec2 a = keyAt(keys[0] - 0.4), b = keyAt(0.5 * (keys[2] + keys[3]));
  fx.mouseTo(a.x, a.y, false);
  fx.mouseTo(a.x, a.y, true);
  fx.mouseTo(0.5f * (a.x + b.x), a.y, true);
  fx.mouseTo(b.x, b.y, true);
  fx.mouseTo(b.x, b.y, false);
  EXPECT_EQ(editor().keySelection(), (std::set<int>{keys[0], keys[1], keys[2]}));
  EXPECT_EQ(shapeJson(), original) << "selecting keys edits nothing";
}

TEST_F(Timeline, DraggingAKeyMovesItByWholeFramesInOneUndoStep) {
  const int key = keyWithRoom(3);
  ASSERT_GE(key, 0);
  const ImVec2 at = keyAt(key);
  const float per_frame = timeline().xOf(key + 1) - at.x;
  fx.mouseTo(at.x, at.y, false);
  fx.mouseTo(at.x, at.y, true);
  fx.mouseTo(at.x + 0.8f * per_frame, at.y, true);
  fx.mouseTo(at.x + 2.2f * per_frame, at.y + 3, true);  // snaps to 2 frames
  fx.mouseTo(at.x + 2.2f * per_frame, at.y + 3, false);
  fx.host().settle(2);
  const std::vector<int> now = keyFrames();
  EXPECT_EQ(std::count(now.begin(), now.end(), key), 0);
  EXPECT_EQ(std::count(now.begin(), now.end(), key + 2), 1);
  EXPECT_EQ(editor().keySelection(), (std::set<int>{key + 2}));
  expectExactUndoRedo(shapeJson());
}

TEST_F(Timeline, ADragOntoAnotherKeyStopsBeforeIt) {
  const int key = keys[1], next = keys[2];
  const ImVec2 at = keyAt(key), onto = keyAt(next);
  fx.mouseTo(at.x, at.y, false);
  fx.mouseTo(at.x, at.y, true);
  fx.mouseTo(onto.x, at.y, true);
  fx.mouseTo(onto.x, at.y, false);
  fx.host().settle(2);
  const std::vector<int> now = keyFrames();
  EXPECT_EQ(std::count(now.begin(), now.end(), next), 1) << "the key that stays is still there";
  if (next - key > 1) {
    EXPECT_EQ(std::count(now.begin(), now.end(), next - 1), 1) << "the dragged key stopped before it";
  }
}

// Delete over the timeline deletes the selected keys, not the selected points; Ctrl+C
// and Ctrl+V copy the shape from one frame to another.
TEST_F(Timeline, DeleteOverTheTimelineAndCtrlCCtrlV) {
  editor().select({0, 1});
  const int points = editor().shape().vertexCount();
  fx.click(keyAt(keys[2]));
  const ImVec2 at = keyAt(keys[2]);
  fx.mouseTo(at.x, at.y + 30, false);  // still over the timeline
  fx.key(app::keys::kDelete);
  fx.host().settle(2);
  const std::vector<int> left = keyFrames();
  EXPECT_EQ(std::count(left.begin(), left.end(), keys[2]), 0);
  EXPECT_EQ(editor().shape().vertexCount(), points) << "the selected points stay";
  const std::string deleted = shapeJson();
  expectExactUndoRedo(deleted);
  ASSERT_EQ(run("undo\n"), "");

  const int from = keys[1], to = keyWithRoom(3) + 2;
  editor().setFrame(from);
  fx.key(app::keys::letter('C'), /*ctrl=*/true);
  const Polygon copied = editor().shape().evaluate(from);
  editor().setFrame(to);
  fx.key(app::keys::letter('V'), /*ctrl=*/true);
  fx.host().settle(2);
  const Polygon pasted = editor().shape().evaluate(to);
  for (std::size_t i = 0; i < pasted.size(); ++i) EXPECT_NEAR(pasted[i].y, copied[i].y, 1e-6) << i;
  expectExactUndoRedo(shapeJson());
}

// The wheel zooms about the frame under the mouse; a middle drag pans; the view stays
// inside the sequence.
TEST_F(Timeline, WheelZoomsAboutTheMouseAndMiddleDragPans) {
  ImGuiIO& io = ImGui::GetIO();
  const double full = timeline().view_last - timeline().view_first;
  const ImVec2 at = keyAt(12);
  fx.mouseTo(at.x, at.y, false);
  io.MouseWheel = 2.0f;
  fx.host().frame();
  io.MouseWheel = 0.0f;
  fx.host().frame();
  const double span = timeline().view_last - timeline().view_first;
  EXPECT_LT(span, full * 0.7);
  EXPECT_NEAR(timeline().frameAt(at.x), 12.0, 0.01) << "the frame under the mouse stays put";
  const double before = timeline().view_first;
  io.MouseDown[2] = true;
  fx.host().frame();
  fx.mouseTo(at.x - 40, at.y, false);
  fx.mouseTo(at.x - 80, at.y, false);
  io.MouseDown[2] = false;
  fx.host().frame();
  EXPECT_GT(timeline().view_first, before) << "dragging left shows later frames";
  EXPECT_LE(timeline().view_last, timeline().track_last + 1e-9);
  EXPECT_NEAR(timeline().view_last - timeline().view_first, span, 1e-9);
  EXPECT_EQ(shapeJson(), original);
}

TEST_F(Timeline, RightClickOnAKeySelectsItAndOpensTheMenu) {
  fx.rightClick(keyAt(keys[2]));
  EXPECT_TRUE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
  EXPECT_EQ(editor().keySelection(), (std::set<int>{keys[2]}));
  EXPECT_EQ(editor().frame(), keys[2]);
  const ImVec2 away(ImGui::GetIO().DisplaySize.x - 5, ImGui::GetIO().DisplaySize.y - 5);
  fx.click(away);
  EXPECT_FALSE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
}

// The right-click menu's items, each clicked: Set key here keys the frame under the
// mouse, Delete keys deletes the selected ones, Copy and Paste copy the shape from one
// frame to another, Select all keys selects every key; each edit one undo step.
TEST_F(Timeline, MenuSetKeyHereKeysTheFrameUnderTheMouse) {
  const int frame = keyWithRoom(3) + 2;
  ASSERT_FALSE(isKey(frame));
  openMenuAt(frame);
  EXPECT_EQ(editor().frame(), frame);
  clickItem(timeline().menu_at.set_key);
  const std::vector<int> now = keyFrames();
  EXPECT_EQ(std::count(now.begin(), now.end(), frame), 1);
  EXPECT_EQ(now.size(), keys.size() + 1);
  expectExactUndoRedo(shapeJson());
}

TEST_F(Timeline, MenuDeleteKeysDeletesTheSelectedKeys) {
  fx.click(keyAt(keys[1]));
  ImGui::GetIO().KeyShift = true;
  fx.click(keyAt(keys[3]));
  ImGui::GetIO().KeyShift = false;
  ASSERT_EQ(editor().keySelection(), (std::set<int>{keys[1], keys[3]}));
  openMenuAt(keys[3]);  // on a selected key: the selection stays
  EXPECT_EQ(editor().keySelection(), (std::set<int>{keys[1], keys[3]}));
  clickItem(timeline().menu_at.delete_keys);
  std::vector<int> expected = keys;
  std::erase(expected, keys[1]);
  std::erase(expected, keys[3]);
  EXPECT_EQ(keyFrames(), expected);
  EXPECT_TRUE(editor().keySelection().empty());
  expectExactUndoRedo(shapeJson());
}

TEST_F(Timeline, MenuCopyAndPasteCopyTheShapeToAnotherFrame) {
  const int from = keys[1], to = keyWithRoom(3) + 2;
  ASSERT_FALSE(isKey(to));
  const Polygon copied = editor().shape().evaluate(from);
  openMenuAt(from);
  clickItem(timeline().menu_at.copy);
  EXPECT_EQ(shapeJson(), original) << "copying edits nothing";
  EXPECT_FALSE(editor().undoStack().canUndo());
  openMenuAt(to);
  EXPECT_EQ(editor().frame(), to);
  clickItem(timeline().menu_at.paste);
  expectPastedKey(to, copied);
  expectExactUndoRedo(shapeJson());
}

TEST_F(Timeline, MenuSelectAllKeysSelectsEveryKey) {
  openMenuAt(keyWithRoom(2) + 1);
  clickItem(timeline().menu_at.select_all);
  EXPECT_EQ(editor().keySelection(), std::set<int>(keys.begin(), keys.end()));
  EXPECT_EQ(shapeJson(), original);
  EXPECT_FALSE(editor().undoStack().canUndo()) << "selecting keys is not an edit";
}

// The rows of the timeline grow with the UI scale, and its key diamonds with them.
// Measured in the picture: the key colour's pixels around a key, and its widest run.
TEST(TimelineScale, KeyDiamondsDoubleAtUiScale2) {
  EditorFixture fx(1280, 800);
  ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
  app::Editor& editor = fx.editor();
  const std::vector<int> keys = keyFramesOf(editor.shape());
  ASSERT_GE(keys.size(), 2u);
  const int key = keys[1];
  editor.setFrame(key == editor.lastFrame() ? editor.firstFrame() : editor.lastFrame());  // the playhead away
  auto diamond = [&](float* width, float* area) {
    fx.mouseTo(0, 0, false);
    fx.host().settle(3);
    const app::TimelineView& tl = editor.timeline();
    const Image whole = fx.capture();
    const int cx = static_cast<int>(std::lround(tl.xOf(key))), cy = static_cast<int>(std::lround(tl.keys_y));
    auto keyColoured = [&](int x, int y) {
      const std::uint8_t* p = whole.at(x, y);
      return std::abs(p[0] - 255) < 24 && std::abs(p[1] - 196) < 24 && std::abs(p[2] - 40) < 24;
    };
    ASSERT_TRUE(keyColoured(cx, cy)) << "no diamond at the key";
    int x0 = cx, x1 = cx;
    while (keyColoured(x0 - 1, cy)) --x0;
    while (keyColoured(x1 + 1, cy)) ++x1;
    *width = static_cast<float>(x1 - x0 + 1);
    const int reach = static_cast<int>(16 * editor.uiScale());
    int count = 0;
    for (int y = cy - reach; y <= cy + reach; ++y)
      for (int x = cx - reach; x <= cx + reach; ++x) count += keyColoured(x, y);
    *area = static_cast<float>(count);
  };
  float w1 = 0, a1 = 0, w2 = 0, a2 = 0;
  diamond(&w1, &a1);
  editor.setUiScale(2.0f);
  diamond(&w2, &a2);
  EXPECT_GE(w1, 6.0f);
  EXPECT_NEAR(w2 / w1, 2.0f, 0.25f) << w1 << " -> " << w2 << " px wide";
  EXPECT_NEAR(std::sqrt(a2 / a1), 2.0f, 0.25f) << a1 << " -> " << a2 << " px";
}

}  // namespace
}  // namespace tutrace::test
