// Stacked points: consecutive vertices closer than half a pixel are slid apart along
// the frame's outline, leaving the outline, the order and the roomy vertices alone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "track/point_spacing.h"

namespace tutrace {
namespace {

constexpr double kGap = 0.5;

double distanceToOutline(Vec2 p, const Polygon& outline) {
  double best = 1e300;
  for (std::size_t i = 0; i < outline.size(); ++i)
    best = std::min(best, std::sqrt(pointSegmentDistanceSquared(p, outline[i], outline[(i + 1) % outline.size()])));
  return best;
}

double smallestGap(const Polygon& p) {
  double smallest = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) smallest = std::min(smallest, distance(p[i], p[(i + 1) % p.size()]));
  return smallest;
}

// Every point of `after` lies on `before`'s outline and vertices that had room on both
// sides did not move.
void expectSlidAlongOutline(const Polygon& before, const Polygon& after) {
  ASSERT_EQ(before.size(), after.size());
  const std::size_t n = before.size();
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_LT(distanceToOutline(after[i], before), 1e-9) << "vertex " << i;
    const bool roomy = distance(before[i], before[(i + 1) % n]) >= 2 * kGap &&
                       distance(before[i], before[(i + n - 1) % n]) >= 2 * kGap;
    const bool neighbours_roomy = distance(before[(i + 1) % n], before[(i + 2) % n]) >= kGap &&
                                  distance(before[(i + n - 1) % n], before[(i + n - 2) % n]) >= kGap;
    if (roomy && neighbours_roomy) {
      EXPECT_EQ(after[i], before[i]) << "vertex " << i;
    }
  }
}

TEST(PointSpacing, SpreadsAStackOnAStraightEdgeAboutWhereItStood) {
  const Polygon before = {{0, 0}, {50, 0}, {50, 0}, {50, 0}, {100, 0}, {100, 100}, {0, 100}};
  Polygon after = before;
  ASSERT_TRUE(detail::spreadStackedPoints(after, kGap));
  EXPECT_GE(smallestGap(after), kGap);
  expectSlidAlongOutline(before, after);
  for (int i = 1; i <= 3; ++i) EXPECT_LE(distance(after[i], {50, 0}), 1.0 + 1e-9);
  EXPECT_LT(after[1].x, after[2].x);  // order along the outline kept
  EXPECT_LT(after[2].x, after[3].x);
  EXPECT_TRUE(isSimple(after));
}

TEST(PointSpacing, SpreadsAStackOnACornerAroundIt) {
  const Polygon before = {{0, 0}, {100, 0}, {100, 0}, {100, 100}, {0, 100}};
  Polygon after = before;
  ASSERT_TRUE(detail::spreadStackedPoints(after, kGap));
  EXPECT_GE(smallestGap(after), kGap);
  expectSlidAlongOutline(before, after);
  EXPECT_TRUE(isSimple(after));
}

TEST(PointSpacing, SpreadsAStackAtTheTipOfANarrowSpike) {
  // The two sides of the spike are nearly opposite: points straddling its tip would
  // nearly meet, so one stays at the tip.
  const Polygon before = {{0, 0}, {100, 0}, {100, 50}, {52, 50}, {50, 5}, {50, 5}, {50, 5}, {48, 50}, {0, 50}};
  Polygon after = before;
  ASSERT_TRUE(detail::spreadStackedPoints(after, kGap));
  EXPECT_GE(smallestGap(after), kGap);
  expectSlidAlongOutline(before, after);
  EXPECT_TRUE(isSimple(after));
}

TEST(PointSpacing, LeavesAFrameWhoseOutlineIsTooShortForItsPoints) {
  // Eight points on 4 px of outline cannot stand 0.6 px apart.
  const Polygon before = {{0, 0}, {0.5, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0.5, 1}, {0, 1}, {0, 1}};
  Polygon after = before;
  EXPECT_FALSE(detail::spreadStackedPoints(after, 0.6));
  EXPECT_EQ(after, before);
}

TEST(PointSpacing, LeavesAFrameWithoutStacksUntouched) {
  const Polygon before = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  Polygon after = before;
  EXPECT_FALSE(detail::spreadStackedPoints(after, kGap));
  EXPECT_EQ(after, before);
}

// Random star polygons (simple by construction) with vertices repeated or nudged a
// fraction of a pixel: the result stays simple and on the outline, and when the
// function reports a change, no gap is left below the minimum.
TEST(PointSpacing, RandomStacksStaySimpleAndOnTheOutline) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(20.0, 60.0), unit(0.0, 1.0);
  int spread = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int corners = 6 + static_cast<int>(unit(rng) * 30);
    Polygon before;
    for (int c = 0; c < corners; ++c) {
      const double angle = 2 * M_PI * c / corners, r = radius(rng);
      const Vec2 p{100 + r * std::cos(angle), 100 + r * std::sin(angle)};
      before.push_back(p);
      if (unit(rng) < 0.3) {
        const int copies = 1 + static_cast<int>(unit(rng) * 3);
        for (int k = 0; k < copies; ++k) before.push_back(unit(rng) < 0.5 ? p : p + Vec2{0.1 * unit(rng), 0.1 * unit(rng)});
      }
    }
    if (!isSimple(before)) continue;
    Polygon after = before;
    const bool changed = detail::spreadStackedPoints(after, kGap);
    EXPECT_TRUE(isSimple(after)) << "trial " << trial;
    for (const Vec2& p : after) EXPECT_LT(distanceToOutline(p, before), 1e-9) << "trial " << trial;
    if (changed) {
      ++spread;
      EXPECT_GE(smallestGap(after), kGap) << "trial " << trial;
    } else {
      EXPECT_EQ(after, before);
    }
  }
  EXPECT_GT(spread, 100);
}

}  // namespace
}  // namespace tutrace
