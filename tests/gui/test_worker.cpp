// The worker: cancelling mid-run publishes nothing (the previous result stays), and
// a new request supersedes a running one. Jobs are held at a known stage through the
// progress hook, so nothing depends on timing.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

#include "editor/pipeline_worker.h"
#include "gui_test_support.h"

namespace tutrace::test {
namespace {

// Holds the worker when the job of `generation` reports `stage`, until released.
class Gate {
 public:
  void arm(std::uint64_t generation, std::string stage) {
    std::lock_guard lock(m_);
    generation_ = generation;
    stage_ = std::move(stage);
    reached_ = released_ = false;
  }
  void hook(std::uint64_t generation, const std::string& stage) {
    std::unique_lock lock(m_);
    if (generation != generation_ || stage != stage_ || reached_) return;
    reached_ = true;
    cv_.notify_all();
    cv_.wait(lock, [&] { return released_; });
  }
  void waitReached() {
    std::unique_lock lock(m_);
    cv_.wait(lock, [&] { return reached_; });
  }
  void release() {
    std::lock_guard lock(m_);
    released_ = true;
    cv_.notify_all();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::uint64_t generation_ = 0;
  std::string stage_;
  bool reached_ = false, released_ = false;
};

app::PipelineRequest request(std::uint64_t generation, double theta_kf, double d_max = 20.0) {
  app::PipelineRequest r;
  r.generation = generation;
  r.input = sourcePath("assets/sample");
  r.document.project.input = r.input;
  r.document.project.params.temporal.theta_kf = theta_kf;
  r.document.project.params.contour.d_max = d_max;
  r.document.pin_space = app::idSpaceOf(r.document.project.params);
  return r;
}

TEST(Worker, CancelMidRunLeavesThePreviousResult) {
  app::PipelineWorker worker;
  Gate gate;
  worker.setProgressHook([&](std::uint64_t g, const std::string& s) { gate.hook(g, s); });
  worker.request(request(1, 3.0));
  worker.waitIdle();
  auto first = worker.takeSnapshot();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->generation, 1u);
  gate.arm(2, "matching");
  worker.request(request(2, 3.0, 12.0));  // d_max: re-runs from the contours
  gate.waitReached();
  worker.cancel();
  gate.release();
  worker.waitIdle();
  EXPECT_FALSE(worker.takeSnapshot()) << "a cancelled job publishes nothing";
  EXPECT_FALSE(worker.takeError());
  // The earlier snapshot is untouched (immutable) and still describes generation 1.
  EXPECT_EQ(first->generation, 1u);
  EXPECT_EQ(first->params.contour.d_max, 20.0);
  EXPECT_GT(first->shape.keyframeCount(), 0);
}

TEST(Worker, SnapshotsCarryTheMotionMetricsOfTheirShape) {
  app::PipelineWorker worker;
  worker.request(request(1, 3.0));
  worker.waitIdle();
  auto snap = worker.takeSnapshot();
  ASSERT_TRUE(snap);
  const MotionMetrics& m = snap->motion;
  EXPECT_EQ(m.edge.frames.size(), static_cast<std::size_t>(snap->masks->frameCount()));
  EXPECT_GT(m.edge.shot.samples, 0);
  EXPECT_LT(m.edge.shot.mean, 2.0);
  EXPECT_EQ(m.keys.point_keys, snap->shape.keyframeCount());
  EXPECT_EQ(m.half_frames.measured, snap->masks->frameCount() - 1);
  // Measured as the snapshot's own shape, with the run's rigid motions.
  EXPECT_EQ(m.motion.slide_px,
            measureVertexMotion(snap->shape, rigidMotions(*snap->result.matches), snap->masks->first_frame).slide_px);
}

TEST(Worker, NewRequestSupersedesTheRunningOne) {
  app::PipelineWorker worker;
  Gate gate;
  std::vector<std::uint64_t> finished;
  worker.setProgressHook([&](std::uint64_t g, const std::string& s) {
    gate.hook(g, s);
    if (s == "done") finished.push_back(g);
  });
  gate.arm(1, "matching");
  worker.request(request(1, 3.0));
  gate.waitReached();
  worker.request(request(2, 6.0));  // newer: cancels job 1
  gate.release();
  worker.waitIdle();
  auto snapshot = worker.takeSnapshot();
  ASSERT_TRUE(snapshot);
  EXPECT_EQ(snapshot->generation, 2u);
  EXPECT_EQ(snapshot->params.temporal.theta_kf, 6.0);
  EXPECT_EQ(finished, std::vector<std::uint64_t>{2}) << "job 1 must not run to the end";
  EXPECT_FALSE(worker.takeSnapshot());
}

TEST(Worker, BadInputReportsAnErrorAndNoSnapshot) {
  app::PipelineWorker worker;
  app::PipelineRequest r = request(1, 3.0);
  r.input = sourcePath("tests/gui/no-such-sequence");
  worker.request(r);
  worker.waitIdle();
  EXPECT_FALSE(worker.takeSnapshot());
  auto error = worker.takeError();
  ASSERT_TRUE(error);
  EXPECT_EQ(error->first, 1u);
  EXPECT_NE(error->second.find("no-such-sequence"), std::string::npos) << error->second;
}

}  // namespace
}  // namespace tutrace::test
