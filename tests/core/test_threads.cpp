// The pipeline's parallel stages never run the progress callback concurrently (the
// CLI's progress bar is not thread-safe). scripts/tsan.sh found the race: this test
// states the contract, and under ThreadSanitizer any overlap is a report.
#include <gtest/gtest.h>

#include <atomic>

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

}  // namespace
}  // namespace tutrace
