// TIFF mattes: 8-bit, 16-bit and float pages, grey, grey + alpha, RGB and RGBA, in
// strips or tiles, contiguous or planar, written with libtiff and compared pixel for pixel; a multi-page file is a sequence numbered
// from 0; bad files fail naming the file, the frame and the problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "input/mask_decode.h"
#include "mask_test_support.h"
#include "matte_writers.h"
#include "tutrace/mask_sequence.h"

namespace tutrace {
namespace {

using testing::TempDir;
using testing::TiffPage;

constexpr int kW = 67, kH = 45;

// Channel value 0..1 of a square that moves with `frame`, with a ramp through 0.5.
double level(int x, int y, int frame) {
  if (y < 8 || y > 36) return 0.0;
  return std::clamp((x - 10.0 - 2 * frame) / 20.0, 0.0, 1.0) * (x < 50 ? 1.0 : 0.0);
}

TiffPage page(int channels, int bits, int frame) {
  TiffPage p;
  p.width = kW;
  p.height = kH;
  p.channels = channels;
  p.bits = bits;
  const double full = bits == 8 ? 255.0 : bits == 16 ? 65535.0 : 1.0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < channels; ++c) {
        const double v = level(x, y, frame) * full;
        p.samples.push_back(bits == 32 ? v : std::round(v));
      }
  return p;
}

// The mask of `p` as the PNG path defines it: value >= 0.5 of full scale.
BitMask expected(const TiffPage& p) {
  BitMask mask(p.width, p.height);
  const double full = p.bits == 8 ? 255.0 : p.bits == 16 ? 65535.0 : 1.0;
  const double cut = p.bits == 32 ? 0.5 : std::ceil(0.5 * full - 1e-9);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      if (p.samples[static_cast<std::size_t>((y * p.width + x) * p.channels)] >= cut) mask.set(x, y);
  return mask;
}

class TiffVariants : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(TiffVariants, LoadsPixelExactly) {
  const auto [channels, bits] = GetParam();
  TempDir dir;
  const TiffPage p = page(channels, bits, 0);
  ASSERT_TRUE(testing::writeTiff(dir.file("m.0001.tif"), {p}));
  const MaskSequence seq = loadMaskSequence(dir.str(), {});
  ASSERT_EQ(seq.width, kW);
  ASSERT_EQ(seq.height, kH);
  EXPECT_EQ(seq.raw.front(), expected(p));
  // Alpha, where there is one, is the same ramp, so auto reads it (it is not opaque).
  EXPECT_EQ(seq.channel_used, channels == 2 || channels == 4 ? ChannelMode::Alpha : ChannelMode::Any);
}

INSTANTIATE_TEST_SUITE_P(GreyRgbAndDepths, TiffVariants,
                         ::testing::Combine(::testing::Values(1, 2, 3, 4), ::testing::Values(8, 16, 32)));

// Each channel its own ramp, so a plane read into the wrong channel shows.
TiffPage shiftedPage(int channels, int bits, int frame, bool tiled, bool planar) {
  TiffPage p = page(channels, bits, frame);
  const double full = bits == 8 ? 255.0 : bits == 16 ? 65535.0 : 1.0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < channels; ++c) {
        const double v = level(x + 4 * c, y + c, frame) * full;
        p.samples[static_cast<std::size_t>((y * kW + x) * channels + c)] = bits == 32 ? v : std::round(v);
      }
  p.tiled = tiled;
  p.planar = planar;
  return p;
}

// What auto reads: the alpha (the last channel) when there is one, else max(R, G, B).
BitMask expectedAuto(const TiffPage& p) {
  BitMask mask(p.width, p.height);
  const double full = p.bits == 8 ? 255.0 : p.bits == 16 ? 65535.0 : 1.0;
  const double cut = p.bits == 32 ? 0.5 : std::ceil(0.5 * full - 1e-9);
  const bool alpha = p.channels == 2 || p.channels == 4;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const double* s = &p.samples[static_cast<std::size_t>((y * p.width + x) * p.channels)];
      const double v = alpha ? s[p.channels - 1] : *std::max_element(s, s + p.channels);
      if (v >= cut) mask.set(x, y);
    }
  return mask;
}

class TiffLayouts : public ::testing::TestWithParam<std::tuple<int, int, int>> {};

