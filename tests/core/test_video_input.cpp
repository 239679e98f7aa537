// Video mattes: files encoded with libavcodec (FFV1 with alpha and in grey, QuickTime
// RLE with alpha) loaded as sequences numbered from 0, compared pixel for pixel; the
// stream's frame rate reaches the exports unless --fps says otherwise; bad files fail
// naming the file, the frame and the problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "mask_test_support.h"
#include "matte_writers.h"
#include "tutrace/mask_sequence.h"

namespace tutrace {
namespace {

using testing::TempDir;
using testing::VideoFrame;

constexpr int kW = 64, kH = 48;  // even: chroma subsampling

// A square moving right: 255 inside, a 1-pixel rim of 128 (passes 0.5), 127 beyond it
// (does not), 0 elsewhere.
std::vector<std::uint8_t> square(int frame) {
  std::vector<std::uint8_t> v(static_cast<std::size_t>(kW * kH), 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int dx = std::max(std::abs(x - (20 + 2 * frame)), std::abs(y - 24));
      v[static_cast<std::size_t>(y * kW + x)] = dx < 8 ? 255 : dx == 8 ? 128 : dx == 9 ? 127 : 0;
    }
  return v;
}

BitMask expected(const std::vector<std::uint8_t>& v) {
  BitMask mask(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (v[static_cast<std::size_t>(y * kW + x)] >= 128) mask.set(x, y);
  return mask;
}

struct VideoCase {
  const char* codec;
  const char* pixel_format;
  const char* name;
  bool alpha;
};

class VideoVariants : public ::testing::TestWithParam<VideoCase> {};

TEST_P(VideoVariants, LoadsEveryFramePixelExactly) {
  const VideoCase c = GetParam();
  TempDir dir;
  std::vector<VideoFrame> frames;
  for (int k = 0; k < 6; ++k) {
    VideoFrame f;
    // With alpha, luma carries another picture, which auto must not read.
    f.luma = c.alpha ? std::vector<std::uint8_t>(static_cast<std::size_t>(kW * kH), 200) : square(k);
    if (c.alpha) f.alpha = square(k);
    frames.push_back(f);
  }
  const std::string path = dir.file(c.name);
  std::string error;
  if (!testing::writeVideo(path, c.codec, c.pixel_format, kW, kH, 25, 1, frames, &error))
    GTEST_SKIP() << "this libavcodec cannot write " << c.codec << " " << c.pixel_format << ": " << error;
  const MaskSequence seq = loadMaskSequence(path, {});
  ASSERT_EQ(seq.frameCount(), 6);
  EXPECT_EQ(seq.first_frame, 0);
  EXPECT_EQ(seq.rate_numerator, 25);
  EXPECT_EQ(seq.rate_denominator, 1);
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(seq.raw[static_cast<std::size_t>(k)], expected(square(k)))
        << k << ": " << seq.raw[static_cast<std::size_t>(k)].countSet() << " vs " << expected(square(k)).countSet();
  EXPECT_NE(seq.report.front().message.find(c.alpha ? "the video's alpha" : "the video's luma"), std::string::npos)
      << seq.report.front().message;
  SequenceParams range;
  range.frames = FrameRange{2, 4};
  const MaskSequence part = loadMaskSequence(path, range);
  ASSERT_EQ(part.frameCount(), 3);
  EXPECT_EQ(part.raw[0], expected(square(2)));
  EXPECT_EQ(probeFrameSize(path).height, kH);
}

INSTANTIATE_TEST_SUITE_P(Codecs, VideoVariants,
                         ::testing::Values(VideoCase{"ffv1", "yuva420p", "a.mkv", true},
                                           VideoCase{"ffv1", "gray", "g.mkv", false},
                                           VideoCase{"qtrle", "argb", "q.mov", true}),
                         [](const auto& info) { return std::string(info.param.codec) + "_" + info.param.pixel_format; });

std::string writeGrey(const TempDir& dir, const std::string& name, int frames) {
  std::vector<VideoFrame> v;
  for (int k = 0; k < frames; ++k) v.push_back({square(k), {}});
  std::string error;
  EXPECT_TRUE(testing::writeVideo(dir.file(name), "ffv1", "gray", kW, kH, 24000, 1001, v, &error)) << error;
  return dir.file(name);
}

TEST(VideoInput, CliTakesTheStreamRateUnlessFpsIsGiven) {
  TempDir dir;
  const std::string path = writeGrey(dir, "m.mkv", 5);
  const std::string out = dir.file("o.json");
  testing::CliResult r = testing::runCli(testing::shellQuote(path) + " -q -o " + testing::shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::readFile(out).find("\"fps\": 23.976"), std::string::npos) << testing::readFile(out).substr(0, 300);
  r = testing::runCli(testing::shellQuote(path) + " --fps 30 -q -o " + testing::shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::readFile(out).find("\"fps\": 30"), std::string::npos);
}

TEST(VideoInput, BadFilesNameTheFileFrameAndProblem) {
  TempDir dir;
  const std::string path = writeGrey(dir, "m.mkv", 8);
  const std::string bytes = testing::readFile(path);
  testing::writeFile(dir.file("cut.mkv"), bytes.substr(0, bytes.size() * 2 / 3));
  testing::writeFile(dir.file("junk.mov"), "this is not a video at all");
  for (const std::string name : {"cut.mkv", "junk.mov"}) {
    const testing::CliResult r =
        testing::runCli(testing::shellQuote(dir.file(name)) + " -q -o " + testing::shellQuote(dir.file("o.json")));
    EXPECT_EQ(r.exit_code, 1) << name << ": " << r.output;
    EXPECT_FALSE(r.signalled) << name;
    EXPECT_NE(r.output.find(name + " (frame "), std::string::npos) << r.output;
  }
  SequenceParams small;
  small.max_frame_pixels = 100;
  testing::expectBadInput([&] { loadMaskSequence(path, small); }, {"m.mkv (frame 0)", "frame too large"});
}

}  // namespace
}  // namespace tutrace
