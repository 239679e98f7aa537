// OpenEXR mattes: files written with OpenEXR itself (half and float, scanline and
// tiled, a data window inside the display window, named channels and layers), loaded
// and compared pixel for pixel with `value >= threshold`; bad files fail naming the
// file, the frame and the problem; the CLI traces an EXR sequence.
#include <gtest/gtest.h>
#include <half.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "input/mask_decode.h"
#include "mask_test_support.h"
#include "matte_writers.h"
#include "tutrace/mask_sequence.h"

namespace tutrace {
namespace {

using testing::ExrChannelData;
using testing::ExrSpec;
using testing::TempDir;

constexpr int kW = 70, kH = 50;

// A blob moving right with soft edges: values 0..1 in steps that straddle 0.5.
float matteValue(int x, int y, int frame) {
  const double dx = x - (25.0 + 3 * frame), dy = y - 24.0;
  const double d = std::sqrt(dx * dx + dy * dy);
  return static_cast<float>(std::clamp((16.0 - d) / 4.0, 0.0, 1.0));
}

std::vector<float> plane(int x0, int y0, int w, int h, int frame, float scale = 1.0f) {
  std::vector<float> v;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) v.push_back(scale * matteValue(x, y, frame));
  return v;
}

// What the loader must produce: the display window with `value >= 0.5` inside the
// data window, 0 outside it. Half values round, so the test uses the stored value.
BitMask expected(const ExrSpec& spec, const std::string& channel, float threshold = 0.5f) {
  BitMask mask(spec.width, spec.height);
  const int dw = spec.data_width > 0 ? spec.data_width : spec.width;
  const int dh = spec.data_height > 0 ? spec.data_height : spec.height;
  for (const ExrChannelData& c : spec.channels) {
    if (c.name != channel) continue;
    for (int y = 0; y < dh; ++y)
      for (int x = 0; x < dw; ++x) {
        const int fx = spec.data_x0 + x, fy = spec.data_y0 + y;
        float v = c.values[static_cast<std::size_t>(y * dw + x)];
        if (spec.half) v = static_cast<float>(half(v));
        if (fx >= 0 && fy >= 0 && fx < spec.width && fy < spec.height && v >= threshold) mask.set(fx, fy);
      }
  }
  return mask;
}

ExrSpec spec(int frame, bool half, bool tiled, const std::vector<std::string>& names) {
  ExrSpec s;
  s.width = kW;
  s.height = kH;
  s.half = half;
  s.tiled = tiled;
  for (const std::string& n : names) s.channels.push_back({n, plane(0, 0, kW, kH, frame, n == "R" ? 0.4f : 1.0f)});
  return s;
}

void writeOrFail(const std::string& path, const ExrSpec& s) {
  std::string error;
  ASSERT_TRUE(testing::writeExr(path, s, &error)) << error;
}

std::string frameName(const TempDir& dir, int k) { return dir.file("m." + std::to_string(1000 + k) + ".exr"); }

enum class ExrCompression { Zip, Piz, None };

// Uncompressed and ZIP are read chunk by chunk, PIZ by OpenEXR: the same masks.
class ExrVariants : public ::testing::TestWithParam<std::tuple<bool, bool, ExrCompression>> {};

TEST_P(ExrVariants, LoadsTheAlphaPixelExactly) {
  const auto [half, tiled, compression] = GetParam();
  TempDir dir;
  std::vector<ExrSpec> specs;
  for (int k = 0; k < 3; ++k) {
    specs.push_back(spec(k, half, tiled, {"A", "B", "G", "R"}));
    specs.back().zip = compression == ExrCompression::Zip;
    specs.back().piz = compression == ExrCompression::Piz;
    writeOrFail(frameName(dir, k), specs.back());
  }
  const MaskSequence seq = loadMaskSequence(dir.str(), {});
  ASSERT_EQ(seq.width, kW);
  ASSERT_EQ(seq.height, kH);
  ASSERT_EQ(seq.frameCount(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(seq.raw[static_cast<std::size_t>(k)], expected(specs[static_cast<std::size_t>(k)], "A")) << k;
  EXPECT_EQ(seq.source_first_frame, 1000);
  EXPECT_NE(seq.report.front().message.find("OpenEXR channel A"), std::string::npos) << seq.report.front().message;
}

INSTANTIATE_TEST_SUITE_P(HalfFloatScanlineTiled, ExrVariants,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool(),
                                            ::testing::Values(ExrCompression::Zip, ExrCompression::Piz,
                                                              ExrCompression::None)));

TEST(ExrInput, ThresholdsBetweenAndOnStoredValuesAreExact) {
  for (bool half : {true, false})
    for (bool tiled : {false, true}) {
      TempDir dir;
      ExrSpec s = spec(0, half, tiled, {"A", "B", "G"});
      s.data_x0 = 3, s.data_width = kW - 3;
      s.channels[1].values = plane(3, 0, kW - 3, kH, 1);
      for (ExrChannelData& c : s.channels) c.values.resize(static_cast<std::size_t>((kW - 3) * kH));
      writeOrFail(dir.file("m.0.exr"), s);
      for (const float threshold : {1e-4f, 0.25f, 0.5f, 0.7501f, 1.0f, 2.0f}) {
        detail::DecodeOptions options;
        options.channel_name = "B";
        options.threshold = threshold;
        EXPECT_EQ(detail::decodeFrame(dir.file("m.0.exr"), 0, options).color, expected(s, "B", threshold))
            << half << tiled << " " << threshold;
      }
    }
}

TEST(ExrInput, DataWindowInsideTheDisplayWindowLeavesTheRestZero) {
  for (bool tiled : {false, true}) {
    TempDir dir;
    ExrSpec s;
    s.width = kW;
    s.height = kH;
    s.tiled = tiled;
    s.data_x0 = 12, s.data_y0 = 9, s.data_width = 30, s.data_height = 25;
    // Ones everywhere in the data window, so everything outside it must come out 0.
    s.channels.push_back({"A", std::vector<float>(30 * 25, 1.0f)});
    writeOrFail(dir.file("m.0.exr"), s);
    const MaskSequence seq = loadMaskSequence(dir.str(), {});
    ASSERT_EQ(seq.width, kW);
    ASSERT_EQ(seq.height, kH);
    EXPECT_EQ(seq.raw.front(), expected(s, "A"));
    EXPECT_EQ(seq.raw.front().countSet(), 30u * 25u);
    EXPECT_TRUE(seq.raw.front().get(12, 9) && !seq.raw.front().get(11, 9) && !seq.raw.front().get(42, 9));
  }
}

TEST(ExrInput, DataWindowReachingOutsideTheDisplayWindowIsCropped) {
  TempDir dir;
  ExrSpec s;
  s.width = kW;
  s.height = kH;
  s.data_x0 = -10, s.data_y0 = -5, s.data_width = kW + 20, s.data_height = kH + 10;
  s.channels.push_back({"Y", plane(-10, -5, kW + 20, kH + 10, 0)});
  writeOrFail(dir.file("m.0.exr"), s);
  const MaskSequence seq = loadMaskSequence(dir.str(), {});
  EXPECT_EQ(seq.raw.front(), expected(s, "Y"));
}

TEST(ExrInput, AutoPicksAThenYThenR) {
  TempDir dir;
  const ExrSpec y = spec(0, false, false, {"Y"});
  const ExrSpec r = spec(0, false, false, {"R", "G"});
  writeOrFail(dir.file("y.exr"), y);
  writeOrFail(dir.file("r.exr"), r);
  detail::DecodeOptions options;
  EXPECT_EQ(detail::decodeFrame(dir.file("y.exr"), 0, options).color, expected(y, "Y"));
  const detail::DecodedFrame from_r = detail::decodeFrame(dir.file("r.exr"), 0, options);
  EXPECT_EQ(from_r.color, expected(r, "R"));
  EXPECT_EQ(from_r.test, "OpenEXR channel R");
}

TEST(ExrInput, ChannelAndLayerNames) {
  TempDir dir;
  ExrSpec s = spec(0, true, false, {"R", "G", "B"});
  s.channels.push_back({"matte.R", plane(0, 0, kW, kH, 2)});
  s.channels.push_back({"matte.A", plane(0, 0, kW, kH, 4)});
  s.channels.push_back({"hair.Y", plane(0, 0, kW, kH, 6)});
  writeOrFail(dir.file("m.exr"), s);
  detail::DecodeOptions options;
  for (const auto& [asked, used] : std::vector<std::pair<std::string, std::string>>{
           {"matte.R", "matte.R"}, {"matte", "matte.A"}, {"hair", "hair.Y"}, {"G", "G"}}) {
    options.channel_name = asked;
    const detail::DecodedFrame d = detail::decodeFrame(dir.file("m.exr"), 0, options);
    EXPECT_EQ(d.color, expected(s, used)) << asked;
    EXPECT_EQ(d.test, "OpenEXR channel " + used) << asked;
  }
  options.channel_name = "nope";
  testing::expectBadInput([&] { detail::decodeFrame(dir.file("m.exr"), 4, options); },
                          {dir.file("m.exr"), "(frame 4)", "no OpenEXR channel or layer nope",
                           "the file's channels: B, G, R, hair.Y, matte.A, matte.R"});
}

TEST(ExrInput, ModesKeepTheirMeaning) {
  TempDir dir;
  ExrSpec s = spec(0, false, false, {"R", "G", "B", "A"});
  writeOrFail(dir.file("m.exr"), s);
  detail::DecodeOptions options;
  options.mode = ChannelMode::Alpha;
  EXPECT_EQ(detail::decodeFrame(dir.file("m.exr"), 0, options).color, expected(s, "A"));
  // R is 0.4 x the matte, G and B the matte: luma 0.2126 x 0.4 v + 0.7874 v.
  options.mode = ChannelMode::Any;
  EXPECT_EQ(detail::decodeFrame(dir.file("m.exr"), 0, options).color, expected(s, "G"));
  options.mode = ChannelMode::Luma;
  const BitMask luma = detail::decodeFrame(dir.file("m.exr"), 0, options).color;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float v = matteValue(x, y, 0);
      ASSERT_EQ(luma.get(x, y), 2126 * (0.4f * v) + 7152 * v + 722 * v >= 5000.0f) << x << "," << y;
    }
  ExrSpec no_alpha = spec(0, false, false, {"Y"});
  writeOrFail(dir.file("y.exr"), no_alpha);
  options.mode = ChannelMode::Alpha;
  EXPECT_EQ(detail::decodeFrame(dir.file("y.exr"), 0, options).color.countSet(), std::size_t{kW} * kH);
}

TEST(ExrInput, BadFilesNameTheFileFrameAndProblem) {
  TempDir dir;
  writeOrFail(dir.file("m.exr"), spec(0, false, false, {"A"}));
  const std::string bytes = testing::readFile(dir.file("m.exr"));
  testing::writeFile(dir.file("cut.exr"), bytes.substr(0, bytes.size() - 40));
  testing::expectBadInput([&] { detail::decodeFrame(dir.file("cut.exr"), 3, detail::DecodeOptions{}); },
                          {dir.file("cut.exr"), "(frame 3)", "OpenEXR"});
  testing::writeFile(dir.file("head.exr"), bytes.substr(0, 30));
  testing::expectBadInput([&] { detail::decodeFrame(dir.file("head.exr"), 0, detail::DecodeOptions{}); },
                          {"truncated OpenEXR header"});
  detail::DecodeOptions small;
  small.max_pixels = 1000;
  testing::expectBadInput([&] { detail::decodeFrame(dir.file("m.exr"), 0, small); }, {"frame too large"});
  // A PNG does not take an OpenEXR channel name.
  ASSERT_TRUE(testing::writeRectMask(dir.file("p.png"), 8, 8, 1, 1, 5, 5));
  detail::DecodeOptions named;
  named.channel_name = "A";
  testing::expectBadInput([&] { detail::decodeFrame(dir.file("p.png"), 0, named); }, {"names an OpenEXR channel"});
}

// A header declaring a huge image in a few bytes is refused before OpenEXR allocates.
std::string hostileHeader(int side) {
  std::string h("\x76\x2f\x31\x01\x02\0\0\0", 8);
  const auto attribute = [&h](const std::string& name, const std::string& type, const std::string& value) {
    h += name + '\0' + type + '\0';
    const auto size = static_cast<std::uint32_t>(value.size());
    for (int i = 0; i < 4; ++i) h += static_cast<char>((size >> (8 * i)) & 0xff);
    h += value;
  };
  const auto box = [](int x1, int y1) {
    std::string v(16, '\0');
    for (int i = 0; i < 4; ++i) v[8 + i] = static_cast<char>((x1 >> (8 * i)) & 0xff), v[12 + i] = static_cast<char>((y1 >> (8 * i)) & 0xff);
    return v;
  };
  attribute("channels", "chlist", std::string("A\0\1\0\0\0\0\0\0\0\1\0\0\0\1\0\0\0\0", 19));
  attribute("compression", "compression", std::string(1, '\0'));
  attribute("dataWindow", "box2i", box(side - 1, side - 1));
  attribute("displayWindow", "box2i", box(side - 1, side - 1));
  return h + '\0' + std::string(64, '\0');
}

TEST(ExrInput, HostileHeadersAreRefusedBeforeAllocating) {
  TempDir dir;
  testing::writeFile(dir.file("huge.exr"), hostileHeader(60000));
  testing::expectBadInput([&] { detail::decodeFrame(dir.file("huge.exr"), 2, detail::DecodeOptions{}); },
                          {"huge.exr (frame 2)", "frame too large"});
  testing::writeFile(dir.file("big.exr"), hostileHeader(16000));
  testing::expectBadInput([&] { detail::decodeFrame(dir.file("big.exr"), 0, detail::DecodeOptions{}); },
                          {"truncated OpenEXR file (16000 chunks declared in"});
}

TEST(ExrInput, CliTracesAnExrSequence) {
  TempDir dir;
  for (int k = 0; k < 4; ++k) writeOrFail(frameName(dir, k), spec(k, true, k % 2 == 1, {"matte.A", "R"}));
  const std::string out = dir.file("shape.json");
  const testing::CliResult r =
      testing::runCli(testing::shellQuote(dir.str()) + " --channel matte -q -o " + testing::shellQuote(out));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(r.signalled);
  EXPECT_NE(testing::readFile(out).find("\"keyframes\""), std::string::npos);
  const testing::CliResult missing =
      testing::runCli(testing::shellQuote(dir.str()) + " --channel hair -q -o " + testing::shellQuote(out));
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("no OpenEXR channel or layer hair"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("R, matte.A"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace tutrace
