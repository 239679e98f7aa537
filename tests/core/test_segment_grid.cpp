// The private uniform grid behind crossing checks and boundary distances: exact
// answers against brute force, including points outside the grid and with a floor.
#include "support/segment_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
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

TEST(SegmentGrid, DistanceBoundsHoldAndEndFlooredQueries) {
  const Polygon shape = wobblyCircle(1500);
  const detail::SegmentGrid grid(shape, 4.0);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> x(-300, 1100), y(-300, 900);
  int bounded = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 q{x(rng), y(rng)};
    const double bound = grid.distanceBound(q);
    if (!std::isfinite(bound)) continue;
    ++bounded;
    EXPECT_GE(bound, bruteDistance(shape, q));
    EXPECT_LE(grid.distanceTo(q, bound), bound);
  }
  EXPECT_GT(bounded, 150);  // the points inside the grid
  EXPECT_TRUE(std::isinf(grid.distanceBound({-250, 300})));  // outside the grid
}

// A closed random walk: crosses itself often, so every crossing query has answers.
Polygon tangle(int n, double step, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-step, step);
  Polygon p{{500, 500}};
  for (int i = 1; i < n; ++i) p.push_back(p.back() + Vec2{d(rng), d(rng)});
  return p;
}

TEST(SegmentGrid, CrossingQueriesMatchBruteForce) {
  const Polygon shape = tangle(400, 20.0, 5);
  const int n = static_cast<int>(shape.size());
  const detail::SegmentGrid grid(shape);
  int crossing = 0;
  for (int u = 0; u < n; u += 3)
    for (int s = 2; s <= 6; ++s) {
      bool brute = false;
      for (int e = 0; e < n; ++e)
        if ((e - u + n) % n >= s && segmentsCrossProperly(shape[u], shape[(u + s) % n], shape[e], shape[(e + 1) % n])) brute = true;
      EXPECT_EQ(grid.crossesOutside(shape[u], shape[(u + s) % n], u, s), brute) << u << " " << s;
      crossing += brute;
    }
  EXPECT_GT(crossing, 10);  // the test means something
}

// Spatial pruning asks for whole fans of chords at once: the same answers as one query each.
TEST(SegmentGrid, FanCrossingQueriesMatchSingleQueries) {
  for (const double step : {4.0, 20.0}) {
    const Polygon shape = tangle(500, step, 11);
    const int n = static_cast<int>(shape.size());
    const detail::SegmentGrid grid(shape);
    int crossing = 0;
    for (const int max_step : {2, 5, 9})
      for (int u = 0; u < n; ++u) {
        char fan[16] = {};
        grid.fanCrossesOutside(u, max_step, fan);
        // Again with every other chord set beforehand: those stay set, the rest are tested.
        char some[16] = {};
        for (int s = 2; s <= max_step; s += 2) some[s - 2] = 1;
        grid.fanCrossesOutside(u, max_step, some);
        for (int s = 2; s <= max_step; ++s) {
          const bool single = grid.crossesOutside(shape[u], shape[(u + s) % n], u, s);
          EXPECT_EQ(fan[s - 2] != 0, single) << "u " << u << " s " << s << " max_step " << max_step;
          EXPECT_EQ(some[s - 2] != 0, s % 2 == 0 || single) << "u " << u << " s " << s << " max_step " << max_step;
          crossing += single;
        }
      }
    EXPECT_GT(crossing, 50);  // the test means something
  }
}

TEST(SegmentGrid, CandidatesAreDistinctAndCoverTheBox) {
  const Polygon shape = tangle(300, 15.0, 9);
  const detail::SegmentGrid grid(shape);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> x(300, 700);
  std::vector<int> edges;
  for (int k = 0; k < 200; ++k) {
    const Vec2 a{x(rng), x(rng)}, b{x(rng), x(rng)};
    grid.candidates(a, b, edges);
    std::vector<int> sorted = edges;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    // Every edge whose bounding box meets the box is a candidate.
    for (int e = 0; e < static_cast<int>(shape.size()); ++e) {
      const Vec2 c = shape[e], d = shape[(e + 1) % shape.size()];
      const bool meets = std::max(c.x, d.x) >= std::min(a.x, b.x) && std::min(c.x, d.x) <= std::max(a.x, b.x) &&
                         std::max(c.y, d.y) >= std::min(a.y, b.y) && std::min(c.y, d.y) <= std::max(a.y, b.y);
      if (meets) {
        EXPECT_TRUE(std::binary_search(sorted.begin(), sorted.end(), e));
      }
    }
  }
}

