// Interaction tests with synthetic ImGui input: a drag pins a vertex and keys its
// frame, undo restores exactly, re-pruning keeps the pin, and a parameter change
// re-runs only the stages it affects (Pipeline::runCount through the snapshot), and
// edits land in image positions on a shape with a transform track.
#include <gtest/gtest.h>

#include <algorithm>

#include "editor/edit_model.h"
#include "editor/keys.h"
#include "gui_test_support.h"

namespace tutrace::test {
namespace {

using app::keys::letter;

class Interaction : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fx.open(sourcePath("assets/sample"))) << fx.error();
    fx.host().settle(2);
    // The tests edit a frame that is not a key of the pipeline's result, mid-shot.
    const AnimatedShape& shape = editor().shape();
    frame_ = -1;
    for (int f = (shape.first_frame + shape.last_frame) / 2; f < shape.last_frame && frame_ < 0; ++f)
      if (!frameIsKey(shape, f)) frame_ = f;
    ASSERT_GE(frame_, 0) << "every frame of the sample is a key";
    editor().setFrame(frame_);
    fx.host().settle(2);
    original = editor().shape();
  }
  app::Editor& editor() { return fx.editor(); }
  int frameIsKey(const AnimatedShape& s, int frame) {
    for (const Keyframe& k : s.keyframes)
      if (k.frame == frame) return 1;
    return 0;
  }
  // Drags control point `point` by (dx, dy) screen pixels in a few mouse moves.
  Vec2 drag(int point, float dx, float dy) {
    const Vec2 start = editor().shape().evaluate(frame_)[point];
    const ImVec2 s = editor().viewport().view.toScreen(start);
    fx.mouseTo(s.x, s.y, false);
    fx.mouseTo(s.x, s.y, true);
    for (int i = 1; i <= 4; ++i) fx.mouseTo(s.x + dx * i / 4, s.y + dy * i / 4, true);
    fx.mouseTo(s.x + dx, s.y + dy, false);
    const float zoom = editor().viewport().view.zoom;
    return {start.x + dx / zoom, start.y + dy / zoom};
  }
  int frame_ = -1;  // a mid-shot frame that is not a key (SetUp)
  EditorFixture fx;
  AnimatedShape original;
};

TEST_F(Interaction, DragPinsTheVertexAndKeysTheFrame) {
  ASSERT_EQ(frameIsKey(original, frame_), 0);
  const int vertex = animatedVertexOfPoint(editor().snapshot()->shapes[0].result, 3);
  const Vec2 expected = drag(3, 24.0f, -16.0f);
  ASSERT_EQ(editor().document().project.edits(0).pins.size(), 1u);
  const Pin& pin = editor().document().project.edits(0).pins.front();
  EXPECT_EQ(pin.frame, frame_);
  EXPECT_EQ(pin.vertex, vertex);
  EXPECT_NEAR(pin.position.x, expected.x, 1e-3);
  EXPECT_NEAR(pin.position.y, expected.y, 1e-3);
  fx.host().settle(2);
  const AnimatedShape& shape = editor().shape();
  EXPECT_EQ(frameIsKey(shape, frame_), 1);
  const Vec2 shown = shape.evaluate(frame_)[3];
  EXPECT_NEAR(shown.x, expected.x, 1e-3);
  EXPECT_NEAR(shown.y, expected.y, 1e-3);
  // The worker forced the vertex and the frame into the pruning.
  const PipelineParams& used = editor().snapshot()->shapes[0].params;
  EXPECT_NE(std::find(used.spatial.forced.begin(), used.spatial.forced.end(), pin.vertex), used.spatial.forced.end());
  EXPECT_NE(std::find(used.temporal.forced_keyframes.begin(), used.temporal.forced_keyframes.end(),
                      frame_ - editor().firstFrame()),
            used.temporal.forced_keyframes.end());
  // Other points on the pinned frame sit at the pipeline's positions there (to the
  // rounding of the transform's round trip).
  const Vec2 other = shape.evaluate(frame_)[0];
  const Vec2 exact = app::pipelinePosition(editor().snapshot()->shapes[0].result, editor().firstFrame(), 0, frame_);
  EXPECT_NEAR(other.x, exact.x, 1e-9);
  EXPECT_NEAR(other.y, exact.y, 1e-9);
}

