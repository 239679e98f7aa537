// Contour matching: vertex normals, ICP registration, normal-checked matches.
#include "tutrace/matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tutrace {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Resamples the closed polyline through `corners` at `count` points equally spaced
// in arc length, starting `phase` (in units of the spacing) after corners[0].
Polygon resample(const Polygon& corners, int count, double phase = 0.0) {
  const double total = perimeter(corners);
  const double step = total / count;
  Polygon out;
  std::size_t edge = 0;
  double edge_start = 0.0;
  for (int k = 0; k < count; ++k) {
    const double s = (k + phase) * step;
    double len = distance(corners[edge], corners[(edge + 1) % corners.size()]);
    while (s > edge_start + len && edge + 1 < corners.size()) {
      edge_start += len;
      ++edge;
      len = distance(corners[edge], corners[(edge + 1) % corners.size()]);
    }
    out.push_back(lerp(corners[edge], corners[(edge + 1) % corners.size()], (s - edge_start) / len));
  }
  return out;
}

// Resample with a target spacing (px) instead of a count.
Polygon resampleSpacing(const Polygon& corners, double spacing, double phase = 0.0) {
  return resample(corners, static_cast<int>(std::lround(perimeter(corners) / spacing)), phase);
}

Polygon transformed(const Polygon& polygon, const RigidTransform& t) {
  Polygon out;
  for (Vec2 p : polygon) out.push_back(t.apply(p));
  return out;
}

// An asymmetric L (no rotational or mirror symmetry), positive signedArea, roughly
// centred on the origin.
Polygon lShapeCorners() {
  Polygon corners{{0, 0}, {20, 0}, {20, 40}, {50, 40}, {50, 60}, {0, 60}};
  for (Vec2& p : corners) p = p - Vec2{20, 30};
  return corners;
}

// A 60x60 block with a slot cut down from the top edge between x = slot_left and
// x = 31, 40 px deep. Integer corners, so 1 px sampling puts vertices on integers.
Polygon slotShapeCorners(double slot_left) {
  return {{0, 0}, {slot_left, 0}, {slot_left, 40}, {31, 40}, {31, 0}, {60, 0}, {60, 60}, {0, 60}};
}

TEST(RigidTransform, InverseAndRotate) {
  RigidTransform t;
  t.angle = 0.3;
  t.scale = 1.25;
  t.translation = {4, -2};
  const Vec2 p{3, 7};
  const Vec2 back = t.inverse().apply(t.apply(p));
  EXPECT_NEAR(back.x, p.x, 1e-12);
  EXPECT_NEAR(back.y, p.y, 1e-12);
  const Vec2 r = t.rotate({1, 0});
  EXPECT_NEAR(r.x, std::cos(0.3), 1e-15);
  EXPECT_NEAR(r.y, std::sin(0.3), 1e-15);
  EXPECT_NEAR(norm(t.rotate({3, 4})), 5.0, 1e-12);  // rotate() ignores the scale
}

TEST(VertexNormals, SquarePointsOutwardInBothOrientations) {
  const Polygon square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};  // positive signedArea (y down)
  ASSERT_GT(signedArea(square), 0.0);
  const double h = std::sqrt(0.5);
  const std::vector<Vec2> want{{-h, -h}, {h, -h}, {h, h}, {-h, h}};  // away from the centre (2, 2)
  const auto normals = vertexNormals(square);
  ASSERT_EQ(normals.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(normals[i].x, want[i].x, 1e-12) << i;
    EXPECT_NEAR(normals[i].y, want[i].y, 1e-12) << i;
  }
  const Polygon reversed{{0, 0}, {0, 4}, {4, 4}, {4, 0}};  // negative signedArea
  ASSERT_LT(signedArea(reversed), 0.0);
  const std::vector<Vec2> want_rev{want[0], want[3], want[2], want[1]};
  const auto normals_rev = vertexNormals(reversed);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(normals_rev[i].x, want_rev[i].x, 1e-12) << i;
    EXPECT_NEAR(normals_rev[i].y, want_rev[i].y, 1e-12) << i;
  }
}

TEST(VertexNormals, EdgeMidpointsAndDuplicates) {
  // Vertices in the middle of edges get the edge normal; a repeated vertex is skipped.
  const Polygon square{{0, 0}, {2, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}};
  const auto normals = vertexNormals(square);
  for (int i : {1, 2}) {
    EXPECT_NEAR(normals[i].x, 0.0, 1e-12);
    EXPECT_NEAR(normals[i].y, -1.0, 1e-12);
  }
  for (Vec2 n : normals) EXPECT_NEAR(norm(n), 1.0, 1e-12);
  EXPECT_TRUE(vertexNormals({}).empty());
  const auto point = vertexNormals({{1, 1}, {1, 1}});
  EXPECT_EQ(point[0], (Vec2{0, 0}));
}