// A 1000 px square outline of 2 px edges with a few vertices swapped: sparse crossings
// on a grid far larger than the edge count.
Polygon twistedSquare() {
  Polygon p;
  for (int k = 0; k < 500; ++k) p.push_back({2.0 * k, 0});
  for (int k = 0; k < 500; ++k) p.push_back({1000, 2.0 * k});
  for (int k = 0; k < 500; ++k) p.push_back({1000 - 2.0 * k, 1000 + 0.3 * (k % 2)});
  for (int k = 0; k < 500; ++k) p.push_back({0, 1000 - 2.0 * k});
  for (int k : {100, 700, 1300, 1900}) std::swap(p[k], p[k + 2]);
  return p;
}

// findProperCrossings against all pairs, on a small grid (dense cells) and on a
// large one (sorted cell entries).
TEST(ProperCrossings, MatchBruteForceOnSmallAndLargeGrids) {
  for (const Polygon& shape : {tangle(150, 30.0, 1), tangle(3000, 2.0, 2), twistedSquare()}) {
    const int n = static_cast<int>(shape.size());
    std::vector<std::pair<int, int>> brute;
    for (int i = 0; i < n; ++i)
      for (int j = i + 2; j < n; ++j)
        if (!(i == 0 && j == n - 1) && segmentsCrossProperly(shape[i], shape[(i + 1) % n], shape[j], shape[(j + 1) % n]))
          brute.push_back({i, j});
    std::vector<std::pair<int, int>> found;
    for (const Crossing& c : findProperCrossings(shape)) found.push_back({c.edge_a, c.edge_b});
    EXPECT_EQ(found, brute);
    EXPECT_FALSE(brute.empty());
    EXPECT_FALSE(isSimple(shape));
  }
  EXPECT_TRUE(isSimple(wobblyCircle(2000)));
}

TEST(SegmentGrid, CrossingQueriesSkipTheGivenEdges) {
  const Polygon square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const detail::SegmentGrid grid(square);
  EXPECT_TRUE(grid.crossesOutside({5, -5}, {5, 5}, 2, 1));   // crosses edge 0
  EXPECT_FALSE(grid.crossesOutside({5, -5}, {5, 5}, 0, 1));  // edge 0 skipped
  EXPECT_FALSE(grid.crossesOutside({2, 2}, {8, 8}, 0, 0));   // inside, touches nothing
}

}  // namespace
// The pipeline indexes the contours' boundaries in place: the same index as from a
// copy, on the very polygons the owner holds.
TEST(FrameBoundaries, IndexingInPlaceMatchesIndexingACopy) {
  auto owned = std::make_shared<std::vector<Polygon>>();
  for (unsigned seed = 1; seed <= 5; ++seed) owned->push_back(tangle(300, 6.0, seed));
  std::vector<const Polygon*> views;
  for (const Polygon& p : *owned) views.push_back(&p);
  const FrameBoundaries copied(*owned);
  const FrameBoundaries in_place(owned, views);
  ASSERT_EQ(in_place.frameCount(), 5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(380, 620);
  for (int f = 0; f < 5; ++f) {
    EXPECT_EQ(&in_place[f], &(*owned)[f]);  // not copied
    for (int k = 0; k < 50; ++k) {
      const Vec2 p{x(rng), x(rng)};
      EXPECT_EQ(in_place.index().grids[f].distanceTo(p), copied.index().grids[f].distanceTo(p));
    }
  }
}

}  // namespace tutrace