TEST_F(Interaction, UndoRestoresExactlyAndRedoReapplies) {
  drag(3, 24.0f, -16.0f);
  fx.host().settle(2);
  const AnimatedShape edited = editor().shape();
  fx.key(letter('Z'), /*ctrl=*/true);
  fx.host().settle(2);
  EXPECT_TRUE(editor().document().project.edits(0).pins.empty());
  const AnimatedShape& restored = editor().shape();
  ASSERT_EQ(restored.keyframeCount(), original.keyframeCount());
  for (int k = 0; k < original.keyframeCount(); ++k) {
    EXPECT_EQ(restored.keyframes[k].frame, original.keyframes[k].frame);
    for (int v = 0; v < original.vertexCount(); ++v) EXPECT_EQ(restored.keyframes[k].points[v], original.keyframes[k].points[v]);
  }
  fx.key(letter('Z'), /*ctrl=*/true, /*shift=*/true);  // redo
  fx.host().settle(2);
  ASSERT_EQ(editor().document().project.edits(0).pins.size(), 1u);
  EXPECT_EQ(editor().shape().evaluate(frame_)[3], edited.evaluate(frame_)[3]);
}

TEST_F(Interaction, ThetaChangeKeepsThePinAndRerunsTemporalPruningOnly) {
  const Vec2 expected = drag(3, 24.0f, -16.0f);
  fx.host().settle(2);
  int before[kStageCount];
  std::copy(std::begin(editor().snapshot()->run_count), std::end(editor().snapshot()->run_count), before);
  editor().liveDocument().project.params.temporal.theta_kf = 8.0;
  editor().commit();
  fx.host().settle(2);
  const int* after = editor().snapshot()->run_count;
  EXPECT_EQ(after[0], before[0]) << "contour";
  EXPECT_EQ(after[1], before[1]) << "matching";
  EXPECT_EQ(after[2], before[2]) << "untangling";
  EXPECT_EQ(after[3], before[3]) << "spatial pruning";
  EXPECT_EQ(after[4], before[4]) << "tracking";
  EXPECT_EQ(after[5], before[5]) << "curves";
  EXPECT_EQ(after[6], before[6] + 1) << "temporal pruning";
  ASSERT_EQ(editor().document().project.edits(0).pins.size(), 1u);
  EXPECT_FALSE(editor().document().project.edits(0).pins.front().orphaned);
  EXPECT_EQ(frameIsKey(editor().shape(), frame_), 1);
  EXPECT_NEAR(editor().shape().evaluate(frame_)[3].x, expected.x, 1e-3);
  EXPECT_NEAR(editor().shape().evaluate(frame_)[3].y, expected.y, 1e-3);
}

