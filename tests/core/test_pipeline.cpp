#include "tutrace/pipeline.h"

#include <gtest/gtest.h>

#include "tutrace/error.h"

namespace tutrace {
namespace {

std::shared_ptr<MaskSequence> sample() {
  return std::make_shared<MaskSequence>(loadMaskSequence(std::string(TUTRACE_SOURCE_DIR) + "/assets/sample", {}));
}

int runs(const Pipeline& p, Stage s) { return p.runCount(s); }

TEST(Pipeline, ChangingAParameterReRunsOnlyTheStagesThatDependOnIt) {
  Pipeline pipeline(sample());
  PipelineParams params;
  const PipelineResult first = pipeline.run(params);
  for (int s = 0; s < kStageCount; ++s) EXPECT_EQ(runs(pipeline, static_cast<Stage>(s)), 1);

  params.temporal.theta_kf = 1.0;  // temporal pruning only
  PipelineResult r = pipeline.run(params);
  EXPECT_EQ(runs(pipeline, Stage::PruneTemporal), 2);
  EXPECT_EQ(runs(pipeline, Stage::PruneSpatial), 1);
  EXPECT_EQ(runs(pipeline, Stage::Contour), 1);
  EXPECT_TRUE(r.stage_cached[static_cast<int>(Stage::PruneSpatial)]);
  EXPECT_GE(r.shape.keyframeCount(), first.shape.keyframeCount());

  params.spatial.l_max = 3;  // spatial + temporal
  pipeline.run(params);
  EXPECT_EQ(runs(pipeline, Stage::PruneSpatial), 2);
  EXPECT_EQ(runs(pipeline, Stage::PruneTemporal), 3);
  EXPECT_EQ(runs(pipeline, Stage::Untangle), 1);

  params.match.n_iter = 5;  // matching onwards
  pipeline.run(params);
  EXPECT_EQ(runs(pipeline, Stage::Match), 2);
  EXPECT_EQ(runs(pipeline, Stage::Untangle), 2);
  EXPECT_EQ(runs(pipeline, Stage::Contour), 1);

  params.contour.d_max = 10;  // everything
  pipeline.run(params);
  for (int s = 0; s < kStageCount; ++s) EXPECT_GE(runs(pipeline, static_cast<Stage>(s)), 2);
  EXPECT_EQ(runs(pipeline, Stage::Contour), 2);

  pipeline.run(params);  // nothing changed: nothing runs
  EXPECT_EQ(runs(pipeline, Stage::Contour), 2);
  EXPECT_EQ(runs(pipeline, Stage::PruneTemporal), 5);
}

TEST(Pipeline, SameResultFromCacheAsFromScratch) {
  auto masks = sample();
  Pipeline cached(masks);
  PipelineParams a, b;
  b.temporal.theta_kf = 1.5;
  cached.run(a);
  const AnimatedShape via_cache = cached.run(b).shape;
  const AnimatedShape fresh = Pipeline(masks).run(b).shape;
  ASSERT_EQ(via_cache.keyframeCount(), fresh.keyframeCount());
  for (int k = 0; k < fresh.keyframeCount(); ++k) {
    EXPECT_EQ(via_cache.keyframes[k].frame, fresh.keyframes[k].frame);
    for (int v = 0; v < fresh.vertexCount(); ++v) EXPECT_EQ(via_cache.keyframes[k].points[v], fresh.keyframes[k].points[v]);
  }
}

TEST(Pipeline, ProgressIsMonotoneAndCancellationIsNotCached) {
  Pipeline pipeline(sample());
  double last = -1.0;
  bool monotone = true;
  Progress progress;
  progress.callback = [&](const std::string&, double f) { monotone = monotone && f >= last - 1e-12; last = f; };
  pipeline.run({}, progress);
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);