TEST_P(TiffLayouts, TilesAndPlanesLoadPixelExactly) {
  const auto [channels, bits, layout] = GetParam();
  TempDir dir;
  const TiffPage p = shiftedPage(channels, bits, 0, layout != 1, layout != 0);
  ASSERT_TRUE(testing::writeTiff(dir.file("m.0001.tif"), {p}));
  const MaskSequence seq = loadMaskSequence(dir.str(), {});
  ASSERT_EQ(seq.width, kW);
  ASSERT_EQ(seq.height, kH);
  EXPECT_EQ(seq.raw.front(), expectedAuto(p));
  // The same pixels as the strip of contiguous samples the loader has always read.
  TiffPage strips = p;
  strips.tiled = strips.planar = false;
  ASSERT_TRUE(testing::writeTiff(dir.file("strips.tif"), {strips}));
  EXPECT_EQ(loadMaskSequence(dir.file("strips.tif"), {}).raw.front(), seq.raw.front());
}

// Layout 0: tiles, contiguous; 1: strips, planar; 2: tiles, planar.
INSTANTIATE_TEST_SUITE_P(TiledPlanar, TiffLayouts,
                         ::testing::Combine(::testing::Values(1, 2, 3, 4), ::testing::Values(8, 16, 32),
                                            ::testing::Values(0, 1, 2)));

TEST(TiffInput, MultiPageFileMixesLayouts) {
  TempDir dir;
  std::vector<TiffPage> pages;
  for (int k = 0; k < 4; ++k) pages.push_back(shiftedPage(3, k % 2 ? 16 : 8, k, k % 2 == 0, k >= 2));
  const std::string path = dir.file("matte.tif");
  ASSERT_TRUE(testing::writeTiff(path, pages));
  const MaskSequence seq = loadMaskSequence(path, {});
  ASSERT_EQ(seq.frameCount(), 4);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(seq.raw[static_cast<std::size_t>(k)], expectedAuto(pages[static_cast<std::size_t>(k)])) << k;
}

TEST(TiffInput, MultiPageFileIsASequenceFromFrameZero) {
  TempDir dir;
  std::vector<TiffPage> pages;
  for (int k = 0; k < 5; ++k) pages.push_back(page(1, k % 2 ? 16 : 8, k));
  const std::string path = dir.file("matte.tif");
  ASSERT_TRUE(testing::writeTiff(path, pages));
  const SequenceListing listing = listSequence(path);
  ASSERT_EQ(listing.files.size(), 5u);
  EXPECT_EQ(listing.files[3].page, 3);
  EXPECT_EQ(listing.files[3].frame, 3);
  const MaskSequence seq = loadMaskSequence(path, {});
  ASSERT_EQ(seq.frameCount(), 5);
  EXPECT_EQ(seq.first_frame, 0);
  EXPECT_EQ(seq.source_first_frame, 0);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(seq.raw[static_cast<std::size_t>(k)], expected(pages[static_cast<std::size_t>(k)])) << k;
  SequenceParams range;
  range.frames = FrameRange{2, 3};
  const MaskSequence part = loadMaskSequence(path, range);
  ASSERT_EQ(part.frameCount(), 2);
  EXPECT_EQ(part.raw[0], expected(pages[2]));
  EXPECT_EQ(probeFrameSize(path).width, kW);
}

TEST(TiffInput, BadFilesNameTheFileFrameAndProblem) {
  TempDir dir;
  const std::string path = dir.file("m.tif");
  ASSERT_TRUE(testing::writeTiff(path, {page(1, 8, 0), page(1, 8, 1)}));
  const std::string bytes = testing::readFile(path);
  testing::writeFile(dir.file("cut.tif"), bytes.substr(0, bytes.size() / 3));
  const testing::CliResult r = testing::runCli(testing::shellQuote(dir.file("cut.tif")) + " -q -o " +
                                               testing::shellQuote(dir.file("o.json")));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(r.signalled);
  EXPECT_NE(r.output.find("cut.tif (frame "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("TIFF"), std::string::npos) << r.output;
  detail::DecodeOptions options;
  options.page = 7;
  testing::expectBadInput([&] { detail::decodeFrame(path, 7, options); }, {path, "(frame 7)", "cannot read page 7"});
  options.page = 0;
  options.max_pixels = 100;
  testing::expectBadInput([&] { detail::decodeFrame(path, 0, options); }, {"frame too large"});
  testing::writeFile(dir.file("junk.tif"), std::string("II*\0garbage", 11));
  testing::expectBadInput([&] { listSequence(dir.file("junk.tif")); }, {"junk.tif (frame 0)", "TIFF"});
}

TEST(TiffInput, CliTracesAMultiPageTiff) {
  TempDir dir;
  std::vector<TiffPage> pages;
  for (int k = 0; k < 4; ++k) pages.push_back(page(4, 8, k));
  ASSERT_TRUE(testing::writeTiff(dir.file("m.tiff"), pages));
  const testing::CliResult r = testing::runCli(testing::shellQuote(dir.file("m.tiff")) + " -q -o " +
                                               testing::shellQuote(dir.file("o.json")));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::readFile(dir.file("o.json")).find("\"keyframes\""), std::string::npos);
}

}  // namespace
}  // namespace tutrace