// A looser curve drops some anchors; a pinned one stays among them (the pin forces its
// vertex to be an anchor), and only the curve and the keys are computed again.
TEST_F(Interaction, CurveToleranceChangeKeepsThePinnedAnchorAndRerunsCurvesOnward) {
  const app::PipelineSnapshot& start = *editor().snapshot();
  ASSERT_TRUE(start.shapes[0].result.curves) << "the product's shape is a Bezier one";
  // An anchor the looser curve drops when nothing is pinned.
  PipelineParams loose = start.shapes[0].params;
  loose.curve.tolerance *= 2.0;
  const PipelineResult unpinned = Pipeline(start.shapes[0].masks).run(loose);
  const std::vector<int>& kept_anchors = unpinned.curves->anchors;
  int point = -1;
  for (int i = 0; i < static_cast<int>(start.shapes[0].result.curves->anchors.size()) && point < 0; ++i)
    if (!std::binary_search(kept_anchors.begin(), kept_anchors.end(), start.shapes[0].result.curves->anchors[i])) point = i;
  ASSERT_GE(point, 0) << "the looser curve keeps every anchor";
  const Vec2 expected = drag(point, 24.0f, -16.0f);
  fx.host().settle(2);
  int before[kStageCount];
  std::copy(std::begin(editor().snapshot()->run_count), std::end(editor().snapshot()->run_count), before);
  editor().liveDocument().project.params.curve.tolerance = loose.curve.tolerance;
  editor().commit();
  fx.host().settle(2);
  const PipelineResult& result = editor().snapshot()->shapes[0].result;
  const int* after = editor().snapshot()->run_count;
  for (int s = 0; s < static_cast<int>(Stage::Curve); ++s) EXPECT_EQ(after[s], before[s]) << stageName(Stage(s));
  EXPECT_EQ(after[5], before[5] + 1) << "curves";
  EXPECT_EQ(after[6], before[6] + 1) << "temporal pruning";
  ASSERT_TRUE(result.curves);
  ASSERT_EQ(editor().document().project.edits(0).pins.size(), 1u);
  const Pin& pin = editor().document().project.edits(0).pins.front();
  ASSERT_FALSE(pin.orphaned);
  const int pinned = app::controlPointOf(result, pin.vertex);
  ASSERT_GE(pinned, 0) << "the pinned vertex is still an anchor";
  EXPECT_EQ(animatedVertexOfPoint(result, pinned), pin.vertex);
  EXPECT_EQ(frameIsKey(editor().shape(), frame_), 1);
  EXPECT_NEAR(editor().shape().evaluate(frame_)[pinned].x, expected.x, 1e-3);
  EXPECT_NEAR(editor().shape().evaluate(frame_)[pinned].y, expected.y, 1e-3);
}

TEST_F(Interaction, SpatialAndUpstreamChangesRerunTheExpectedStages) {
  int before[kStageCount];
  std::copy(std::begin(editor().snapshot()->run_count), std::end(editor().snapshot()->run_count), before);
  editor().liveDocument().project.params.spatial.w_base = 1.0;
  editor().commit();
  fx.host().settle(2);
  const int* mid = editor().snapshot()->run_count;
  EXPECT_EQ(mid[0], before[0]);
  EXPECT_EQ(mid[1], before[1]);
  EXPECT_EQ(mid[2], before[2]);
  EXPECT_EQ(mid[3], before[3] + 1);
  EXPECT_EQ(mid[4], before[4] + 1);
  editor().liveDocument().project.params.match.n_iter = 10;
  editor().commit();
  fx.host().settle(2);
  const int* after = editor().snapshot()->run_count;
  EXPECT_EQ(after[0], before[0]);
  EXPECT_EQ(after[1], before[1] + 1);
  EXPECT_EQ(after[2], before[2] + 1);
}

TEST_F(Interaction, UpstreamRerunRemapsPinsOrMarksThemOrphaned) {
  drag(3, 20.0f, 0.0f);
  fx.host().settle(2);
  editor().liveDocument().project.params.contour.d_max = 12.0;
  editor().commit();
  fx.host().settle(2);
  ASSERT_EQ(editor().document().project.edits(0).pins.size(), 1u) << "a pin is never dropped";
  const Pin& pin = editor().document().project.edits(0).pins.front();
  if (!pin.orphaned) {
    const int point = app::controlPointOf(editor().snapshot()->shapes[0].result, pin.vertex);
    ASSERT_GE(point, 0) << "a remapped pin's vertex is forced into the circuit";
    const Vec2 shown = editor().shape().evaluate(frame_)[point];
    EXPECT_NEAR(shown.x, pin.position.x, 1e-9);
    EXPECT_NEAR(shown.y, pin.position.y, 1e-9);
  }
  // Undo goes back to the old parameters with the old ids.
  fx.key(letter('Z'), true);
  fx.host().settle(2);
  EXPECT_EQ(editor().document().project.params.contour.d_max, 20.0);
  ASSERT_EQ(editor().document().project.edits(0).pins.size(), 1u);
  EXPECT_FALSE(editor().document().project.edits(0).pins.front().orphaned);
}

