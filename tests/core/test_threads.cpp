// The pipeline's parallel stages never run the progress callback concurrently (the
// CLI's progress bar is not thread-safe). scripts/tsan.sh found the race: this test
// states the contract, and under ThreadSanitizer any overlap is a report.
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <stdexcept>
#include <vector>

#include "parallel.h"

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

}  // namespace
}  // namespace tutrace
