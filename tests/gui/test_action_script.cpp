// Action scripts: the parser refuses bad lines naming them, and scripts drive the
// editor's edits on the bundled sample with exact undo and redo; the headless
// command exits 2 naming a failing line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "../core/cli_test_support.h"
#include "../core/mask_test_support.h"
#include "editor/edit_model.h"
#include "editor/keys.h"
#include "gui_test_support.h"
#include "host/action_script.h"
#include "tutrace/shape_json.h"

namespace tutrace::test {
namespace {

using app::Action;

TEST(ActionScriptParser, ReadsEveryActionSkippingCommentsAndBlankLines) {
  const app::ParsedScript s = app::parseActionScript(
      "# a comment\n\nframe 4\nselect 0 2 5  # trailing comment\ndrag 1.5 -2\ntransform 90 2\n"
      "transform 10 1 30 40\ndelete-points\nadd-point 3 0.25\nkey-move 2 6\nkey-delete 6\nset d_max 4\n"
      "undo\nredo\nexport json out.json\nscreenshot a.png\nsave p.tutrace\n");
  ASSERT_EQ(s.error, "");
  ASSERT_EQ(s.actions.size(), 15u);
  EXPECT_EQ(s.actions[0].kind, Action::Kind::Frame);
  EXPECT_EQ(s.actions[0].line, 3);
  EXPECT_EQ(s.actions[1].indices, (std::vector<int>{0, 2, 5}));
  EXPECT_EQ(s.actions[2].numbers, (std::vector<double>{1.5, -2}));
  EXPECT_EQ(s.actions[4].numbers.size(), 4u);
  EXPECT_EQ(s.actions[6].numbers, (std::vector<double>{3, 0.25}));
  EXPECT_EQ(s.actions[9].key, "d_max");
  EXPECT_EQ(s.actions[9].value, "4");
  EXPECT_EQ(s.actions[12].key, "json");
  EXPECT_EQ(s.actions[12].path, "out.json");
  EXPECT_EQ(s.actions[13].path, "a.png");
  EXPECT_EQ(s.actions[14].kind, Action::Kind::Save);
}

TEST(ActionScriptParser, RefusesABadLineNamingIt) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"frame 1\njump 3\n", "line 2: unknown action 'jump'"},
      {"frame\n", "line 1: expected 'frame N'"},
      {"\nframe 1.5\n", "line 2: '1.5' is not a whole number"},
      {"select 1 -2\n", "line 1: '-2' is not a whole number"},
      {"drag 1 x\n", "line 1: 'x' is not a number"},
      {"drag 1 nan\n", "line 1: 'nan' is not a number"},
      {"transform 10 1 5\n", "line 1: expected 'transform ROT_DEG SCALE [PIVOT_X PIVOT_Y]'"},
      {"undo now\n", "line 1: expected 'undo'"},
      {"export json\n", "line 1: expected 'export FORMAT PATH'"},
  };
  for (const auto& [text, says] : cases) {
    const app::ParsedScript s = app::parseActionScript(text);
    EXPECT_NE(s.error.find(says), std::string::npos) << text << " -> " << s.error;
  }
}

class ActionScript : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    fx.host().settle(2);
    original = shapeJson();
  }
  app::Editor& editor() { return fx.editor(); }
  std::string shapeJson() { return shapeToJson(editor().shape()); }
  std::string run(const std::string& text) {
    const app::ParsedScript s = app::parseActionScript(text);
    if (!s.error.empty()) return s.error;
    return app::runActionScript(fx.host(), s.actions);
  }
  std::vector<int> keyFrames() {
    std::vector<int> frames;
    for (const Keyframe& k : editor().shape().keyframes) frames.push_back(k.frame);
    return frames;
  }
  EditorFixture fx;
  std::string original;
};

TEST_F(ActionScript, DragMovesTheSelectionAndUndoRedoAreExact) {
  const Polygon before = editor().shape().evaluate(7);
  ASSERT_EQ(run("frame 7\nselect 0 1\ndrag 6 -4\n"), "");
  const Polygon after = editor().shape().evaluate(7);
  for (int p : {0, 1}) {
    EXPECT_NEAR(after[p].x, before[p].x + 6, 1e-9) << p;
    EXPECT_NEAR(after[p].y, before[p].y - 4, 1e-9) << p;
  }
  const std::string dragged = shapeJson();
  ASSERT_EQ(run("undo\n"), "");
  EXPECT_EQ(shapeJson(), original);
  ASSERT_EQ(run("redo\n"), "");
  EXPECT_EQ(shapeJson(), dragged);
}

