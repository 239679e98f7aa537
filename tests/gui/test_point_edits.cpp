// Local edits as a roto artist expects them, driven through action scripts (the editor's
// own edit calls) on the bundled sample: a key move or a drag re-keys only between the
// keys around it, add-point leaves the outline where it was (polygon and Bezier, also by
// Ctrl+click), delete-points re-fits a Bezier outline, corner / smooth / handle edit the
// tangents, ripple moves a range of keys with falloff; every edit undoes and redoes
// exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "../core/mask_test_support.h"
#include "bezier_test_support.h"
#include "editor/edit_model.h"
#include "host/action_script.h"
#include "tutrace/shape_json.h"

namespace tutrace::test {
namespace {

std::string run(EditorFixture& fx, const std::string& text) {
  const app::ParsedScript s = app::parseActionScript(text);
  if (!s.error.empty()) return s.error;
  return app::runActionScript(fx.host(), s.actions);
}

std::vector<int> keyFrames(const AnimatedShape& shape) {
  std::vector<int> frames;
  for (const Keyframe& k : shape.keyframes) frames.push_back(k.frame);
  return frames;
}

const Keyframe* keyOn(const AnimatedShape& shape, int frame) {
  for (const Keyframe& k : shape.keyframes)
    if (k.frame == frame) return &k;
  return nullptr;
}

// Every key of `before` outside the open frames (first, last) is a key of `after`, with
// the same points (within `tolerance` px); `after` has no key outside them that `before`
// did not have.
void expectKeysHeldOutside(const AnimatedShape& before, const AnimatedShape& after, int first, int last,
                           double tolerance = 1e-9) {
  for (const Keyframe& k : before.keyframes) {
    if (k.frame > first && k.frame < last) continue;
    const Keyframe* now = keyOn(after, k.frame);
    ASSERT_NE(now, nullptr) << "the key on " << k.frame << " went";
    ASSERT_EQ(now->points.size(), k.points.size());
    for (std::size_t i = 0; i < k.points.size(); ++i)
      EXPECT_NEAR(norm(now->points[i] - k.points[i]), 0.0, tolerance) << "key " << k.frame << " point " << i;
  }
  for (const Keyframe& k : after.keyframes)
    EXPECT_TRUE((k.frame > first && k.frame < last) || keyOn(before, k.frame)) << "a new key on " << k.frame;
}

// The first key i (from 1) with at least `gap` frames to the next.
std::size_t keyBeforeGap(const std::vector<int>& keys, int gap) {
  std::size_t i = 1;
  while (i + 1 < keys.size() && keys[i + 1] - keys[i] < gap) ++i;
  return i;
}

// On the paper's pipeline (a polygon, keys copied from their frames): exact positions.
class PointEdits : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    fx.host().settle(2);
    ASSERT_EQ(run(fx, "set curve polygon\nset transform none\nset points untangled\n"), "");
    ASSERT_FALSE(editor().shape().isBezier());
    original = shapeJson();
  }
  app::Editor& editor() { return fx.editor(); }
  std::string shapeJson() { return shapeToJson(editor().shape()); }
  void expectUndoRedoExact() {
    const std::string edited = shapeJson();
    ASSERT_EQ(run(fx, "undo\n"), "");
    EXPECT_EQ(shapeJson(), original);
    ASSERT_EQ(run(fx, "redo\n"), "");
    EXPECT_EQ(shapeJson(), edited);
  }
  EditorFixture fx;
  std::string original;
};

TEST_F(PointEdits, KeyMoveLeavesEveryKeyOutsideItsSpanAsItWas) {
  const AnimatedShape before = editor().shape();
  const std::vector<int> keys = keyFrames(before);
  ASSERT_GE(keys.size(), 4u);
  const std::size_t i = keyBeforeGap(keys, 3);
  const int from = keys[i], to = from + 1;
  ASSERT_EQ(run(fx, "key-move " + std::to_string(from) + " " + std::to_string(to) + "\n"), "");
  const AnimatedShape& after = editor().shape();
  EXPECT_EQ(keyOn(after, from), nullptr);
  EXPECT_NE(keyOn(after, to), nullptr);
  // The span opened is from the held key before `to` (the moved one) to the one after it.
  expectKeysHeldOutside(before, after, from - 1, keys[i + 1]);
  EXPECT_EQ(editor().document().project.edits(0).held_keyframes, keys);
  expectUndoRedoExact();
}

