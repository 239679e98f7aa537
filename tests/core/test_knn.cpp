// KnnIndex2 (private grid index): exact k nearest, ties broken by index.
#include "match/knn.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace tutrace {
namespace {

std::vector<Neighbor> bruteForce(const std::vector<Vec2>& points, Vec2 q, int k) {
  std::vector<Neighbor> all;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) all.push_back({i, squaredNorm(points[i] - q)});
  std::sort(all.begin(), all.end(), [](const Neighbor& a, const Neighbor& b) {
    return a.squared_distance < b.squared_distance ||
           (a.squared_distance == b.squared_distance && a.index < b.index);
  });
  all.resize(std::min<std::size_t>(all.size(), k));
  return all;
}

TEST(KnnIndex2, MatchesBruteForceOnRandomPoints) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<Vec2> points(500);
  for (Vec2& p : points) p = {u(rng), u(rng)};
  const KnnIndex2 tree(points);
  std::vector<Neighbor> got;
  for (int q = 0; q < 200; ++q) {
    const Vec2 query{u(rng), u(rng)};
    tree.kNearest(query, 8, got);
    const auto want = bruteForce(points, query, 8);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].index, want[i].index);
      EXPECT_DOUBLE_EQ(got[i].squared_distance, want[i].squared_distance);
    }
    EXPECT_EQ(tree.nearest(query).index, want[0].index);
    // A hint (good or bad) only speeds the search up; the answer is the same.
    for (int hint : {want[0].index, want[7].index, q % 500}) EXPECT_EQ(tree.nearest(query, hint).index, want[0].index);
  }
}

TEST(KnnIndex2, TiesGoToTheLowerIndex) {
  // An integer grid with duplicates: many exactly equal distances.
  std::vector<Vec2> points;
  for (int rep = 0; rep < 3; ++rep)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 20; ++x) points.push_back({double(x), double(y)});
  const KnnIndex2 tree(points);
  std::vector<Neighbor> got;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      const Vec2 query{x + 0.5, y + 0.5};
      tree.kNearest(query, 5, got);
      const auto want = bruteForce(points, query, 5);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].index, want[i].index);
      EXPECT_EQ(tree.nearest({double(x), double(y)}).index, y * 20 + x);
      EXPECT_EQ(tree.nearest({double(x), double(y)}, 800 + y * 20 + x).index, y * 20 + x);  // tied hint loses
    }
}

TEST(KnnIndex2, HintsAndFarQueriesGiveTheExactAnswer) {
  // A sampled contour (the index's use), queries on and far off it, every kind of hint.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> points;
  for (int i = 0; i < 300; ++i) {
    const double t = 2.0 * M_PI * i / 300;
    const double r = 80.0 + 20.0 * std::sin(5 * t) + 0.3 * u(rng);
    points.push_back({400 + r * std::cos(t), 240 + r * std::sin(t)});
  }
  points[17] = points[16];  // a duplicate: ties and a zero clearance
  const KnnIndex2 index(points);
  std::vector<Neighbor> got;
  for (int q = 0; q < 400; ++q) {
    const double spread = q % 4 == 0 ? 2000.0 : q % 4 == 1 ? 100.0 : 3.0;
    const Vec2 base = points[q % 300];
    const Vec2 query{base.x + spread * u(rng), base.y + spread * u(rng)};
    const auto want = bruteForce(points, query, 8);
    for (int hint : {-1, want[0].index, (want[0].index + 1) % 300, q % 300}) {
      index.kNearest(query, 8, got, hint);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].index, want[i].index);
        EXPECT_EQ(got[i].squared_distance, want[i].squared_distance);
      }
      if (hint < 0) continue;
      const Neighbor nearest = index.nearest(query, hint);
      EXPECT_EQ(nearest.index, want[0].index);
      EXPECT_EQ(nearest.squared_distance, want[0].squared_distance);
    }
  }
  // A query exactly on the duplicate goes to the lower index, even hinted at the higher.
  EXPECT_EQ(index.nearest(points[17], 17).index, 16);
}

TEST(KnnIndex2, MemoizedQueriesOfMovingPointsGiveTheExactAnswer) {
  // ICP's use: contour points queried again and again as they drift, small steps and
  // jumps, each with its previous answer and memo; a duplicate makes exact ties.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> points;
  for (int i = 0; i < 200; ++i) {
    const double t = 2.0 * M_PI * i / 200;
    points.push_back({300 + 60 * std::cos(t) + 0.2 * u(rng), 200 + 40 * std::sin(t) + 0.2 * u(rng)});
  }
  points[50] = points[49];
  const KnnIndex2 index(points, /*many_hinted_queries=*/true);
  for (int walker = 0; walker < 200; ++walker) {
    Vec2 query = points[walker];
    NearestMemo memo;
    int answer = walker;
    for (int step = 0; step < 30; ++step) {
      const double size = step % 7 == 6 ? 3.0 : 0.05 * std::pow(0.7, step);
      query = {query.x + size * u(rng), query.y + size * u(rng)};
      if (step == 20) query = points[49];  // exactly on the duplicate: the lower index wins
      const Neighbor got = index.nearest(query, answer, memo);
      const auto want = bruteForce(points, query, 1);
      ASSERT_EQ(got.index, want[0].index);
      ASSERT_EQ(got.squared_distance, want[0].squared_distance);
      answer = got.index;
    }
  }
  const KnnIndex2 one(std::vector<Vec2>{{1, 2}}, true);
  NearestMemo memo;
  for (double x : {0.0, 5.0, -3.0}) EXPECT_EQ(one.nearest({x, 0}, 0, memo).index, 0);
}

TEST(KnnIndex2, SmallAndEmpty) {
  const KnnIndex2 empty(std::vector<Vec2>{});
  std::vector<Neighbor> got{{3, 1.0}};
  empty.kNearest({0, 0}, 4, got);
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(empty.nearest({0, 0}).index, -1);
  const KnnIndex2 two(std::vector<Vec2>{{0, 0}, {3, 4}});
  two.kNearest({0, 0}, 8, got);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1].index, 1);
  EXPECT_DOUBLE_EQ(got[1].squared_distance, 25.0);
}

}  // namespace
}  // namespace tutrace
