// The pipeline's parallel stages never run the progress callback concurrently (the
// CLI's progress bar is not thread-safe). scripts/tsan.sh found the race: this test
// states the contract, and under ThreadSanitizer any overlap is a report.
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <stdexcept>
#include <thread>
#include <vector>

#include "mask_test_support.h"
#include "support/parallel.h"

#include "tutrace/pipeline.h"

namespace tutrace {
namespace {

TEST(Threads, ProgressCallbackIsNeverConcurrentAndMonotone) {
  auto masks = std::make_shared<MaskSequence>(loadMaskSequence(std::string(TUTRACE_SOURCE_DIR) + "/assets/sample", {}));
  std::atomic<int> inside{0};
  std::atomic<bool> overlapped{false};
  double last = -1.0;  // plain: only safe because calls are serialised
  bool monotone = true;
  Progress progress;
  progress.callback = [&](const std::string&, double fraction) {
    if (inside.fetch_add(1) != 0) overlapped = true;
    monotone = monotone && fraction >= last - 1e-12;
    last = fraction;
    inside.fetch_sub(1);
  };
  Pipeline pipeline(masks);
  pipeline.run(PipelineParams{}, progress);
  EXPECT_FALSE(overlapped.load());
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

// The pipeline builds the boundary index in the background while untangling runs and
// then helps finish it: every item runs exactly once whoever takes it, a helper that
// comes after the end does nothing, and an item's exception reaches run()'s caller.
TEST(Threads, SharedLoopRunsEveryItemOnceWithHelpers) {
  constexpr int kItems = 2000;
  std::vector<std::atomic<int>> runs(kItems);
  detail::SharedLoop loop;
  const std::function<void(int)> body = [&](int i) { ++runs[i]; };
  auto owner = std::async(std::launch::async, [&] { loop.run(kItems, body); });
  loop.help();
  loop.help();
  owner.get();
  loop.help();  // after the end: nothing left, returns at once
  for (int i = 0; i < kItems; ++i) EXPECT_EQ(runs[i].load(), 1) << "item " << i;
}

TEST(Threads, SharedLoopRethrowsAnItemsException) {
  detail::SharedLoop loop;
  const std::function<void(int)> body = [&](int i) {
    if (i == 37) throw std::runtime_error("item 37 failed");
  };
  auto owner = std::async(std::launch::async, [&] { loop.run(100, body); });
  loop.help();
  EXPECT_THROW(owner.get(), std::runtime_error);
}

// A stopped loop hands out no further item: an abandoned background job ends with the
// item it is on (the pipeline stops the boundary indexing when untangling throws).
TEST(Threads, StoppedSharedLoopHandsOutNoFurtherItem) {
  detail::SharedLoop loop;
  std::atomic<int> ran{0};
  std::promise<void> first_started;
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  const std::function<void(int)> body = [&](int i) {
    if (ran++ == 0) first_started.set_value();
    if (i == 0) released.wait();
  };
  auto owner = std::async(std::launch::async, [&] { loop.run(1000, body); });
  first_started.get_future().wait();
  loop.stop();
  release.set_value();
  owner.get();
  EXPECT_LT(ran.load(), 1000);
  EXPECT_GE(ran.load(), 1);
  detail::SharedLoop never;
  never.stop();
  never.run(10, body);  // stopped before it started: runs nothing
  EXPECT_LT(ran.load(), 1000);
}

// parallelFor runs on the process's worker pool: every item exactly once, loops nested
// in another loop's items, loops started from several threads at once, and the
// first exception of any item reaching the caller once every item has stopped.
TEST(Threads, ParallelForRunsEveryItemOnceNestedAndFromManyThreads) {
  constexpr int kOuter = 64, kInner = 50;
  std::vector<std::atomic<int>> runs(kOuter * kInner);
  const auto nested = [&] {
    detail::parallelFor(kOuter, [&](int i) { detail::parallelFor(kInner, [&](int j) { ++runs[i * kInner + j]; }); });
  };
  std::vector<std::future<void>> callers;
  for (int c = 0; c < 3; ++c) callers.push_back(std::async(std::launch::async, nested));
  nested();
  for (auto& c : callers) c.get();
  for (int k = 0; k < kOuter * kInner; ++k) EXPECT_EQ(runs[k].load(), 4) << "item " << k;
  // Item 0 is always the caller's (the pipeline runs untangling there).
  const std::thread::id caller = std::this_thread::get_id();
  for (int count : {2, 3, 50}) {
    std::atomic<bool> first_here{false};
    detail::parallelFor(count, [&](int i) {
      if (i == 0) first_here = std::this_thread::get_id() == caller;
    });
    EXPECT_TRUE(first_here.load()) << count;
  }
  int none = 0, one = 0;
  detail::parallelFor(0, [&](int) { ++none; });
  detail::parallelFor(1, [&](int i) { one += i + 1; });
  EXPECT_EQ(none, 0);
  EXPECT_EQ(one, 1);
}

TEST(Threads, ParallelForRethrowsAnItemsExceptionAfterAllStop) {
  std::atomic<int> running{0};
  const auto loop = [&] {
    detail::parallelFor(1000, [&](int i) {
      ++running;
      if (i == 100) {
        --running;
        throw std::runtime_error("item 100 failed");
      }
      --running;
    });
  };
  EXPECT_THROW(loop(), std::runtime_error);
  EXPECT_EQ(running.load(), 0);  // no item still running once the caller has the exception
  EXPECT_THROW(detail::parallelFor(1, [](int) { throw std::runtime_error("single item"); }), std::runtime_error);
  int after = 0;
  detail::parallelFor(10, [&](int) { ++after; });  // the pool still works
  EXPECT_EQ(after, 10);
}

// Loading decodes on the worker pool: of several bad frames the error always names the
// lowest (a size mismatch counts at its frame, like a decoding error), and progress is
// reported from the calling thread only.
TEST(Threads, LoadingNamesTheLowestBadFrameAndReportsFromTheCaller) {
  testing::TempDir dir;
  constexpr int kFrames = 40;
  const auto name = [](int frame) { return "shot." + std::to_string(1000 + frame) + ".png"; };
  for (int f = 0; f < kFrames; ++f) ASSERT_TRUE(testing::writeRectMask(dir.file(name(f)), 16, 12, 2, 3, 6, 7));
  ASSERT_TRUE(testing::writeRectMask(dir.file(name(11)), 20, 12, 2, 3, 6, 7));
  testing::writeFile(dir.file(name(17)), "");
  testing::writeFile(dir.file(name(29)), "");
  const auto failingFrame = [&] {
    try {
      loadMaskSequence(dir.str(), {});
    } catch (const Error& e) {
      return e.frame();
    }
    return -1;
  };
  for (int run = 0; run < 20; ++run) ASSERT_EQ(failingFrame(), 11) << "run " << run;
  ASSERT_TRUE(testing::writeRectMask(dir.file(name(11)), 16, 12, 2, 3, 6, 7));
  for (int run = 0; run < 20; ++run) ASSERT_EQ(failingFrame(), 17) << "run " << run;

  testing::writeFile(dir.file(name(17)), testing::readFile(dir.file(name(0))));
  testing::writeFile(dir.file(name(29)), testing::readFile(dir.file(name(0))));
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{0};
  Progress progress;
  progress.callback = [&](const std::string&, double) {
    if (std::this_thread::get_id() != caller) ++elsewhere;
  };
  EXPECT_EQ(loadMaskSequence(dir.str(), {}, progress).frameCount(), kFrames);
  EXPECT_EQ(elsewhere.load(), 0);
}

}  // namespace
}  // namespace tutrace