TEST_F(PointEdits, DragOnAnInBetweenLeavesEveryKeyOutsideTheKeysAroundIt) {
  const AnimatedShape before = editor().shape();
  const std::vector<int> keys = keyFrames(before);
  const std::size_t i = keyBeforeGap(keys, 4);
  const int frame = keys[i] + 2;
  ASSERT_EQ(run(fx, "frame " + std::to_string(frame) + "\nselect 0 1\ndrag 4 3\n"), "");
  const AnimatedShape& after = editor().shape();
  EXPECT_NE(keyOn(after, frame), nullptr);
  expectKeysHeldOutside(before, after, keys[i], keys[i + 1]);
  expectUndoRedoExact();
}

TEST_F(PointEdits, RekeyAllKeysTheWholeShotAgainAndUndoes) {
  const std::vector<int> keys = keyFrames(editor().shape());
  const std::size_t i = keyBeforeGap(keys, 3);
  ASSERT_EQ(run(fx, "key-move " + std::to_string(keys[i]) + " " + std::to_string(keys[i] + 1) + "\n"), "");
  const std::string local = shapeJson();
  ASSERT_EQ(run(fx, "rekey-all\n"), "");
  EXPECT_TRUE(editor().document().project.edits(0).held_keyframes.empty());
  EXPECT_NE(keyOn(editor().shape(), keys[i] + 1), nullptr);  // the moved key is an edit: it stays
  ASSERT_EQ(run(fx, "undo\n"), "");
  EXPECT_EQ(shapeJson(), local);
  EXPECT_EQ(editor().document().project.edits(0).held_keyframes, keys);
}

TEST_F(PointEdits, AddPointOnAPolygonLeavesTheOutlineWhereItWas) {
  const AnimatedShape before = editor().shape();
  const int n = before.vertexCount();
  ASSERT_EQ(run(fx, "frame 6\nadd-point 2 0.25\n"), "");
  const AnimatedShape& after = editor().shape();
  ASSERT_EQ(after.vertexCount(), n + 1);
  EXPECT_EQ(editor().selection(), (std::set<int>{3}));
  EXPECT_EQ(keyFrames(after), keyFrames(before));
  for (int f = before.first_frame; f <= before.last_frame; ++f) {
    const Polygon was = before.evaluate(f), is = after.evaluate(f);
    for (int p = 0; p < n; ++p) EXPECT_NEAR(norm(is[p < 3 ? p : p + 1] - was[p]), 0.0, 1e-9) << f << " " << p;
    EXPECT_NEAR(norm(is[3] - lerp(was[2], was[3], 0.25)), 0.0, 1e-9) << f;
  }
  expectUndoRedoExact();
  // A second point on the new edge's second part, then deleted again.
  ASSERT_EQ(run(fx, "add-point 3 0.5\n"), "");
  const Polygon twice = editor().shape().evaluate(6), was = before.evaluate(6);
  EXPECT_NEAR(norm(twice[4] - lerp(was[2], was[3], 0.625)), 0.0, 1e-9);
  ASSERT_EQ(run(fx, "select 4\ndelete-points\n"), "");
  EXPECT_EQ(editor().shape().vertexCount(), n + 1);
  // The inserted point dragged like any other: it moves on this frame only.
  const Polygon here = editor().shape().evaluate(6);
  ASSERT_EQ(run(fx, "select 3\ndrag 3 2\n"), "");
  EXPECT_NEAR(norm(editor().shape().evaluate(6)[3] - (here[3] + Vec2{3, 2})), 0.0, 1e-9);
  EXPECT_NEAR(norm(editor().shape().evaluate(6)[2] - here[2]), 0.0, 1e-9);
  EXPECT_NE(keyOn(editor().shape(), 6), nullptr);
  // Saved and opened again: the same shape.
  testing::TempDir dir;
  const std::string saved = shapeJson();
  ASSERT_TRUE(editor().saveProject(dir.file("p.tutrace")));
  ASSERT_TRUE(editor().openProject(dir.file("p.tutrace")));
  fx.host().settle(2);
  EXPECT_EQ(shapeJson(), saved);
  EXPECT_NE(run(fx, "add-point 2 1.5\n").find("line 1: T is between 0 and 1"), std::string::npos);
}