TEST(RegisterContours, RecoversRotationAndTranslation) {
  const Polygon corners = lShapeCorners();
  const Polygon source = resampleSpacing(corners, 0.5);
  RigidTransform truth;
  truth.angle = 7.0 * kDeg;
  truth.translation = {12, -5};
  // Different sampling phase: no target vertex coincides with a moved source vertex.
  const Polygon target = transformed(resampleSpacing(corners, 0.5, 0.37), truth);
  const RigidTransform t = registerContours(source, target, MatchParams{});
  EXPECT_NEAR(t.angle / kDeg, 7.0, 0.2);
  EXPECT_NEAR(t.translation.x, 12.0, 0.3);
  EXPECT_NEAR(t.translation.y, -5.0, 0.3);
  EXPECT_DOUBLE_EQ(t.scale, 1.0);
}

TEST(RegisterContours, SimilarityRecoversScale) {
  const Polygon corners = lShapeCorners();
  const Polygon source = resampleSpacing(corners, 0.5);
  RigidTransform truth;
  truth.angle = -5.0 * kDeg;
  truth.scale = 1.1;
  truth.translation = {3, 4};
  const Polygon target = transformed(resampleSpacing(corners, 0.5, 0.5), truth);
  MatchParams params;
  params.similarity = true;
  const RigidTransform t = registerContours(source, target, params);
  EXPECT_NEAR(t.scale, 1.1, 0.005);
  EXPECT_NEAR(t.angle / kDeg, -5.0, 0.2);
  EXPECT_NEAR(t.translation.x, 3.0, 0.3);
  EXPECT_NEAR(t.translation.y, 4.0, 0.3);
}

TEST(RegisterContours, NeverAReflection) {
  const Polygon target = resampleSpacing(lShapeCorners(), 0.5);
  // Mirror image (x -> -x), reversed to keep the orientation positive.
  Polygon mirrored;
  for (auto it = target.rbegin(); it != target.rend(); ++it) mirrored.push_back({-it->x + 3.0, it->y});
  ASSERT_GT(signedArea(mirrored), 0.0);
  for (bool similarity : {false, true}) {
    MatchParams params;
    params.similarity = similarity;
    const RigidTransform t = registerContours(mirrored, target, params);
    // Jacobian of apply(): a proper rotation times a positive scale.
    const Vec2 o = t.apply({0, 0}), ex = t.apply({1, 0}) - o, ey = t.apply({0, 1}) - o;
    EXPECT_GT(cross(ex, ey), 0.0);
    EXPECT_GT(t.scale, 0.0);
    EXPECT_TRUE(std::isfinite(t.angle));
  }
}

TEST(RegisterContours, EmptyInputsGiveIdentity) {
  const Polygon square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  for (const RigidTransform& t : {registerContours({}, square, {}), registerContours(square, {}, {})}) {
    EXPECT_EQ(t.angle, 0.0);
    EXPECT_EQ(t.scale, 1.0);
    EXPECT_EQ(t.translation, (Vec2{0, 0}));
  }
}

TEST(MatchContours, IdenticalContoursMatchThemselves) {
  const Polygon contour = resampleSpacing(lShapeCorners(), 1.0);
  const FrameMatch m = matchContours(contour, contour, MatchParams{});
  ASSERT_EQ(m.forward.size(), contour.size());
  ASSERT_EQ(m.backward.size(), contour.size());
  for (int i = 0; i < static_cast<int>(contour.size()); ++i) {
    EXPECT_EQ(m.forward[i], i);
    EXPECT_EQ(m.backward[i], i);
  }
  EXPECT_NEAR(m.transform.angle, 0.0, 1e-12);
  EXPECT_NEAR(m.transform.translation.x, 0.0, 1e-9);
  EXPECT_NEAR(m.transform.translation.y, 0.0, 1e-9);
  EXPECT_LT(m.rms_residual, 1e-9);
}

TEST(MatchContours, NormalCheckRejectsTheOppositeSlotWall) {
  // Frame f: slot walls 2 px apart (x = 29 and 31). Frame f+1: the left wall moved
  // out to x = 26.5, so for a vertex on the left wall of f the nearest vertex of f+1
  // is on the right wall (2 px away) rather than its own wall (2.5 px away).
  const Polygon from = resampleSpacing(slotShapeCorners(29), 1.0);
  const Polygon to = resampleSpacing(slotShapeCorners(26.5), 1.0);
  const FrameMatch m = matchContours(from, to, MatchParams{});
  const auto to_normals = vertexNormals(to);
  int checked = 0;
  for (int i = 0; i < static_cast<int>(from.size()); ++i) {
    const Vec2 p = from[i];
    if (std::abs(p.x - 29.0) > 1e-9 || p.y < 10.0 || p.y > 30.0) continue;
    ++checked;
    // Plain nearest neighbour after alignment: on the opposite (right) wall.
    const Vec2 moved = m.transform.apply(p);
    int nearest = 0;
    for (int j = 1; j < static_cast<int>(to.size()); ++j)
      if (squaredNorm(to[j] - moved) < squaredNorm(to[nearest] - moved)) nearest = j;
    ASSERT_NEAR(to[nearest].x, 31.0, 1e-9) << "test setup: the trap is not armed at y=" << p.y;
    // The match: the left wall of f+1, whose normal agrees.
    ASSERT_GE(m.forward[i], 0) << p.y;
    EXPECT_NEAR(to[m.forward[i]].x, 26.5, 1e-9) << p.y;
    EXPECT_GT(to_normals[m.forward[i]].x, 0.9);
  }
  EXPECT_EQ(checked, 21);
}

