// Stage 1 tests: boundary trace on pixel corners and the constrained QEM dense contour,
// on masks with known geometry.
#include "tutrace/contour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "contour_test_util.h"
#include "contour/qem_decimation.h"
#include "contour/straight_runs.h"
#include "tutrace/raster.h"

namespace tutrace {
namespace {

using testutil::distanceToPolygon;
using testutil::hausdorff;
using testutil::maskFrom;
using testutil::maxEdge;
using testutil::strictlySimple;

// Every traced boundary point is within err_max of the result (the decimation's invariant).
double maxBoundaryDeviation(const DenseContour& c) {
  double m = 0.0;
  for (Vec2 p : c.boundary) m = std::max(m, distanceToPolygon(p, c.vertices));
  return m;
}

// The checks every dense contour must pass.
void expectValidContour(const DenseContour& c, const ContourParams& params) {
  ASSERT_GE(c.vertices.size(), 3u);
  EXPECT_GT(signedArea(c.boundary), 0.0);
  EXPECT_GT(signedArea(c.vertices), 0.0);
  EXPECT_TRUE(isSimple(c.vertices));
  EXPECT_TRUE(strictlySimple(c.vertices));
  EXPECT_LE(maxEdge(c.vertices), params.d_max + 1e-9);
  EXPECT_LE(maxBoundaryDeviation(c), params.err_max + 1e-9);
}

// Consecutive corners are one unit crack apart, including the closing one.
void expectUnitCracks(const Polygon& corners) {
  for (std::size_t i = 0; i < corners.size(); ++i) {
    Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    EXPECT_DOUBLE_EQ(std::abs(a.x - b.x) + std::abs(a.y - b.y), 1.0) << "crack " << i;
  }
}

TEST(Contour, EmptyMaskGivesEmptyPolygons) {
  BitMask mask(10, 10);
  DenseContour c = extractDenseContour(mask, {});
  EXPECT_TRUE(c.boundary.empty());
  EXPECT_TRUE(c.vertices.empty());
  EXPECT_TRUE(traceBoundaryCorners(BitMask()).empty());
  EXPECT_TRUE(traceBoundaryMidpoints(BitMask()).empty());
}

TEST(Contour, SinglePixel) {
  BitMask mask(5, 5);
  mask.set(2, 3);
  Polygon corners = traceBoundaryCorners(mask);
  ASSERT_EQ(corners.size(), 4u);
  EXPECT_EQ(corners[0], (Vec2{2, 3}));  // top-left corner first, then along +x
  EXPECT_EQ(corners[1], (Vec2{3, 3}));
  EXPECT_DOUBLE_EQ(signedArea(corners), 1.0);
  Polygon mid = crackMidpoints(corners);
  EXPECT_EQ(mid[0], (Vec2{2.5, 3}));
  ContourParams params;
  DenseContour c = extractDenseContour(mask, params);
  expectValidContour(c, params);
  EXPECT_GT(signedArea(c.vertices), 0.1);  // non-degenerate
}

TEST(Contour, RectangleTraceIsExact) {
  BitMask mask = testutil::rectangleMask(64, 48, 10, 8, 40, 30);
  Polygon corners = traceBoundaryCorners(mask);
  EXPECT_EQ(corners.size(), 2u * (40 + 30));
  EXPECT_EQ(corners.front(), (Vec2{10, 8}));
  EXPECT_DOUBLE_EQ(signedArea(corners), 40.0 * 30.0);
  expectUnitCracks(corners);
  Polygon mid = crackMidpoints(corners);
  EXPECT_EQ(mid.size(), corners.size());
  EXPECT_TRUE(strictlySimple(mid));
}

TEST(Contour, RectangleDenseContour) {
  BitMask mask = testutil::rectangleMask(64, 48, 10, 8, 40, 30);
  ContourParams params;  // d_max 20, err_max 2
  DenseContour c = extractDenseContour(mask, params);
  expectValidContour(c, params);
  const Polygon truth{{10, 8}, {50, 8}, {50, 38}, {10, 38}};
  EXPECT_LE(hausdorff(c.vertices, truth), params.err_max + 0.75);
  // Perimeter 140 with edges <= 20 needs at least 7 vertices; the corners cost a few more.
  EXPECT_GE(c.vertices.size(), 7u);
  EXPECT_LE(c.vertices.size(), 16u);
}

TEST(Contour, DiskDenseContour) {
  const double r = 50.0, cx = 80.0, cy = 70.0;
  BitMask mask = testutil::diskMask(160, 140, cx, cy, r);
  ContourParams params;
  DenseContour c = extractDenseContour(mask, params);
  expectValidContour(c, params);
  double h = 0.0;
  for (Vec2 p : testutil::sampleOutline(c.vertices, 0.05)) h = std::max(h, std::abs(std::hypot(p.x - cx, p.y - cy) - r));
  for (int i = 0; i < 4000; ++i) {
    double a = 2.0 * M_PI * i / 4000;
    h = std::max(h, distanceToPolygon({cx + r * std::cos(a), cy + r * std::sin(a)}, c.vertices));
  }
  EXPECT_LE(h, params.err_max + 1.0);
  // Lower bound: every edge <= d_max, so n >= perimeter / d_max. Upper bound: while only
  // the length constraint binds (a chord of d_max sags 1 px here, under err_max), any
  // three consecutive edges of the result sum to more than d_max (else their middle edge
  // could still collapse), so n <= 3 * perimeter / d_max.
  const double per = perimeter(c.vertices);
  EXPECT_GE(static_cast<double>(c.vertices.size()), per / params.d_max);
  EXPECT_LE(static_cast<double>(c.vertices.size()), 3.0 * per / params.d_max);
  std::cout << "[ disk r=50 ] " << c.boundary.size() << " cracks -> " << c.vertices.size() << " vertices\n";
}

TEST(Contour, CornerTouchingCheckerboard) {
  // 3x3 checkerboard: five pixels joined only by corners (four saddle corners, each
  // visited twice), no holes since every background pixel reaches the outside.
  BitMask mask = maskFrom(9, 9, [](int x, int y) { return x >= 3 && x < 6 && y >= 3 && y < 6 && (x + y) % 2 == 0; });
  Polygon corners = traceBoundaryCorners(mask);
  EXPECT_EQ(corners.size(), 20u);  // 5 pixels x 4 cracks, none shared
  expectUnitCracks(corners);
  EXPECT_DOUBLE_EQ(signedArea(corners), 5.0);
  EXPECT_TRUE(isSimple(corners));  // it touches itself at the saddles, never crosses
  EXPECT_TRUE(strictlySimple(crackMidpoints(corners)));
  EXPECT_EQ(rasterizePolygon(corners, 9, 9), mask);
  for (double d_max : {1.5, 3.0, 20.0}) {
    ContourParams params{d_max, 1.0};
    expectValidContour(extractDenseContour(mask, params), params);
  }
}

TEST(Contour, DiagonalChain) {
  BitMask mask = maskFrom(12, 12, [](int x, int y) { return x == y && x >= 2 && x < 10; });
  Polygon corners = traceBoundaryCorners(mask);
  EXPECT_EQ(corners.size(), 32u);
  expectUnitCracks(corners);
  EXPECT_DOUBLE_EQ(signedArea(corners), 8.0);
  EXPECT_EQ(rasterizePolygon(corners, 12, 12), mask);
  ContourParams params;
  expectValidContour(extractDenseContour(mask, params), params);
}

TEST(Contour, SeveralComponentsTraceTheFirstInRasterOrder) {
  // The small square comes first in raster order (higher up), the big one is larger.
  BitMask mask = testutil::rectangleMask(30, 30, 20, 2, 3, 3);
  for (int y = 8; y < 28; ++y)
    for (int x = 2; x < 25; ++x) mask.set(x, y);
  Polygon corners = traceBoundaryCorners(mask);
  EXPECT_EQ(corners.front(), (Vec2{20, 2}));
  EXPECT_DOUBLE_EQ(signedArea(corners), 9.0);
}

TEST(Contour, HolesAreIgnoredByTheOuterTrace) {
  BitMask mask = testutil::rectangleMask(20, 20, 2, 2, 10, 10);
  mask.set(6, 6, false);
  Polygon corners = traceBoundaryCorners(mask);
  EXPECT_EQ(corners.size(), 40u);
  EXPECT_DOUBLE_EQ(signedArea(corners), 100.0);
}

TEST(Contour, AntennaAndSlotStaySimple) {
  // A block with a 1-px antenna on top and a 1-px slot cut into it from below.
  BitMask mask = maskFrom(60, 70, [](int x, int y) {
    bool block = x >= 10 && x < 50 && y >= 25 && y < 60;
    bool antenna = x == 30 && y >= 5 && y < 25;
    bool slot = x == 20 && y >= 35;
    bool diagonal_antenna = y < 25 && y >= 12 && x == 40 + (25 - y) / 2;  // a 1-px staircase
    return (block && !slot) || antenna || diagonal_antenna;
  });
  mask = testutil::cleanReference(mask);
  EXPECT_EQ(rasterizePolygon(traceBoundaryCorners(mask), 60, 70), mask);
  for (double d_max : {4.0, 10.0, 20.0, 40.0})
    for (double err_max : {0.5, 2.0, 4.0}) {
      ContourParams params{d_max, err_max};
      SCOPED_TRACE(testing::Message() << "d_max " << d_max << " err_max " << err_max);
      expectValidContour(extractDenseContour(mask, params), params);
    }
}

TEST(Contour, ThinCombStaysSimple) {
  // Teeth and gaps one pixel wide: the stress case for the crossing test.
  BitMask mask = maskFrom(50, 40, [](int x, int y) {
    bool base = y >= 25 && y < 32 && x >= 5 && x < 45;
    bool tooth = y >= 5 && y < 25 && x >= 5 && x < 45 && x % 2 == 1;
    return base || tooth;
  });
  for (double d_max : {3.0, 20.0, 60.0}) {
    ContourParams params{d_max, 3.0};
    SCOPED_TRACE(testing::Message() << "d_max " << d_max);
    expectValidContour(extractDenseContour(mask, params), params);
  }
}

// The one-walk midpoint trace equals the midpoints of the corner trace, also where the
// foreground touches the image border or a row's last word (widths 64 and 65).
TEST(Contour, MidpointTraceMatchesCornerTrace) {
  for (int width : {63, 64, 65, 130}) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
      SCOPED_TRACE(testing::Message() << "width " << width << " seed " << seed);
      BitMask blob = testutil::randomBlob(width, 50, 10.0 + 3.0 * seed, seed, 6, 0.35);
      EXPECT_EQ(traceBoundaryMidpoints(blob), crackMidpoints(traceBoundaryCorners(blob)));
    }
    BitMask full = testutil::rectangleMask(width, 40, 0, 0, width, 40);
    const Polygon corners = traceBoundaryCorners(full);
    EXPECT_EQ(corners.size(), 2u * (static_cast<std::size_t>(width) + 40));
    EXPECT_EQ(traceBoundaryMidpoints(full), crackMidpoints(corners));
    // Foreground on both sides of the 64-pixel word boundary, in the first and last rows.
    BitMask seam = testutil::maskFrom(width, 40, [&](int x, int y) { return (x >= 60 || x < 3) && (y < 2 || y >= 38); });
    EXPECT_EQ(traceBoundaryMidpoints(seam), crackMidpoints(traceBoundaryCorners(seam)));
  }
}

