// Tests of label map sequences: one layer per object over the whole plate, objects
// absent on some frames, picking one object, the errors of a sequence (gaps, sizes,
// corrupt frames named by file and frame), and the automatic detection of label maps.
#include "tutrace/label_maps.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "label_test_support.h"
#include "matte_writers.h"

namespace tutrace {
namespace {

using testing::expectBadInput;
using testing::IdFrame;
using testing::TempDir;
using testing::writeIdFrame;

std::string frameName(int n) { return "obj_" + std::to_string(1000 + n).substr(1) + ".png"; }

// Three objects over four 24x16 frames: 1 still, 2 moving right, 3 only on frames 1 and 2.
void writeThreeObjects(const TempDir& dir, int depth = 8, bool interlaced = false) {
  for (int f = 0; f < 4; ++f) {
    IdFrame frame(24, 16, depth);
    frame.fillRect(1, 1, 5, 5, 1);
    frame.fillRect(6 + f, 8, 10 + f, 14, 2);
    if (f == 1 || f == 2) frame.fillRect(16, 1, 22, 6, 3);
    writeIdFrame(dir, frameName(f), frame, 4, interlaced);
  }
}

bool hasMessage(const std::vector<Diagnostic>& report, Severity severity, const std::string& part) {
  for (const Diagnostic& d : report)
    if (d.severity == severity && d.message.find(part) != std::string::npos) return true;
  return false;
}

TEST(LabelMaps, ThreeObjectsFromPalettePngsAtDepths8And4InterlacedOrNot) {
  for (int depth : {8, 4})
    for (bool interlaced : {false, true}) {
      SCOPED_TRACE("depth " + std::to_string(depth) + (interlaced ? " interlaced" : ""));
      TempDir dir;
      writeThreeObjects(dir, depth, interlaced);
      const LabelSequence labels = loadLabelSequence(dir.str(), {}, std::nullopt);
      ASSERT_EQ(labels.layers.size(), 3u);
      EXPECT_TRUE(hasMessage(labels.report, Severity::Info, "ids from palette indices"));
      const Rgb expected[3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
      for (int k = 0; k < 3; ++k) {
        const LabelLayer& layer = labels.layers[static_cast<std::size_t>(k)];
        EXPECT_EQ(layer.id, k + 1);
        EXPECT_EQ(layer.colour, expected[k]);
        const MaskSequence& seq = layer.masks;
        EXPECT_EQ(seq.width, 24);
        EXPECT_EQ(seq.height, 16);
        EXPECT_EQ(seq.first_frame, 0);
        EXPECT_EQ(seq.frameCount(), 4);
        EXPECT_EQ(seq.plateRange(), (FrameRange{0, 3}));
        ASSERT_EQ(seq.paths.size(), 4u);
        EXPECT_NE(seq.paths[2].find(frameName(2)), std::string::npos);
        ASSERT_EQ(seq.raw.size(), 4u);
      }
      const MaskSequence& moving = labels.layers[1].masks;
      for (int f = 0; f < 4; ++f) {
        EXPECT_EQ(moving.raw[static_cast<std::size_t>(f)].countSet(), 24u);
        EXPECT_TRUE(moving.raw[static_cast<std::size_t>(f)].get(6 + f, 8));
        EXPECT_FALSE(moving.raw[static_cast<std::size_t>(f)].get(5 + f, 8));
        EXPECT_EQ(moving.cleaned[static_cast<std::size_t>(f)], moving.raw[static_cast<std::size_t>(f)]);
      }
    }
}

TEST(LabelMaps, AnObjectAbsentOnSomeFramesKeepsTheWholePlate) {
  TempDir dir;
  writeThreeObjects(dir);
  const LabelSequence labels = loadLabelSequence(dir.str(), {}, std::nullopt);
  const MaskSequence& late = labels.layers[2].masks;
  ASSERT_EQ(late.frameCount(), 4);
  EXPECT_EQ(late.first_frame, 0);
  EXPECT_EQ(late.raw[0].width(), 24);
  EXPECT_EQ(late.raw[0].countSet(), 0u);
  EXPECT_EQ(late.cleaned[0].countSet(), 0u);
  EXPECT_EQ(late.cleaned[1].countSet(), 30u);
  EXPECT_EQ(late.cleaned[3].countSet(), 0u);
  EXPECT_EQ(late.cleaned[3].height(), 16);
  EXPECT_TRUE(hasMessage(late.report, Severity::Info, "object 3 on frames 1-2; absent on frames 0, 3"));
  for (const Diagnostic& d : late.report) EXPECT_NE(d.severity, Severity::Warning) << d.message;
}

TEST(LabelMaps, CleaningFollowsTheObjectAcrossAnOcclusion) {
  TempDir dir;
  for (int f = 0; f < 4; ++f) {
    IdFrame frame(30, 12);
    if (f == 0) frame.fillRect(1, 1, 5, 5, 7);
    if (f == 3) {
      frame.fillRect(2, 2, 5, 5, 7);      // back where it was, 9 pixels
      frame.fillRect(12, 1, 28, 11, 7);   // and a larger stray part elsewhere
    }
    frame.fillRect(20, 0, 21, 1, 1);  // another object on every frame
    writeIdFrame(dir, frameName(f), frame);
  }
  const LabelSequence labels = loadLabelSequence(dir.str(), {}, 7);
  ASSERT_EQ(labels.layers.size(), 1u);
  const MaskSequence& seq = labels.layers[0].masks;
  EXPECT_EQ(seq.cleaned[3].countSet(), 9u);
  EXPECT_TRUE(seq.cleaned[3].get(2, 2));
  EXPECT_TRUE(hasMessage(seq.cleaning_report, Severity::Warning, "not the largest one on frame 3"));
}

TEST(LabelMaps, OnlyObjectKeepsThatIdAndAMissingIdListsThoseThere) {
  TempDir dir;
  writeThreeObjects(dir);
  const LabelSequence one = loadLabelSequence(dir.str(), {}, 2);
  ASSERT_EQ(one.layers.size(), 1u);
  EXPECT_EQ(one.layers[0].id, 2);
  EXPECT_EQ(one.layers[0].masks.frameCount(), 4);
  expectBadInput([&] { loadLabelSequence(dir.str(), {}, 9); }, {"object 9 is not in the label maps", "the ids there: 1-3"});
  expectBadInput([&] { loadLabelSequence(dir.str(), {}, 0); }, {"object 0", "0 is the background", "1-3"});
}

TEST(LabelMaps, SixteenBitGreyIds) {
  TempDir dir;
  for (int f = 0; f < 3; ++f) {
    IdFrame frame(20, 10, 16);
    frame.fillRect(1, 1, 6, 6, 1000);
    if (f > 0) frame.fillRect(10 + f, 2, 16 + f, 8, 300);
    writeIdFrame(dir, frameName(f), frame, 0);
  }
  const LabelSequence labels = loadLabelSequence(dir.str(), {}, std::nullopt);
  ASSERT_EQ(labels.layers.size(), 2u);
  EXPECT_EQ(labels.layers[0].id, 300);
  EXPECT_EQ(labels.layers[1].id, 1000);
  EXPECT_FALSE(labels.layers[0].colour);
  EXPECT_EQ(labels.layers[0].masks.raw[0].countSet(), 0u);
  EXPECT_EQ(labels.layers[0].masks.raw[2].countSet(), 36u);
  EXPECT_TRUE(labels.layers[0].masks.raw[2].get(12, 2));
  EXPECT_EQ(labels.layers[1].masks.cleaned[1].countSet(), 25u);
  EXPECT_TRUE(hasMessage(labels.report, Severity::Info, "ids from grey values"));
  EXPECT_FALSE(isLabelMapSequence(dir.str()));
}

// A page of ids: 1000 still, 300 moving right from frame 1 on.
testing::TiffPage idPage(int f, int bits, bool tiled) {
  testing::TiffPage p;
  p.width = 20, p.height = 18, p.bits = bits, p.tiled = tiled;
  p.samples.assign(20 * 18, 0.0);
  for (int y = 0; y < 18; ++y)
    for (int x = 0; x < 20; ++x) {
      if (x >= 1 && x < 6 && y >= 1 && y < 6) p.samples[static_cast<std::size_t>(y * 20 + x)] = bits == 8 ? 200 : 1000;
      if (f > 0 && x >= 10 + f && x < 16 + f && y >= 2 && y < 8) p.samples[static_cast<std::size_t>(y * 20 + x)] = 30;
    }
  return p;
}

TEST(LabelMaps, GreyTiffIdsInFilesAndPages) {
  for (const int bits : {8, 16}) {
    TempDir files, pages;
    std::vector<testing::TiffPage> all;
    for (int f = 0; f < 3; ++f) {
      all.push_back(idPage(f, bits, f == 1));
      ASSERT_TRUE(testing::writeTiff(files.file("ids_" + std::to_string(f) + ".tif"), {all.back()}));
    }
    ASSERT_TRUE(testing::writeTiff(pages.file("ids.tif"), all));
    for (const std::string& input : {files.str(), pages.file("ids.tif")}) {
      SCOPED_TRACE(input);
      const LabelSequence labels = loadLabelSequence(input, {}, std::nullopt);
      ASSERT_EQ(labels.layers.size(), 2u);
      EXPECT_EQ(labels.layers[0].id, 30);
      EXPECT_EQ(labels.layers[1].id, bits == 8 ? 200 : 1000);
      EXPECT_EQ(labels.layers[0].masks.raw[0].countSet(), 0u);
      EXPECT_EQ(labels.layers[0].masks.raw[2].countSet(), 36u);
      EXPECT_TRUE(labels.layers[0].masks.raw[2].get(12, 2));
      EXPECT_EQ(labels.layers[1].masks.raw[1].countSet(), 25u);
      EXPECT_TRUE(hasMessage(labels.report, Severity::Info, "ids from grey values"));
      EXPECT_FALSE(isLabelMapSequence(input));
    }
  }
  TempDir rgb;
  testing::TiffPage colour = idPage(0, 8, false);
  colour.channels = 3;
  colour.samples.resize(colour.samples.size() * 3, 0.0);
  ASSERT_TRUE(testing::writeTiff(rgb.file("ids_0.tif"), {colour}));
  expectBadInput([&] { loadLabelSequence(rgb.str(), {}, std::nullopt); },
                 {"ids_0.tif (frame 0)", "not a label map (an 8-bit RGB TIFF"});
}

TEST(LabelMaps, AutoDetectionTellsPaletteFromBinaryGrey) {
  TempDir palette, grey;
  writeThreeObjects(palette);
  ASSERT_TRUE(testing::writeRectMask(grey.file("m_0001.png"), 16, 12, 2, 2, 8, 8));
  EXPECT_TRUE(isLabelMapSequence(palette.str()));
  EXPECT_FALSE(isLabelMapSequence(grey.str()));
  expectBadInput([&] { isLabelMapSequence(grey.file("none")); }, {"none"});
}

TEST(LabelMaps, CorruptFrameIsNamedByFileAndFrame) {
  TempDir dir;
  writeThreeObjects(dir);
  const std::string path = dir.file(frameName(2));
  std::string png = testing::readFile(path);
  png[png.size() - 16] ^= 0x01;  // IDAT's CRC
  testing::writeFile(path, png);
  const Error e = expectBadInput([&] { loadLabelSequence(dir.str(), {}, std::nullopt); },
                                 {path + " (frame 2)", "bad CRC in chunk IDAT"});
  EXPECT_EQ(e.path(), path);
  EXPECT_EQ(e.frame(), 2);
  testing::writeFile(path, png.substr(0, 50));
  expectBadInput([&] { loadLabelSequence(dir.str(), {}, std::nullopt); }, {path + " (frame 2)", "truncated PNG"});
  ASSERT_TRUE(testing::writeRectMask(path, 24, 16, 1, 1, 4, 4));  // a binary grey mask: ids 255
  testing::Image rgb(24, 16, 3, 9);
  ASSERT_TRUE(testing::writePng(dir.file(frameName(1)), rgb));
  expectBadInput([&] { loadLabelSequence(dir.str(), {}, std::nullopt); },
                 {dir.file(frameName(1)) + " (frame 1)", "not a label map (an 8-bit RGB PNG"});
}

TEST(LabelMaps, PaletteAndGreyFramesDoNotMix) {
  TempDir dir;
  writeThreeObjects(dir);
  ASSERT_TRUE(testing::writeRectMask(dir.file(frameName(3)), 24, 16, 1, 1, 4, 4));
  expectBadInput([&] { loadLabelSequence(dir.str(), {}, std::nullopt); },
                 {dir.file(frameName(3)) + " (frame 3)", "a grey label map in a sequence of palette ones"});
}

TEST(LabelMaps, RangesGapsSizesAndLimitsAsForMasks) {
  TempDir dir;
  writeThreeObjects(dir);
  SequenceParams range;
  range.frames = FrameRange{1, 2};
  const LabelSequence part = loadLabelSequence(dir.str(), range, std::nullopt);
  ASSERT_EQ(part.layers.size(), 3u);
  EXPECT_EQ(part.layers[2].masks.first_frame, 1);
  EXPECT_EQ(part.layers[2].masks.frameCount(), 2);
  EXPECT_EQ(part.layers[2].masks.plateRange(), (FrameRange{1, 2}));
  range.frames = FrameRange{0, 0};
  expectBadInput([&] { loadLabelSequence(dir.str(), range, 3); }, {"object 3 is not in the label maps", "ids there: 1-2"});

  std::filesystem::remove(dir.file(frameName(2)));
  expectBadInput([&] { loadLabelSequence(dir.str(), {}, std::nullopt); }, {"gap in the sequence", frameName(2)});
  SequenceParams hold;
  hold.on_gap = GapPolicy::Hold;
  const LabelSequence held = loadLabelSequence(dir.str(), hold, std::nullopt);
  ASSERT_EQ(held.layers.size(), 3u);
  const MaskSequence& late = held.layers[2].masks;
  ASSERT_EQ(late.frameCount(), 4);
  EXPECT_EQ(late.raw[2], late.raw[1]);
  EXPECT_EQ(late.paths[2], late.paths[1]);
  EXPECT_TRUE(hasMessage(held.report, Severity::Warning, "held the previous frame"));

  SequenceParams small = hold;
  small.max_frame_pixels = 100;
  expectBadInput([&] { loadLabelSequence(dir.str(), small, std::nullopt); }, {frameName(0), "frame too large"});
  IdFrame wider(30, 16);
  wider.fillRect(0, 0, 2, 2, 1);
  writeIdFrame(dir, frameName(3), wider, 4);
  expectBadInput([&] { loadLabelSequence(dir.str(), hold, std::nullopt); }, {frameName(3), "expected 24x16", "found 30x16"});
}

TEST(LabelMaps, NoObjectAnywhereIsAnError) {
  TempDir dir;
  for (int f = 0; f < 2; ++f) writeIdFrame(dir, frameName(f), IdFrame(8, 8), 2);
  expectBadInput([&] { loadLabelSequence(dir.str(), {}, std::nullopt); }, {"no object in the label maps", "every pixel is 0"});
}

TEST(LabelMaps, ProgressAndCancel) {
  TempDir dir;
  writeThreeObjects(dir);
  double last = -1;
  Progress progress;
  progress.callback = [&](const std::string&, double f) {
    EXPECT_GE(f, last);
    last = f;
  };
  loadLabelSequence(dir.str(), {}, std::nullopt, progress);
  EXPECT_DOUBLE_EQ(last, 1.0);
  std::atomic<bool> cancel{true};
  Progress cancelled;
  cancelled.cancel_flag = &cancel;
  EXPECT_THROW(loadLabelSequence(dir.str(), {}, std::nullopt, cancelled), Cancelled);
}

}  // namespace
}  // namespace tutrace
