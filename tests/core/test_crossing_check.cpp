// The incremental crossing check (a curve checked again after some of its segments
// moved) against the full check, on random splines that cross and touch themselves:
// handles halved, redrawn and dropped, anchors moved and made to coincide.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "curve/curve_crossings.h"
#include "tutrace/animated_shape.h"

namespace tutrace {
namespace {

// A wobbly star of `n` anchors with random handles, long enough to cross now and then.
CurveFrame randomStar(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  CurveFrame c;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n, r = 60.0 + 40.0 * unit(rng);
    c.points.push_back({200.0 + r * std::cos(a), 200.0 + r * std::sin(a)});
    const Vec2 h{(unit(rng) - 0.5) * 60.0, (unit(rng) - 0.5) * 60.0};
    c.in.push_back(-1.0 * h);
    c.out.push_back(unit(rng) < 0.2 ? Vec2{} : h);
  }
  return c;
}

TEST(CrossingCheck, AgreesWithTheFullCheckAfterEveryChange) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checks = 0, crossing = 0;
  for (int shot = 0; shot < 40; ++shot) {
    const int n = 4 + static_cast<int>(rng() % 20);
    CurveFrame curve = randomStar(n, rng);
    detail::CrossingCheck last;
    for (int step = 0; step < 40; ++step) {
      const int moves = 1 + static_cast<int>(rng() % 6);
      for (int m = 0; m < moves; ++m) {
        const int i = static_cast<int>(rng() % static_cast<unsigned>(n));
        switch (rng() % 5) {
          case 0: curve.out[i] = 0.5 * curve.out[i], curve.in[(i + 1) % n] = 0.5 * curve.in[(i + 1) % n]; break;
          case 1: curve.out[i] = {(unit(rng) - 0.5) * 80.0, (unit(rng) - 0.5) * 80.0}; break;
          case 2: curve.out[i] = {}, curve.in[(i + 1) % n] = {}; break;
          case 3: curve.points[i] = curve.points[i] + Vec2{(unit(rng) - 0.5) * 30.0, (unit(rng) - 0.5) * 30.0}; break;
          default: curve.points[i] = curve.points[(i + 1) % n]; break;  // two anchors coincide
        }
      }
      const Polygon controls = controlPolygon(curve);
      const std::vector<int> full = detail::crossingSegments(controls);
      ASSERT_EQ(detail::crossingSegments(controls, last), full) << "shot " << shot << " step " << step;
      ++checks;
      crossing += !full.empty();
    }
  }
  EXPECT_EQ(checks, 1600);
  EXPECT_GT(crossing, 100);  // the splines do cross
  EXPECT_LT(crossing, 1600);
}

}  // namespace
}  // namespace tutrace