TEST(Contour, RandomBlobs) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    BitMask mask = testutil::randomBlob(200, 160, 20.0 + 5.0 * seed, seed, 6, 0.35);
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    Polygon corners = traceBoundaryCorners(mask);
    expectUnitCracks(corners);
    EXPECT_GT(signedArea(corners), 0.0);
    EXPECT_EQ(rasterizePolygon(corners, 200, 160), mask);
    EXPECT_TRUE(strictlySimple(crackMidpoints(corners)));
    for (double d_max : {5.0, 20.0}) {
      ContourParams params{d_max, 1.5};
      expectValidContour(extractDenseContour(mask, params), params);
    }
  }
}

TEST(Contour, Deterministic) {
  BitMask mask = testutil::randomBlob(300, 200, 70.0, 7, 6, 0.3);
  ContourParams params{12.0, 1.5};
  DenseContour a = extractDenseContour(mask, params);
  DenseContour b = extractDenseContour(mask, params);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]);
}

TEST(Contour, FullFrameBlobIsValid) {
  // An 854 x 480 frame holding a blob with a perimeter of about 2000 cracks.
  BitMask mask = testutil::randomBlob(854, 480, 190.0, 3, 6, 0.3);
  ContourParams params;
  DenseContour c = extractDenseContour(mask, params);
  expectValidContour(c, params);
}