TEST_F(ActionScript, TransformRotatesAndScalesAboutThePivot) {
  const Polygon before = editor().shape().evaluate(5);
  const Vec2 pivot{100, 80};
  ASSERT_EQ(run("frame 5\nselect 0 3\ntransform 90 2 100 80\n"), "");
  const Polygon after = editor().shape().evaluate(5);
  for (int p : {0, 3}) {
    const Vec2 d = before[p] - pivot;  // 90 degrees counter-clockwise on screen (y down), twice as far
    EXPECT_NEAR(after[p].x, pivot.x + 2 * d.y, 1e-6) << p;
    EXPECT_NEAR(after[p].y, pivot.y - 2 * d.x, 1e-6) << p;
  }
  ASSERT_EQ(run("undo\n"), "");
  EXPECT_EQ(shapeJson(), original);
}

TEST_F(ActionScript, TransformAboutTheCentroidKeepsTheCentroid) {
  const Polygon before = editor().shape().evaluate(5);
  ASSERT_EQ(run("frame 5\nselect 1 2 4\ntransform 33 0.5\n"), "");
  const Polygon after = editor().shape().evaluate(5);
  Vec2 a{}, b{};
  for (int p : {1, 2, 4}) a = a + before[p], b = b + after[p];
  EXPECT_NEAR(a.x, b.x, 1e-6);
  EXPECT_NEAR(a.y, b.y, 1e-6);
}

TEST_F(ActionScript, KeyDeleteAndKeyMoveAreOneUndoStepEach) {
  const std::vector<int> keys = keyFrames();
  ASSERT_GE(keys.size(), 3u);
  const int key = keys[1];
  ASSERT_EQ(run("key-delete " + std::to_string(key) + "\n"), "");
  const std::vector<int> deleted = keyFrames();
  EXPECT_EQ(std::count(deleted.begin(), deleted.end(), key), 0);
  ASSERT_EQ(run("undo\n"), "");
  EXPECT_EQ(shapeJson(), original);
  // Moved with its points: the moved key is the old key's shape.
  const Polygon at_key = editor().shape().evaluate(key);
  const int to = key + 1;
  ASSERT_EQ(std::count(keys.begin(), keys.end(), to), 0) << "the sample's keys changed";
  ASSERT_EQ(run("key-move " + std::to_string(key) + " " + std::to_string(to) + "\n"), "");
  const std::vector<int> moved = keyFrames();
  EXPECT_EQ(std::count(moved.begin(), moved.end(), key), 0);
  EXPECT_EQ(std::count(moved.begin(), moved.end(), to), 1);
  const Polygon at_new = editor().shape().evaluate(to);
  ASSERT_EQ(at_new.size(), at_key.size());
  for (std::size_t i = 0; i < at_key.size(); ++i) EXPECT_NEAR(norm(at_new[i] - at_key[i]), 0.0, 1e-9) << i;
  ASSERT_EQ(run("undo\n"), "");
  EXPECT_EQ(shapeJson(), original);
  // Onto another key: refused, naming the line.
  const std::string refused = run("\nkey-move " + std::to_string(keys[0]) + " " + std::to_string(keys[2]) + "\n");
  EXPECT_NE(refused.find("line 2: frame " + std::to_string(keys[2]) + " already has a key"), std::string::npos) << refused;
  EXPECT_EQ(shapeJson(), original);
}

TEST_F(ActionScript, DeletePointsRemovesThemFromEveryKeyAndUndoIsExact) {
  const AnimatedShape before = editor().shape();
  const int n = before.vertexCount();
  ASSERT_GT(n, 5);
  ASSERT_EQ(run("frame 4\nselect 1 3\ndelete-points\n"), "");
  const AnimatedShape& after = editor().shape();
  EXPECT_EQ(after.vertexCount(), n - 2);
  for (const Keyframe& k : after.keyframes) EXPECT_EQ(static_cast<int>(k.points.size()), n - 2) << k.frame;
  EXPECT_TRUE(editor().selection().empty());
  // Nothing else moves: the other points are where they were on every frame.
  for (int f = before.first_frame; f <= before.last_frame; ++f) {
    const Polygon was = before.evaluate(f), is = after.evaluate(f);
    for (int p = 0, q = 0; p < n; ++p)
      if (p != 1 && p != 3) {
        EXPECT_NEAR(norm(is[q++] - was[p]), 0.0, 1e-9) << f << " " << p;
      }
  }
  const std::string deleted = shapeJson();
  ASSERT_EQ(run("undo\n"), "");
  EXPECT_EQ(shapeJson(), original);
  ASSERT_EQ(run("redo\n"), "");
  EXPECT_EQ(shapeJson(), deleted);
  // Saved and opened again: the same shape.
  testing::TempDir dir;
  ASSERT_TRUE(editor().saveProject(dir.file("p.tutrace")));
  ASSERT_TRUE(editor().openProject(dir.file("p.tutrace")));
  fx.host().settle(2);
  EXPECT_EQ(shapeJson(), deleted);
  // All but two: refused, the shape unchanged.
  std::string all_but_two = "frame 4\nselect";
  for (int p = 0; p + 2 < editor().shape().vertexCount(); ++p) all_but_two += " " + std::to_string(p);
  EXPECT_NE(run(all_but_two + "\ndelete-points\n").find("line 3: a shape keeps at least 3 points"), std::string::npos);
  EXPECT_EQ(shapeJson(), deleted);
}