TEST_F(PointEdits, CtrlClickOnAnEdgeAddsAPoint) {
  ASSERT_EQ(run(fx, "frame 6\n"), "");
  const int n = editor().shape().vertexCount();
  const Polygon points = editor().shape().evaluate(6);
  const ImVec2 at = editor().viewport().view.toScreen(lerp(points[4], points[5], 0.5));
  ImGui::GetIO().KeyCtrl = true;
  fx.click(at);
  ImGui::GetIO().KeyCtrl = false;
  fx.host().settle(2);
  EXPECT_EQ(editor().shape().vertexCount(), n + 1);
  ASSERT_EQ(run(fx, "undo\n"), "");
  EXPECT_EQ(shapeJson(), original);
}

// On the product preset (a tracked Bezier shape, keys fitted): key frames are held
// exactly; a held key's fitted points may shift (the fit is a least squares over the
// runs between locked keys, and the edited key is locked to its frame).
class ProductPointEdits : public PointEdits {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    fx.host().settle(2);
    ASSERT_TRUE(editor().shape().isBezier());
    original = shapeJson();
  }
};

TEST_F(ProductPointEdits, KeyMoveHoldsEveryKeyOutsideItsSpan) {
  const AnimatedShape before = editor().shape();
  const std::vector<int> keys = keyFrames(before);
  const std::size_t i = keyBeforeGap(keys, 3);
  const int from = keys[i], to = from + 1;
  ASSERT_EQ(run(fx, "key-move " + std::to_string(from) + " " + std::to_string(to) + "\n"), "");
  expectKeysHeldOutside(before, editor().shape(), from - 1, keys[i + 1], std::numeric_limits<double>::infinity());
  expectUndoRedoExact();
}

Vec2 segmentAt(const CurveFrame& c, int i, double t) {
  const int j = (i + 1) % static_cast<int>(c.points.size());
  const Vec2 p0 = c.points[i], p1 = p0 + c.out[i], p3 = c.points[j], p2 = p3 + c.in[j];
  const double u = 1.0 - t;
  return (u * u * u) * p0 + (3 * u * u * t) * p1 + (3 * u * t * t) * p2 + (t * t * t) * p3;
}

// Segment `edge` of `before`, split at `t`, is segments edge and edge + 1 of `after` on
// every frame, and every other segment is as it was.
void expectSplitOnEveryFrame(const AnimatedShape& before, const AnimatedShape& after, int edge, double t) {
  const int n = before.vertexCount();
  for (int f = before.first_frame; f <= before.last_frame; ++f) {
    const CurveFrame was = before.evaluateCurve(f), is = after.evaluateCurve(f);
    for (double s : {0.0, 0.2, 0.5, 0.9}) {
      EXPECT_NEAR(norm(segmentAt(is, edge, s) - segmentAt(was, edge, t * s)), 0.0, 1e-7) << f;
      EXPECT_NEAR(norm(segmentAt(is, edge + 1, s) - segmentAt(was, edge, t + (1 - t) * s)), 0.0, 1e-7) << f;
    }
    for (int p = 0; p < n; ++p) {
      if (p == edge) continue;
      EXPECT_NEAR(norm(segmentAt(is, p < edge ? p : p + 1, 0.5) - segmentAt(was, p, 0.5)), 0.0, 1e-9) << f << " " << p;
    }
  }
}

TEST_F(ProductPointEdits, AddPointSplitsTheCurvesSegmentWithoutMovingIt) {
  const AnimatedShape before = editor().shape();
  ASSERT_EQ(run(fx, "frame 6\nadd-point 2 0.4\n"), "");
  ASSERT_EQ(editor().shape().vertexCount(), before.vertexCount() + 1);
  expectSplitOnEveryFrame(before, editor().shape(), 2, 0.4);
  expectUndoRedoExact();
}