// The straight-run pre-pass of the decimation: increasing indices from 0; every point a
// chord skips within `tolerance` of it; chords at most max_length unless they join
// consecutive points.
void expectStraightRuns(const Polygon& boundary, const std::vector<int>& kept, double tolerance, double max_length) {
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.front(), 0);
  const int n = static_cast<int>(boundary.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const int from = kept[i], to = i + 1 < kept.size() ? kept[i + 1] : n;
    ASSERT_LT(from, to);
    const Vec2 a = boundary[static_cast<std::size_t>(from)], b = boundary[static_cast<std::size_t>(to % n)];
    if (to > from + 1) {
      EXPECT_LE(distance(a, b), max_length + 1e-9) << "chord " << i;
    }
    for (int j = from + 1; j < to; ++j)
      EXPECT_LE(pointSegmentDistance(boundary[static_cast<std::size_t>(j)], a, b), tolerance + 1e-9)
          << "point " << j << " on chord " << i;
  }
}

Polygon keptPoints(const Polygon& boundary, const std::vector<int>& kept) {
  Polygon out;
  for (int k : kept) out.push_back(boundary[static_cast<std::size_t>(k)]);
  return out;
}

TEST(StraightRuns, RectangleIsAnOctagon) {
  // The crack midpoints of a rectangle: four straight sides, each corner cut by one
  // diagonal edge.
  const Polygon boundary = crackMidpoints(traceBoundaryCorners(testutil::rectangleMask(64, 48, 10, 8, 40, 30)));
  const std::vector<int> exact = straightRunVertices(boundary, 0.0, 1000.0);
  expectStraightRuns(boundary, exact, 0.0, 1000.0);
  EXPECT_EQ(exact.size(), 8u);
  EXPECT_DOUBLE_EQ(signedArea(keptPoints(boundary, exact)), signedArea(boundary));  // the same polygon
  for (double max_length : {5.0, 20.0, 1000.0}) {
    const std::vector<int> kept = straightRunVertices(boundary, 0.5, max_length);
    expectStraightRuns(boundary, kept, 0.5, max_length);
    EXPECT_LE(kept.size(), exact.size() + static_cast<std::size_t>(perimeter(boundary) / max_length) + 4);
  }
}

