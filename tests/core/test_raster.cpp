// Rasterizer tests: exact coverage of known polygons at pixel centres, even-odd rule.
#include "tutrace/raster.h"

#include <gtest/gtest.h>

#include "contour_test_util.h"
#include "tutrace/contour.h"

namespace tutrace {
namespace {

TEST(Raster, EmptyAndDegenerate) {
  EXPECT_EQ(rasterizePolygon({}, 8, 6).countSet(), 0u);
  EXPECT_EQ(rasterizePolygon({{1, 1}, {5, 5}}, 8, 6).countSet(), 0u);
  BitMask m = rasterizePolygon({{1, 1}, {5, 1}, {5, 4}}, 0, 0);
  EXPECT_TRUE(m.empty());
}

TEST(Raster, AxisAlignedRectangleCoversExactlyItsPixels) {
  Polygon rect{{3, 2}, {9, 2}, {9, 7}, {3, 7}};
  EXPECT_EQ(rasterizePolygon(rect, 12, 10), testutil::rectangleMask(12, 10, 3, 2, 6, 5));
  // The orientation does not matter for a fill.
  Polygon reversed(rect.rbegin(), rect.rend());
  EXPECT_EQ(rasterizePolygon(reversed, 12, 10), testutil::rectangleMask(12, 10, 3, 2, 6, 5));
}

TEST(Raster, ClipsToTheImage) {
  Polygon big{{-5, -5}, {20, -5}, {20, 20}, {-5, 20}};
  EXPECT_EQ(rasterizePolygon(big, 7, 4).countSet(), 28u);
}

TEST(Raster, RightTriangleKnownCoverage) {
  // Triangle (0,0), (8,0), (0,8): centre (i+.5, j+.5) is inside when i + j + 1 < 8;
  // centres on the hypotenuse (i + j + 1 == 8) are outside by the half-open rule in x.
  BitMask m = rasterizePolygon({{0, 0}, {8, 0}, {0, 8}}, 10, 10);
  BitMask expected = testutil::maskFrom(10, 10, [](int i, int j) { return i + j + 1 < 8; });
  EXPECT_EQ(m, expected);
  EXPECT_EQ(m.countSet(), 28u);
}

TEST(Raster, VerticesOnCentreRows) {
  // A diamond whose top, bottom and side vertices lie exactly on pixel-centre rows and
  // columns: |x - 5.5| + |y - 4.5| < 3 at centres, i.e. |i - 5| + |j - 4| < 3, plus the
  // centres on the left boundary (half-open rule in x), minus those on the right one.
  Polygon diamond{{5.5, 1.5}, {8.5, 4.5}, {5.5, 7.5}, {2.5, 4.5}};
  BitMask m = rasterizePolygon(diamond, 12, 10);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 12; ++i) {
      const double dx = i + 0.5 - 5.5, dy = j + 0.5 - 4.5;
      const double d = std::abs(dx) + std::abs(dy);
      bool expected = d < 3.0 || (d == 3.0 && dx < 0.0 && std::abs(dy) < 3.0);
      EXPECT_EQ(m.get(i, j), expected) << i << "," << j;
    }
}

TEST(Raster, CornerTraceRasterizesBackExactly) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    BitMask mask = testutil::randomBlob(120, 100, 15.0 + 4.0 * seed, seed, 7, 0.4);
    Polygon corners = traceBoundaryCorners(mask);
    EXPECT_EQ(rasterizePolygon(corners, 120, 100).countDifferent(mask), 0u) << "seed " << seed;
  }
}

TEST(Raster, EvenOddOnSelfOverlappingPolygon) {
  // Two overlapping squares drawn as one closed path through a shared point: the overlap
  // is covered twice and so is outside under even-odd.
  Polygon path{{0, 0}, {6, 0}, {6, 6}, {0, 6}, {0, 0}, {3, 3}, {9, 3}, {9, 9}, {3, 9}, {3, 3}};
  BitMask m = rasterizePolygon(path, 10, 10);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      bool a = i < 6 && j < 6, b = i >= 3 && i < 9 && j >= 3 && j < 9;
      EXPECT_EQ(m.get(i, j), a != b) << i << "," << j;
    }
  // A pentagram: the central pentagon is wound twice, hence empty.
  Polygon star;
  for (int k = 0; k < 5; ++k) {
    double a = -M_PI / 2 + 2 * M_PI * (2 * k) / 5;
    star.push_back({50 + 40 * std::cos(a), 50 + 40 * std::sin(a)});
  }
  BitMask s = rasterizePolygon(star, 100, 100);
  EXPECT_FALSE(s.get(50, 50));
  EXPECT_TRUE(s.get(49, 16));  // inside the top point
}

}  // namespace
}  // namespace tutrace
