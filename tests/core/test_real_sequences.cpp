// The pipeline (paper and sequential untangling) on the first ten frames of every real DAVIS sequence in
// realDataFolder() (support/real_data.h): a valid shape that is simple on every frame,
// with the paper's defaults.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "real_data.h"
#include "tutrace/metrics.h"
#include "tutrace/pipeline.h"
#include "tutrace/shape_json.h"

namespace tutrace {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> realSequences() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(realDataFolder(), ec))
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(RealSequences, AllSevenArePresent) {
  EXPECT_EQ(realSequences().size(), 7u) << "expected the seven DAVIS sequences in " << realDataFolder();
}

using Case = std::pair<std::string, UntangleMethod>;
class FirstTenFrames : public ::testing::TestWithParam<Case> {};

}  // namespace
// Readable test names in ctest (gtest's PrintTo is found by argument-dependent lookup).
void PrintTo(const UntangleMethod& method, std::ostream* os) { *os << untangleMethodName(method); }
namespace {

std::vector<Case> cases() {
  std::vector<Case> result;
  for (const std::string& name : realSequences())
    for (UntangleMethod method : {UntangleMethod::Paper, UntangleMethod::Sequential}) result.push_back({name, method});
  return result;
}

TEST_P(FirstTenFrames, GivesASimpleValidShape) {
  const std::string& name = GetParam().first;
  SequenceParams sequence;
  sequence.frames = FrameRange{0, 9};
  auto masks = std::make_shared<MaskSequence>(loadMaskSequence((realDataFolder() / name).string(), sequence));
  ASSERT_EQ(masks->frameCount(), 10);
  Pipeline pipeline(masks);
  PipelineParams params;  // the paper's defaults
  params.untangle.method = GetParam().second;
  EXPECT_EQ(params.contour.d_max, 20.0);
  EXPECT_EQ(params.temporal.theta_kf, 3.0);
  const PipelineResult result = pipeline.run(params);
  const AnimatedShape shape = shapeFromJson(shapeToJson(result.shape), name);
  EXPECT_EQ(shape.first_frame, 0);
  EXPECT_EQ(shape.last_frame, 9);
  ASSERT_GE(shape.vertexCount(), 3);
  EXPECT_EQ(shape.keyframes.front().frame, 0);
  EXPECT_EQ(shape.keyframes.back().frame, 9);
  for (const Keyframe& k : shape.keyframes) EXPECT_EQ(static_cast<int>(k.points.size()), shape.vertexCount());
  for (int f = shape.first_frame; f <= shape.last_frame; ++f)
    EXPECT_TRUE(findProperCrossings(shape.evaluate(f)).empty()) << name << " crosses itself on frame " << f;
  // Quality sanity: the shape stays close to the cleaned masks.
  const ShapeMetrics metrics = measureShape(shape, *masks);
  EXPECT_EQ(metrics.crossing_frames, 0);
  EXPECT_LT(metrics.error_cleaned_e4, 60.0) << name;
  std::printf("%s/%s: N=%d K=%d error(cleaned)=%.2f e-4, paths=%lld\n", name.c_str(), untangleMethodName(GetParam().second), shape.vertexCount(),
              shape.keyframeCount(), metrics.error_cleaned_e4, static_cast<long long>(result.untangled->path_count));
}

// Both untanglers on the same ten frames: the same invariants (checked above) and
// comparable error; the sequential one may not be much worse than the paper's.
class BothUntanglers : public ::testing::TestWithParam<std::string> {};

TEST_P(BothUntanglers, ComparableErrorOnTheFirstTenFrames) {
  SequenceParams sequence;
  sequence.frames = FrameRange{0, 9};
  auto masks = std::make_shared<MaskSequence>(loadMaskSequence((realDataFolder() / GetParam()).string(), sequence));
  double error[2] = {};
  for (UntangleMethod method : {UntangleMethod::Paper, UntangleMethod::Sequential}) {
    PipelineParams params;
    params.untangle.method = method;
    const PipelineResult r = Pipeline(masks).run(params);
    error[static_cast<int>(method == UntangleMethod::Sequential)] = measureShape(r.shape, *masks).error_cleaned_e4;
  }
  std::printf("%s: paper %.2f, sequential %.2f (x1e-4)\n", GetParam().c_str(), error[0], error[1]);
  EXPECT_LE(error[1], 1.25 * error[0] + 1.0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Davis, BothUntanglers, ::testing::ValuesIn(realSequences()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

INSTANTIATE_TEST_SUITE_P(Davis, FirstTenFrames, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.first + "_" + untangleMethodName(info.param.second);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace tutrace