class BezierPointEdits : public PointEdits {
 protected:
  void SetUp() override {
    ASSERT_TRUE(openAsBezier(fx, sourcePath("assets/sample"))) << fx.error();
    fx.host().settle(2);
    original = shapeJson();
  }
};

TEST_F(BezierPointEdits, AddPointSplitsTheSegmentWithoutMovingTheCurve) {
  const AnimatedShape before = editor().shape();
  ASSERT_TRUE(before.isBezier());
  const int n = before.vertexCount();
  ASSERT_EQ(run(fx, "frame 6\nadd-point 4 0.3\n"), "");
  const AnimatedShape& after = editor().shape();
  ASSERT_EQ(after.vertexCount(), n + 1);
  EXPECT_EQ(after.corner[5], 0);
  expectSplitOnEveryFrame(before, after, 4, 0.3);
  expectUndoRedoExact();
}

TEST_F(BezierPointEdits, DeletePointsRefitsTheOutlineOnEveryKey) {
  const AnimatedShape before = editor().shape();
  const int n = before.vertexCount();
  const int gone = 6;  // smooth, its neighbours smooth too
  ASSERT_EQ(run(fx, "frame 4\nselect " + std::to_string(gone) + "\ndelete-points\n"), "");
  const AnimatedShape& after = editor().shape();
  ASSERT_EQ(after.vertexCount(), n - 1);
  for (const Keyframe& k : before.keyframes) {
    const Keyframe* now = keyOn(after, k.frame);
    ASSERT_NE(now, nullptr);
    CurveFrame was{k.points, k.in, k.out}, is{now->points, now->in, now->out};
    // The re-fitted segment passes near the curve the two old ones drew, much nearer
    // than the old handles kept would.
    CurveFrame kept = is;
    kept.out[gone - 1] = k.out[gone - 1];
    kept.in[gone] = k.in[gone + 1];
    double fitted = 0.0, naive = 0.0;
    std::vector<Vec2> targets = {k.points[gone]};
    for (int s = 1; s < 4; ++s) targets.push_back(segmentAt(was, gone - 1, s / 4.0)), targets.push_back(segmentAt(was, gone, s / 4.0));
    for (const Vec2& target : targets) {
      double best_fit = 1e30, best_naive = 1e30;
      for (int q = 0; q <= 64; ++q) {
        best_fit = std::min(best_fit, norm(segmentAt(is, gone - 1, q / 64.0) - target));
        best_naive = std::min(best_naive, norm(segmentAt(kept, gone - 1, q / 64.0) - target));
      }
      fitted += best_fit * best_fit;
      naive += best_naive * best_naive;
    }
    EXPECT_LE(fitted, naive + 1e-9) << "key " << k.frame;  // summed squares, as the fit minimises them
    // Each handle keeps its direction: the smooth anchors around stay smooth.
    EXPECT_NEAR(cross(is.out[gone - 1], k.out[gone - 1]), 0.0, 1e-6 * (1 + norm(k.out[gone - 1]) * norm(is.out[gone - 1])));
    EXPECT_GT(dot(is.out[gone - 1], k.out[gone - 1]), 0.0);
  }
  expectUndoRedoExact();
}