TEST(StraightRuns, StaircaseNeedsTheTolerance) {
  // A parallelogram with slope 1/3 sides: exactly collinear runs are one stair long,
  // while 0.5 px chords span several stairs.
  BitMask mask = maskFrom(80, 60, [](int x, int y) { return x >= 5 && x < 65 && 3 * y >= x + 25 && 3 * y < x + 85; });
  const Polygon boundary = crackMidpoints(traceBoundaryCorners(mask));
  const std::vector<int> exact = straightRunVertices(boundary, 0.0, 1000.0);
  const std::vector<int> loose = straightRunVertices(boundary, 0.5, 1000.0);
  expectStraightRuns(boundary, exact, 0.0, 1000.0);
  expectStraightRuns(boundary, loose, 0.5, 1000.0);
  EXPECT_GE(exact.size(), 40u);  // two per stair on the slanted sides
  EXPECT_LE(loose.size(), 16u);
  EXPECT_TRUE(strictlySimple(keptPoints(boundary, loose)));
  for (double d_max : {5.0, 20.0, 60.0})
    for (double err_max : {0.5, 1.0, 2.0}) {
      ContourParams params{d_max, err_max};
      SCOPED_TRACE(testing::Message() << "d_max " << d_max << " err_max " << err_max);
      expectValidContour(extractDenseContour(mask, params), params);
    }
}

TEST(StraightRuns, ChordsThatTouchFallBackToExactRuns) {
  // A strip whose two sides are interleaved zigzags (a zipper, about 0.1 px apart at
  // the closest): each side's chord runs along its tips, 0.4 px from its other points,
  // and passes the other side's tips, so the pre-pass polygon touches itself. The
  // decimation must then start from the exact runs and still return a strictly simple
  // polygon within err_max.
  Polygon boundary;
  for (int x = 0; x <= 40; ++x) boundary.push_back({static_cast<double>(x), x % 2 == 0 ? 0.4 : 0.0});
  for (int x = 40; x >= 0; --x) boundary.push_back({static_cast<double>(x) + 0.5, x % 2 == 0 ? 0.3 : 0.8});
  if (signedArea(boundary) < 0.0) std::reverse(boundary.begin(), boundary.end());
  ASSERT_TRUE(strictlySimple(boundary));
  EXPECT_FALSE(strictlySimple(keptPoints(boundary, straightRunVertices(boundary, 0.49, 20.0))));
  for (double err_max : {0.5, 2.0}) {
    SCOPED_TRACE(testing::Message() << "err_max " << err_max);
    const Polygon out = decimateBoundaryQem(boundary, 20.0, err_max);
    EXPECT_TRUE(strictlySimple(out));
    EXPECT_GT(signedArea(out), 0.0);
    EXPECT_LE(maxEdge(out), 20.0 + 1e-9);
    for (Vec2 p : boundary) EXPECT_LE(distanceToPolygon(p, out), err_max + 1e-9);
  }
}

TEST(StraightRuns, RealisticBoundaries) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Polygon boundary = crackMidpoints(traceBoundaryCorners(testutil::randomBlob(300, 240, 90.0, seed, 6, 0.3)));
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    const std::vector<int> exact = straightRunVertices(boundary, 0.0, 20.0);
    const std::vector<int> loose = straightRunVertices(boundary, 0.5, 20.0);
    expectStraightRuns(boundary, exact, 0.0, 20.0);
    expectStraightRuns(boundary, loose, 0.5, 20.0);
    EXPECT_LT(loose.size(), exact.size());
    EXPECT_LT(4 * loose.size(), boundary.size());
  }
}

}  // namespace
}  // namespace tutrace
