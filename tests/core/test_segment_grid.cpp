// The private uniform grid behind crossing checks and boundary distances: exact
// answers against brute force, including points outside the grid and with a floor.
#include "segment_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace tutrace {
namespace {

Polygon wobblyCircle(int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, r = 200 + 30 * std::sin(5 * a);
    p.push_back({400 + r * std::cos(a), 300 + r * std::sin(a)});
  }
  return p;
}

double bruteDistance(const Polygon& p, Vec2 q) {
  double best = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) best = std::min(best, pointSegmentDistance(q, p[i], p[(i + 1) % p.size()]));
  return best;
}

TEST(SegmentGrid, DistancesMatchBruteForce) {
  const Polygon shape = wobblyCircle(1500);
  const detail::SegmentGrid grid(shape, 4.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-300, 1100), y(-300, 900);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 q{x(rng), y(rng)};
    const double exact = bruteDistance(shape, q);
    EXPECT_NEAR(grid.distanceTo(q), exact, 1e-9);
    // With a floor: exact above it, never above the floor below it.
    const double floored = grid.distanceTo(q, 25.0);
    if (exact > 25.0) EXPECT_NEAR(floored, exact, 1e-9);
    else EXPECT_LE(floored, 25.0 + 1e-9);
  }
}

TEST(SegmentGrid, CrossingQueriesSkipTheGivenEdges) {
  const Polygon square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const detail::SegmentGrid grid(square);
  EXPECT_TRUE(grid.crossesOutside({5, -5}, {5, 5}, 2, 1));   // crosses edge 0
  EXPECT_FALSE(grid.crossesOutside({5, -5}, {5, 5}, 0, 1));  // edge 0 skipped
  EXPECT_FALSE(grid.crossesOutside({2, 2}, {8, 8}, 0, 0));   // inside, touches nothing
}

}  // namespace
}  // namespace tutrace
