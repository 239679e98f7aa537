// Metrics tests: exact error counts for shapes equal to / offset from the masks, and
// overlay PNGs that read back.
#include "tutrace/metrics.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <fstream>

#include "contour_test_util.h"
#include "tutrace/contour.h"
#include "tutrace/error.h"

namespace tutrace {
namespace {

// A sequence of `frames` rectangles moving right one pixel per frame.
MaskSequence movingRectangles(int frames, int first_frame = 0) {
  MaskSequence seq;
  seq.width = 40;
  seq.height = 30;
  seq.first_frame = first_frame;
  for (int f = 0; f < frames; ++f) {
    BitMask m = testutil::rectangleMask(40, 30, 5 + f, 6, 12, 10);
    seq.raw.push_back(m);
    seq.cleaned.push_back(m);
    seq.paths.push_back("frame" + std::to_string(f) + ".png");
  }
  return seq;
}

Polygon rect(double x0, double y0, double w, double h) { return {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}}; }

// One keyframe per frame, the exact rectangle shifted by `dx`.
AnimatedShape shapeFor(const MaskSequence& seq, double dx) {
  AnimatedShape shape;
  shape.width = seq.width;
  shape.height = seq.height;
  shape.first_frame = seq.first_frame;
  shape.last_frame = seq.lastFrame();
  for (int f = 0; f < seq.frameCount(); ++f) shape.keyframes.push_back({seq.first_frame + f, rect(5 + f + dx, 6, 12, 10)});
  return shape;
}

TEST(Metrics, ExactShapeScoresZero) {
  MaskSequence seq = movingRectangles(6, 100);
  ShapeMetrics m = measureShape(shapeFor(seq, 0.0), seq);
  ASSERT_EQ(m.frames.size(), 6u);
  EXPECT_EQ(m.frames[0].frame, 100);
  EXPECT_EQ(m.frames[5].frame, 105);
  EXPECT_DOUBLE_EQ(m.error_raw_e4, 0.0);
  EXPECT_DOUBLE_EQ(m.error_cleaned_e4, 0.0);
  EXPECT_EQ(m.vertex_count, 4);
  EXPECT_EQ(m.keyframe_count, 6);
  EXPECT_EQ(m.complexity, 24);
  EXPECT_EQ(m.crossing_frames, 0);
  for (const FrameMetrics& fm : m.frames) EXPECT_EQ(fm.zero_length_edges, 0);
}

TEST(Metrics, OnePixelOffsetGivesExactCount) {
  MaskSequence seq = movingRectangles(5);
  // Shifted right by one pixel: one column of 10 pixels added, one missed, per frame.
  ShapeMetrics m = measureShape(shapeFor(seq, 1.0), seq);
  for (const FrameMetrics& fm : m.frames) {
    EXPECT_EQ(fm.error_pixels_raw, 20);
    EXPECT_EQ(fm.error_pixels_cleaned, 20);
  }
  EXPECT_DOUBLE_EQ(m.error_cleaned_e4, 1e4 * 20.0 / (40.0 * 30.0));
  // Raw differs from cleaned: a speck the cleaner removed counts against the raw error only.
  seq.raw[2].set(35, 25);
  ShapeMetrics r = measureShape(shapeFor(seq, 1.0), seq);
  EXPECT_EQ(r.frames[2].error_pixels_raw, 21);
  EXPECT_EQ(r.frames[2].error_pixels_cleaned, 20);
  EXPECT_DOUBLE_EQ(r.error_raw_e4, 1e4 * 101.0 / (40.0 * 30.0 * 5.0));
}

TEST(Metrics, LifetimeCrossingsAndZeroLengthEdges) {
  MaskSequence seq = movingRectangles(4, 10);
  AnimatedShape shape = shapeFor(seq, 0.0);
  shape.first_frame = 11;  // frame 10 rasterizes as empty: every mask pixel is missed
  shape.keyframes[2].points = {{5, 6}, {19, 16}, {19, 6}, {5, 16}, {5, 16}};  // bowtie + repeated point
  for (Keyframe& k : shape.keyframes) k.points.resize(5, k.points.back());
  ShapeMetrics m = measureShape(shape, seq);
  EXPECT_EQ(m.frames[0].error_pixels_cleaned, 120);
  EXPECT_EQ(m.frames[0].crossings, 0);
  EXPECT_EQ(m.frames[2].crossings, 1);
  EXPECT_EQ(m.frames[2].zero_length_edges, 1);
  EXPECT_EQ(m.crossing_frames, 1);
  EXPECT_EQ(m.vertex_count, 5);
}

TEST(Metrics, PolygonSequenceError) {
  MaskSequence seq = movingRectangles(3);
  std::vector<Polygon> exact, shifted;
  for (int f = 0; f < 3; ++f) {
    exact.push_back(traceBoundaryCorners(seq.cleaned[static_cast<std::size_t>(f)]));
    shifted.push_back(rect(5 + f, 7, 12, 10));  // one row down: 12 added + 12 missed
  }
  EXPECT_DOUBLE_EQ(polygonSequenceErrorE4(exact, seq), 0.0);
  EXPECT_DOUBLE_EQ(polygonSequenceErrorE4(shifted, seq), 1e4 * 24.0 / (40.0 * 30.0));
  exact.pop_back();
  EXPECT_THROW(polygonSequenceErrorE4(exact, seq), Error);
}

TEST(Metrics, DenseContoursAreCloseToTheMasks) {
  MaskSequence seq;
  seq.width = 200;
  seq.height = 160;
  std::vector<Polygon> contours;
  for (unsigned f = 0; f < 5; ++f) {
    seq.cleaned.push_back(testutil::randomBlob(200, 160, 50.0, 11 + f, 6, 0.3));
    contours.push_back(extractDenseContour(seq.cleaned.back(), {}).vertices);
  }
  seq.raw = seq.cleaned;
  const double e4 = polygonSequenceErrorE4(contours, seq);
  EXPECT_GT(e4, 0.0);
  EXPECT_LT(e4, 150.0);  // well under 1.5% of the frame
}

TEST(Metrics, OverlaysAreValidPngs) {
  MaskSequence seq = movingRectangles(3, 7);
  AnimatedShape shape = shapeFor(seq, 1.0);
  shape.keyframes.erase(shape.keyframes.begin() + 1);  // frame 8 is interpolated, not a key
  const std::string dir = (std::filesystem::path(testing::TempDir()) / "tutrace_overlays" / "nested").string();
  std::filesystem::remove_all(dir);
  writeOverlays(dir, shape, seq);
  for (int frame : {7, 8, 9}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", frame);
    const std::string path = (std::filesystem::path(dir) / name).string();
    int w = 0, h = 0, comp = 0;
    ASSERT_EQ(stbi_info(path.c_str(), &w, &h, &comp), 1) << path;
    EXPECT_EQ(w, 40);
    EXPECT_EQ(h, 30);
    EXPECT_EQ(comp, 3);
    unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &comp, 3);
    ASSERT_NE(pixels, nullptr);
    // Keyframes get a border; the interpolated frame 8 does not.
    const bool border = pixels[0] != pixels[(15 * 40 + 30) * 3] && pixels[0] > 200;
    EXPECT_EQ(border, frame != 8) << frame;
    stbi_image_free(pixels);
  }
  std::filesystem::remove_all(std::filesystem::path(testing::TempDir()) / "tutrace_overlays");
}

TEST(Metrics, OverlayFailureNamesTheFile) {
  MaskSequence seq = movingRectangles(1);
  const std::string file = (std::filesystem::path(testing::TempDir()) / "tutrace_not_a_dir").string();
  std::ofstream(file) << "x";
  try {
    writeOverlays(file, shapeFor(seq, 0.0), seq);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::OutputFailed);
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos);
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace tutrace
