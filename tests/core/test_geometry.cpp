#include "tutrace/geometry.h"

#include <gtest/gtest.h>

#include "tutrace/animated_shape.h"

namespace tutrace {
namespace {

TEST(Geometry, SquareAreaAndPerimeter) {
  Polygon square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};  // clockwise on screen (y down): positive
  EXPECT_DOUBLE_EQ(signedArea(square), 16.0);
  EXPECT_DOUBLE_EQ(perimeter(square), 16.0);
  EXPECT_TRUE(isSimple(square));
}

TEST(Geometry, BowtieCrosses) {
  Polygon bowtie{{0, 0}, {4, 4}, {4, 0}, {0, 4}};
  auto crossings = findProperCrossings(bowtie);
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_EQ(crossings[0].edge_a, 0);
  EXPECT_EQ(crossings[0].edge_b, 2);
}

TEST(Geometry, TouchingIsNotAProperCrossing) {
  // Two triangles meeting at one vertex (a figure eight through a shared point).
  Polygon eight{{0, 0}, {2, 2}, {4, 0}, {4, 4}, {2, 2}, {0, 4}};
  EXPECT_TRUE(isSimple(eight));
  EXPECT_FALSE(segmentsCrossProperly({0, 0}, {2, 0}, {2, 0}, {3, 1}));
}

TEST(Geometry, PointSegmentDistance) {
  EXPECT_DOUBLE_EQ(pointSegmentDistance({1, 1}, {0, 0}, {2, 0}), 1.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance({3, 0}, {0, 0}, {2, 0}), 1.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance({0, 3}, {0, 0}, {0, 0}), 3.0);
}

TEST(Geometry, ManyVertexSpiralHasNoFalseCrossings) {
  Polygon circle;
  for (int i = 0; i < 2000; ++i) {
    double a = 2 * M_PI * i / 2000;
    circle.push_back({100 + 50 * std::cos(a), 100 + 50 * std::sin(a)});
  }
  EXPECT_TRUE(isSimple(circle));
  std::swap(circle[10], circle[1000]);
  EXPECT_FALSE(isSimple(circle));
}

TEST(AnimatedShape, LinearBetweenKeysHeldOutside) {
  AnimatedShape shape;
  shape.keyframes = {{2, {{0, 0}, {10, 0}}}, {6, {{4, 8}, {10, 4}}}};
  EXPECT_EQ(shape.evaluate(0)[0], (Vec2{0, 0}));
  EXPECT_EQ(shape.evaluate(9)[1], (Vec2{10, 4}));
  Polygon mid = shape.evaluate(3);
  EXPECT_DOUBLE_EQ(mid[0].x, 1.0);
  EXPECT_DOUBLE_EQ(mid[0].y, 2.0);
  EXPECT_DOUBLE_EQ(mid[1].y, 0.0 + 4.0 * 0.25);
}

TEST(AnimatedShape, HasKeyOnlyOnItsKeyFrames) {
  AnimatedShape shape;
  EXPECT_FALSE(shape.hasKeyAt(0));
  shape.keyframes = {{2, {{0, 0}}}, {6, {{4, 8}}}};
  EXPECT_TRUE(shape.hasKeyAt(2));
  EXPECT_TRUE(shape.hasKeyAt(6));
  EXPECT_FALSE(shape.hasKeyAt(3));  // inside the keys, interpolated
  EXPECT_FALSE(shape.hasKeyAt(7));  // held after the last
}

}  // namespace
}  // namespace tutrace