// A drag is in image positions; the pipeline's shape carries a transform track, so
// the composed keys hold shape coordinates, and the shape on screen (evaluate) puts the
// dragged point where it was dropped and the unpinned points, and those of an added
// key, at the pipeline's image positions.
TEST_F(Interaction, DragLandsWhereDroppedOnAShapeWithATransform) {
  drag(3, 24.0f, -16.0f);
  fx.host().settle(2);
  const app::PipelineSnapshot& snapshot = *editor().snapshot();
  const PipelineResult& result = snapshot.shapes[0].result;
  ASSERT_FALSE(result.shape.transform.isIdentity());
  Project project = editor().document().project;
  ASSERT_EQ(project.edits(0).pins.size(), 1u);
  const Pin pin = project.edits(0).pins.front();
  int added = -1;
  for (int f = editor().firstFrame() + 1; f < frame_ && added < 0; ++f)
    if (!frameIsKey(original, f)) added = f;
  ASSERT_GE(added, 0);
  project.edits(0).added_keyframes.push_back(added);
  const AnimatedShape composed = app::composeShape(result, *snapshot.shapes[0].masks, project.edits(0));
  const auto expectAt = [](Vec2 shown, Vec2 expected, const char* what) {
    EXPECT_NEAR(shown.x, expected.x, 1e-9) << what;
    EXPECT_NEAR(shown.y, expected.y, 1e-9) << what;
  };
  expectAt(composed.evaluate(frame_)[3], pin.position, "the dragged point");
  expectAt(composed.evaluate(frame_)[0], app::pipelinePosition(result, editor().firstFrame(), 0, frame_), "an unpinned point");
  for (int i = 0; i < composed.vertexCount(); ++i)
    expectAt(composed.evaluate(added)[i], app::pipelinePosition(result, editor().firstFrame(), i, added), "an added key");
  const auto key = std::find_if(composed.keyframes.begin(), composed.keyframes.end(),
                                [&](const Keyframe& k) { return k.frame == frame_; });
  ASSERT_NE(key, composed.keyframes.end());
  EXPECT_GT(distance(key->points[3], pin.position), 1.0) << "the key holds shape coordinates";
}

TEST_F(Interaction, KeyboardStepsFramesAndTogglesLayers) {
  fx.key(app::keys::kRight);
  EXPECT_EQ(editor().frame(), frame_ + 1);
  fx.key(app::keys::kLeft);
  fx.key(app::keys::kLeft);
  EXPECT_EQ(editor().frame(), frame_ - 1);
  fx.key(app::keys::kHome);
  EXPECT_EQ(editor().frame(), editor().firstFrame());
  fx.key(app::keys::kEnd);
  EXPECT_EQ(editor().frame(), editor().lastFrame());
  fx.key(app::keys::kSpace);
  EXPECT_TRUE(editor().playing());
  fx.key(app::keys::kSpace);
  EXPECT_FALSE(editor().playing());
  const bool qc = editor().layers().qc;
  fx.key(letter('Q'));  // plain Q, beside Ctrl+Q's quit, toggles nothing
  EXPECT_EQ(editor().layers().qc, qc);
  EXPECT_FALSE(editor().quitRequested());
  fx.key(letter('Q'), false, false, /*alt=*/true);
  EXPECT_NE(editor().layers().qc, qc);
}

TEST_F(Interaction, AddedKeyframeIsForcedAndDeletedKeyframeGoes) {
  ASSERT_EQ(frameIsKey(original, frame_), 0);
  fx.key(letter('K'));
  fx.host().settle(2);
  EXPECT_EQ(frameIsKey(editor().shape(), frame_), 1);
  fx.key(letter('K'), false, true);  // Shift+K
  fx.host().settle(2);
  EXPECT_EQ(frameIsKey(editor().shape(), frame_), 0);
}

}  // namespace
}  // namespace tutrace::test