TEST_F(BezierPointEdits, CornerSmoothAndHandleDragsUndoExactly) {
  ASSERT_EQ(run(fx, "frame 8\ncorner 3\n"), "");
  EXPECT_EQ(editor().shape().corner[3], 1);
  expectUndoRedoExact();
  const CurveFrame corner = editor().shape().evaluateCurve(8);
  // A corner's handle moves alone.
  ASSERT_EQ(run(fx, "handle 3 out 5 -2\n"), "");
  CurveFrame now = editor().shape().evaluateCurve(8);
  EXPECT_NEAR(norm(now.out[3] - (corner.out[3] + Vec2{5, -2})), 0.0, 1e-9);
  EXPECT_NEAR(norm(now.in[3] - corner.in[3]), 0.0, 1e-9);
  EXPECT_NEAR(norm(now.points[3] - corner.points[3]), 0.0, 1e-9);
  ASSERT_EQ(run(fx, "undo\nundo\n"), "");
  EXPECT_EQ(shapeJson(), original);
  // Smooth (anchor 2 is a corner of makeBezier's): handles aligned, then a drag turns both.
  ASSERT_EQ(run(fx, "smooth 2\n"), "");
  EXPECT_EQ(editor().shape().corner[2], 0);
  now = editor().shape().evaluateCurve(8);
  EXPECT_NEAR(cross(now.in[2], now.out[2]), 0.0, 1e-6 * norm(now.in[2]) * norm(now.out[2]));
  const CurveFrame smooth = now;
  ASSERT_EQ(run(fx, "handle 2 in 0 6\n"), "");
  now = editor().shape().evaluateCurve(8);
  EXPECT_NEAR(norm(now.in[2] - (smooth.in[2] + Vec2{0, 6})), 0.0, 1e-9);
  EXPECT_NEAR(cross(now.in[2], now.out[2]), 0.0, 1e-6 * norm(now.in[2]) * norm(now.out[2]));
  EXPECT_LT(dot(now.in[2], now.out[2]), 0.0);
  EXPECT_NEAR(norm(now.out[2]), norm(smooth.out[2]), 1e-9);
  const std::string dragged = shapeJson();
  ASSERT_EQ(run(fx, "undo\n"), "");
  ASSERT_EQ(run(fx, "redo\n"), "");
  EXPECT_EQ(shapeJson(), dragged);
  ASSERT_EQ(run(fx, "undo\nundo\n"), "");
  EXPECT_EQ(shapeJson(), original);
}

TEST_F(PointEdits, RippleMovesEveryKeyOfTheRangeWithFalloff) {
  const AnimatedShape before = editor().shape();
  const std::vector<int> keys = keyFrames(before);
  ASSERT_GE(keys.size(), 6u);
  const int from = keys[2], to = keys[3], falloff = keys[4] - keys[3] + 1;
  const app::RippleRange range{from, to, falloff};
  ASSERT_EQ(run(fx, "ripple " + std::to_string(from) + " " + std::to_string(to) + " " + std::to_string(falloff) +
                        "\nframe " + std::to_string(from) + "\nselect 1\ndrag 8 -4\nripple-off\n"),
            "");
  const AnimatedShape& after = editor().shape();
  for (int k : keys) {
    const double w = app::rippleWeight(range, k);
    const Vec2 expected = before.evaluate(k)[1] + w * Vec2{8, -4};
    EXPECT_NEAR(norm(after.evaluate(k)[1] - expected), 0.0, 1e-9) << "key " << k << " weight " << w;
  }
  EXPECT_EQ(app::rippleWeight(range, keys[4]), 1.0 - 1.0 / (falloff + 1) * (keys[4] - to));
  expectUndoRedoExact();
  // Off again: one frame.
  ASSERT_EQ(run(fx, "undo\nframe " + std::to_string(from) + "\nselect 1\ndrag 8 -4\n"), "");
  EXPECT_NEAR(norm(editor().shape().evaluate(to)[1] - before.evaluate(to)[1]), 0.0, 1e-9);
}

TEST(PointEditsParser, ReadsTheNewLinesAndRefusesBadOnes) {
  const app::ParsedScript s =
      app::parseActionScript("rekey-all\ncorner\nsmooth 1 2\nhandle 3 in 1.5 -2\nripple 4 9 3\nripple 4 9\nripple-off\n");
  ASSERT_EQ(s.error, "");
  ASSERT_EQ(s.actions.size(), 7u);
  EXPECT_EQ(s.actions[2].indices, (std::vector<int>{1, 2}));
  EXPECT_EQ(s.actions[3].key, "in");
  EXPECT_EQ(s.actions[3].numbers, (std::vector<double>{3, 1.5, -2}));
  EXPECT_EQ(s.actions[4].numbers, (std::vector<double>{4, 9, 3}));
  for (const char* bad : {"handle 3 up 1 2\n", "handle 3 in 1\n", "handle 1.5 in 1 2\n", "ripple 1\n", "ripple 1 4 -2\n",
                          "corner -1\n", "rekey-all now\n"})
    EXPECT_NE(app::parseActionScript(bad).error.find("line 1"), std::string::npos) << bad;
}

}  // namespace
}  // namespace tutrace::test