TEST(MatchContours, ClosedSlotWallsStayUnmatched) {
  // Frame f+1 has no slot at all: deep slot-wall vertices of frame f have no vertex
  // with an agreeing normal nearby (only the top edge, normal at 90 degrees).
  const Polygon from = resampleSpacing(slotShapeCorners(29), 1.0);
  const Polygon to = resampleSpacing(Polygon{{0, 0}, {60, 0}, {60, 60}, {0, 60}}, 1.0);
  const FrameMatch m = matchContours(from, to, MatchParams{});
  int unmatched = 0;
  for (int i = 0; i < static_cast<int>(from.size()); ++i) {
    const Vec2 p = from[i];
    const bool on_wall = std::abs(p.x - 29.0) < 1e-9 || std::abs(p.x - 31.0) < 1e-9;
    if (!on_wall || p.y < 10.0 || p.y > 35.0) continue;
    EXPECT_EQ(m.forward[i], -1) << p.x << "," << p.y;
    ++unmatched;
  }
  EXPECT_EQ(unmatched, 52);
  // The outer boundary still matches.
  for (int i = 0; i < static_cast<int>(from.size()); ++i)
    if (from[i].y > 50.0) {
      EXPECT_GE(m.forward[i], 0);
    }
}

TEST(MatchContours, DifferentVertexCountsMatchEveryVertexNearby) {
  const Polygon corners = lShapeCorners();
  const double from_spacing = 1.0, to_spacing = 0.7;
  RigidTransform motion;
  motion.angle = 3.0 * kDeg;
  motion.translation = {1.5, -0.8};
  const Polygon from = resampleSpacing(corners, from_spacing);
  const Polygon to = transformed(resampleSpacing(corners, to_spacing, 0.3), motion);
  ASSERT_NE(from.size(), to.size());
  const FrameMatch m = matchContours(from, to, MatchParams{});
  const RigidTransform inv = m.transform.inverse();
  for (std::size_t i = 0; i < from.size(); ++i) {
    ASSERT_GE(m.forward[i], 0) << i;
    EXPECT_LT(distance(m.transform.apply(from[i]), to[m.forward[i]]), to_spacing) << i;
  }
  for (std::size_t j = 0; j < to.size(); ++j) {
    ASSERT_GE(m.backward[j], 0) << j;
    EXPECT_LT(distance(inv.apply(to[j]), from[m.backward[j]]), from_spacing) << j;
  }
  EXPECT_LT(m.rms_residual, 0.5 * to_spacing);
}

TEST(MatchContours, EmptyContours) {
  const Polygon square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const FrameMatch a = matchContours({}, square, {});
  EXPECT_TRUE(a.forward.empty());
  EXPECT_EQ(a.backward, std::vector<int>(4, -1));
  const FrameMatch b = matchContours(square, {}, {});
  EXPECT_EQ(b.forward, std::vector<int>(4, -1));
  EXPECT_TRUE(b.backward.empty());
}

}  // namespace
}  // namespace tutrace

namespace tutrace {
namespace {

TEST(MatchContours, MatchesFarLongerThanTheMedianAreRejected) {
  // The same square twice, but the second lacks three consecutive vertices: the middle
  // one's nearest counterpart is two spacings (8 px) away while every other match has
  // length 0, so it is a jump, not motion.
  Polygon from;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 10; ++k) {
      const Vec2 corner[4] = {{0, 0}, {40, 0}, {40, 40}, {0, 40}};
      const Vec2 dir[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
      from.push_back(corner[side] + 4.0 * k * dir[side]);
    }
  Polygon to;
  for (std::size_t i = 0; i < from.size(); ++i)
    if (i < 4 || i > 6) to.push_back(from[i]);  // without (16,0), (20,0), (24,0)
  const FrameMatch m = matchContours(from, to, {});
  EXPECT_EQ(m.forward[5], -1);  // (20, 0): nearest left is 8 px away
  EXPECT_EQ(m.forward[0], 0);
  MatchParams lenient;
  lenient.length_floor = 10.0;
  EXPECT_GE(matchContours(from, to, lenient).forward[5], 0);
}

}  // namespace
}  // namespace tutrace
