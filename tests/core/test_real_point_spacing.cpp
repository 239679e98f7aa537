// Stacked points on real shots: with the product defaults, consecutive key points of
// the largest shape stand at least half a pixel apart in the image, on the stretches of
// parkour and cows where tracking falls back to the untangled vertices (which untangling
// stacks) and re-placement pulls vertices together.
#include <gtest/gtest.h>

#include "real_data.h"
#include "tutrace/motion_metrics.h"
#include "tutrace/pipeline.h"
#include "tutrace/shape_set_pipeline.h"

namespace tutrace {
namespace {

struct Shot {
  const char* name;
  int last_frame;
};

void PrintTo(const Shot& shot, std::ostream* os) { *os << shot.name; }

class StackedPoints : public ::testing::TestWithParam<Shot> {};

TEST_P(StackedPoints, FewerThanOneKeyPointInAThousand) {
  SequenceParams sequence;
  sequence.frames = FrameRange{0, GetParam().last_frame};
  auto masks = std::make_shared<MaskSequence>(loadMaskSequence((realDataFolder() / GetParam().name).string(), sequence));
  PipelineParams params = productDefaults(masks->width, masks->height);
  params.shapes.mode = ShapesMode::Largest;
  const PipelineResult result = Pipeline(masks).run(params);
  const KeyCounts keys = countKeys(result.shape, masks->frameCount());
  const long long points = static_cast<long long>(keys.vertices) * keys.point_keys;
  std::printf("%s: %lld of %lld key points stacked\n", GetParam().name, keys.stacked_points, points);
  ASSERT_GT(points, 1000);
  EXPECT_LE(keys.stacked_points * 1000, points);
}

INSTANTIATE_TEST_SUITE_P(Davis, StackedPoints, ::testing::Values(Shot{"parkour", 39}, Shot{"cows", 39}),
                         [](const ::testing::TestParamInfo<Shot>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tutrace