  std::atomic<bool> cancel{true};
  Progress cancelled;
  cancelled.cancel_flag = &cancel;
  PipelineParams other;
  other.contour.d_max = 8;
  EXPECT_THROW(pipeline.run(other, cancelled), Cancelled);
  const int contour_runs = pipeline.runCount(Stage::Contour);
  cancel = false;
  pipeline.run(other, cancelled);  // really runs: the cancelled attempt left nothing behind
  EXPECT_EQ(pipeline.runCount(Stage::Contour), contour_runs + 1);
}

// Cancelled during untangling while the boundary index is being built beside it: the
// run throws Cancelled without waiting for the whole index, caches neither, and the
// next run builds both.
TEST(Pipeline, CancelDuringUntanglingAbandonsTheBoundaryIndex) {
  Pipeline pipeline(sample());
  const PipelineParams params = productDefaults(640, 360);  // re-placement on: the index is wanted
  std::atomic<bool> cancel{false};
  Progress progress;
  progress.cancel_flag = &cancel;
  progress.callback = [&](const std::string& stage, double) {
    if (stage.find("untangling") != std::string::npos) cancel = true;
  };
  EXPECT_THROW(pipeline.run(params, progress), Cancelled);
  EXPECT_EQ(pipeline.runCount(Stage::Untangle), 0);
  cancel = false;
  progress.callback = nullptr;
  const PipelineResult result = pipeline.run(params, progress);
  EXPECT_EQ(pipeline.runCount(Stage::Untangle), 1);
  ASSERT_TRUE(result.boundaries);
  EXPECT_EQ(result.boundaries->frameCount(), static_cast<int>(result.contours->size()));
}

TEST(Pipeline, AnEmptyFrameBuiltByHandIsBadInputNotACrash) {
  auto masks = sample();
  masks->cleaned[5] = BitMask(masks->width, masks->height);
  try {
    Pipeline(masks).run({});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.frame(), 5);
    EXPECT_NE(std::string(e.what()).find("frame 5"), std::string::npos);
  }
}

TEST(Pipeline, BoundaryIndexIsBuiltOncePerContoursAndOnlyWhenNeeded) {
  Pipeline pipeline(sample());
  PipelineParams params = productDefaults(64, 64);  // re-placement and the boundary error need it
  const PipelineResult first = pipeline.run(params);
  ASSERT_TRUE(first.boundaries);
  EXPECT_EQ(first.boundaries->frameCount(), static_cast<int>(first.contours->size()));
  params.temporal.theta_kf *= 2.0;  // pruning re-runs reuse it
  EXPECT_EQ(pipeline.run(params).boundaries, first.boundaries);
  params.spatial.l_max += 1;
  EXPECT_EQ(pipeline.run(params).boundaries, first.boundaries);
  params.contour.d_max += 1.0;  // new contours, new boundaries
  const PipelineResult retraced = pipeline.run(params);
  ASSERT_TRUE(retraced.boundaries);
  EXPECT_NE(retraced.boundaries, first.boundaries);
  // Without re-placement and with the position error no stage needs it.
  PipelineParams plain;
  plain.temporal.error = TemporalError::Position;
  EXPECT_FALSE(Pipeline(sample()).run(plain).boundaries);
}

// Turning tracking off (or on) re-runs only tracking and temporal pruning, and gives
// the shape a fresh pipeline gives.
TEST(Pipeline, TrackingTogglesLikeAFreshRun) {
  auto masks = sample();
  Pipeline pipeline(masks);
  PipelineParams params = productDefaults(masks->width, masks->height);
  pipeline.run(params);
  params.track.transform = TransformKind::None;
  params.track.follow_material = false;
  const AnimatedShape off = pipeline.run(params).shape;
  EXPECT_EQ(pipeline.runCount(Stage::PruneSpatial), 1);
  const AnimatedShape fresh = Pipeline(masks).run(params).shape;
  ASSERT_EQ(off.keyframeCount(), fresh.keyframeCount());
  for (int k = 0; k < off.keyframeCount(); ++k) EXPECT_EQ(off.keyframes[k].points, fresh.keyframes[k].points);
  params = productDefaults(masks->width, masks->height);
  EXPECT_EQ(pipeline.run(params).shape.transform.kind, TransformKind::Similarity);
}

TEST(Pipeline, DeterministicAcrossRuns) {
  auto masks = sample();
  const AnimatedShape a = Pipeline(masks).run({}).shape;
  const AnimatedShape b = Pipeline(masks).run({}).shape;
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  ASSERT_EQ(a.keyframeCount(), b.keyframeCount());
  for (int k = 0; k < a.keyframeCount(); ++k)
    for (int v = 0; v < a.vertexCount(); ++v) EXPECT_EQ(a.keyframes[k].points[v], b.keyframes[k].points[v]);
}

}  // namespace
}  // namespace tutrace