TEST_F(ActionScript, DeleteInTheViewportDeletesTheSelectedPoints) {
  const int n = editor().shape().vertexCount();
  ASSERT_EQ(run("frame 4\nselect 2\n"), "");
  fx.key(app::keys::kDelete);
  fx.host().settle(2);
  EXPECT_EQ(editor().shape().vertexCount(), n - 1);
  editor().undo();
  fx.host().settle(2);
  EXPECT_EQ(shapeJson(), original);
}

TEST_F(ActionScript, SetChangesAParameterAndUndoRestoresIt) {
  const double before = editor().document().project.params.contour.d_max;
  ASSERT_EQ(run("set d_max 5\n"), "");
  EXPECT_EQ(editor().document().project.params.contour.d_max, 5.0);
  ASSERT_EQ(run("undo\n"), "");
  EXPECT_EQ(editor().document().project.params.contour.d_max, before);
  EXPECT_EQ(shapeJson(), original);
  EXPECT_NE(run("set d_max -3\n").find("line 1: d_max"), std::string::npos);
  EXPECT_NE(run("set no_such 1\n").find("no parameter 'no_such'"), std::string::npos);
}

TEST_F(ActionScript, SelectionIsNotAnUndoStep) {
  const std::size_t entries = editor().undoStack().size();
  ASSERT_EQ(run("select 0 1 2\nframe 3\n"), "");
  EXPECT_EQ(editor().undoStack().size(), entries);
  EXPECT_NE(run("select 9999\n").find("line 1: no point 9999"), std::string::npos);
}

TEST(ActionScriptCommand, ExportsScreenshotsAndExitsTwoNamingAFailingLine) {
  testing::TempDir dir;
  const std::string sample = testing::shellQuote(std::string(TUTRACE_SOURCE_DIR) + "/assets/sample");
  const std::string gui = "DISPLAY= WAYLAND_DISPLAY= " + testing::shellQuote(TUTRACE_GUI_PATH) + " --headless ";
  const std::string good = dir.file("good.txt");
  testing::writeFile(good, "frame 5\nselect 0\ndrag 3 3\nexport json " + dir.file("out.json") + "\nscreenshot " +
                               dir.file("shot.png") + "\nsave " + dir.file("p.tutrace") + "\n");
  testing::CommandResult r = testing::runCommand(gui + "--actions " + testing::shellQuote(good) + " " + sample);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  Image shot;
  EXPECT_TRUE(loadPng(dir.file("shot.png"), &shot));
  EXPECT_NE(testing::readFile(dir.file("out.json")).find("\"keyframes\""), std::string::npos);
  EXPECT_NE(testing::readFile(dir.file("p.tutrace")).find("\"pins\""), std::string::npos);
  const std::string unknown = dir.file("unknown.txt");
  testing::writeFile(unknown, "frame 2\n\nfly away\n");
  r = testing::runCommand(gui + "--actions " + testing::shellQuote(unknown) + " " + sample);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("line 3: unknown action 'fly'"), std::string::npos) << r.output;
  const std::string failing = dir.file("failing.txt");
  testing::writeFile(failing, "frame 2\nundo\n");
  r = testing::runCommand(gui + "--actions " + testing::shellQuote(failing) + " " + sample);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("line 2: nothing to undo"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tutrace::test

namespace tutrace::test {
namespace {

TEST(TimelineFlags, OnlyPairsFarAboveTheShotsUsualCountNeedAttention) {
  // Every pair has splits and merges (blackswan: all of them); one stands out.
  EXPECT_EQ(app::attentionPairs({4, 5, 4, 6, 30, 5}), (std::vector<char>{0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(app::attentionPairs({0, 0, 1, 0, 3}), (std::vector<char>{0, 0, 0, 0, 1}));
  EXPECT_EQ(app::attentionPairs({7, 7, 7}), (std::vector<char>{0, 0, 0}));
  EXPECT_TRUE(app::attentionPairs({}).empty());
}

TEST(TimelineKeys, TheReadoutSaysTheCountAndTheCurrentKey) {
  AnimatedShape shape;
  for (int f : {2, 5, 9}) shape.keyframes.push_back({f, {{0, 0}, {1, 0}, {0, 1}}});
  EXPECT_EQ(app::keyReadout(shape, 0), "3 keys, before key 1");
  EXPECT_EQ(app::keyReadout(shape, 5), "3 keys, key 2 of 3");
  EXPECT_EQ(app::keyReadout(shape, 7), "3 keys, after key 2");
  EXPECT_EQ(app::keyReadout(shape, 300), "3 keys, after key 3");
}

}  // namespace
}  // namespace tutrace::test
