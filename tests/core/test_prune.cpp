#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "prune/prune_spatial_circuit.h"
#include "tutrace/prune_spatial.h"
#include "tutrace/prune_temporal.h"

namespace tutrace {
namespace {

AnimatedPolygon staticPolygon(const Polygon& shape, int frames) {
  AnimatedPolygon p;
  p.vertex_count = static_cast<int>(shape.size());
  p.frame_count = frames;
  for (int f = 0; f < frames; ++f) p.points.insert(p.points.end(), shape.begin(), shape.end());
  return p;
}

// A 40 x 20 rectangle sampled every 1 px along its sides.
Polygon sampledRectangle() {
  Polygon r;
  for (int x = 0; x < 40; ++x) r.push_back({double(x), 0});
  for (int y = 0; y < 20; ++y) r.push_back({40, double(y)});
  for (int x = 40; x > 0; --x) r.push_back({double(x), 20});
  for (int y = 20; y > 0; --y) r.push_back({0, double(y)});
  return r;
}

TEST(PruneSpatial, StraightRunsCollapseToCeilLengthOverLmax) {
  // Sides of 40, 20, 40, 20 edges: with l_max = 5 each side needs exactly 8, 4, 8, 4
  // shortcuts (zero error, so only the w_base count matters), and the corners stay.
  const AnimatedPolygon rect = staticPolygon(sampledRectangle(), 3);
  const SpatialPruneResult r = pruneSpatial(rect, {5, 0.5, {}});
  EXPECT_EQ(r.kept.size(), 24u);
  EXPECT_DOUBLE_EQ(r.total_weight, 24 * 0.5);
  Polygon kept = r.polygon.frame(0);
  for (Vec2 corner : {Vec2{0, 0}, Vec2{40, 0}, Vec2{40, 20}, Vec2{0, 20}})
    EXPECT_NE(std::find(kept.begin(), kept.end(), corner), kept.end()) << corner.x << "," << corner.y;
  const SpatialPruneResult r7 = pruneSpatial(rect, {7, 0.5, {}});
  EXPECT_EQ(r7.kept.size(), 6u + 3u + 6u + 3u);  // ceil(40/7)=6, ceil(20/7)=3
}

TEST(PruneSpatial, ACornerThatMovesOnOneFrameIsKept) {
  // A straight run on every frame but one, where its middle vertex bulges out by 5 px.
  Polygon line{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 4}, {0, 4}};
  AnimatedPolygon p = staticPolygon(line, 4);
  p.at(2, 3) = {2, -5};
  const SpatialPruneResult r = pruneSpatial(p, {5, 0.5, {}});
  EXPECT_NE(std::find(r.kept.begin(), r.kept.end(), 2), r.kept.end());
  for (int f = 0; f < 4; ++f) EXPECT_TRUE(isSimple(r.polygon.frame(f)));
}

TEST(PruneSpatial, ShortcutAcrossAThinSlotIsRefused) {
  // A U whose slot is 1 px wide: shortcutting the slot's bottom would cross the walls.
  Polygon u{{0, 0}, {4, 0}, {4, 10}, {5, 10}, {5, 0}, {9, 0}, {9, 12}, {0, 12}};
  const SpatialPruneResult r = pruneSpatial(staticPolygon(u, 2), {5, 0.0, {}});
  EXPECT_TRUE(isSimple(r.polygon.frame(0)));
  EXPECT_GE(r.kept.size(), 6u);
}

AnimatedPolygon movingSquare(int frames, double speed) {
  AnimatedPolygon p;
  p.vertex_count = 4;
  p.frame_count = frames;
  for (int f = 0; f < frames; ++f)
    for (Vec2 c : {Vec2{0, 0}, Vec2{10, 0}, Vec2{10, 10}, Vec2{0, 10}}) p.points.push_back(c + Vec2{speed * f, 0});
  return p;
}

std::vector<Polygon> boundariesOf(const AnimatedPolygon& p) {
  std::vector<Polygon> b;
  for (int f = 0; f < p.frame_count; ++f) b.push_back(p.frame(f));
  return b;
}

TEST(PruneTemporal, LinearMotionKeepsOnlyTheEnds) {
  const AnimatedPolygon p = movingSquare(30, 2.0);
  for (TemporalError mode : {TemporalError::Boundary, TemporalError::Position, TemporalError::PaperR2N}) {
    const TemporalPruneResult r = pruneTemporal(p, boundariesOf(p), {3.0, mode, {}, {}, {}});
    EXPECT_EQ(r.keyframes, (std::vector<int>{0, 29}));
    EXPECT_LT(r.max_deviation, 1e-9);
  }
}

TEST(PruneTemporal, AStopKeepsTheTurningFrame) {
  // Moves right for 10 frames, then back: frame 10 must be a key.
  AnimatedPolygon p = movingSquare(21, 0.0);
  for (int f = 0; f < 21; ++f)
    for (int v = 0; v < 4; ++v) p.at(v, f) = p.at(v, f) + Vec2{3.0 * (f <= 10 ? f : 20 - f), 0};
  const TemporalPruneResult r = pruneTemporal(p, boundariesOf(p), {3.0, TemporalError::Position, {}, {}, {}});
  EXPECT_EQ(r.keyframes, (std::vector<int>{0, 10, 20}));
}

TEST(PruneTemporal, SlidingAlongTheBoundaryIsFreeWithTheBoundaryError) {
  // A static square: the corners stay, one vertex per side slides along it (accelerating,
  // so not linear in time). The position error is large, the boundary error zero, so
  // only the ends are kept.
  AnimatedPolygon p;
  p.vertex_count = 8;
  p.frame_count = 11;
  for (int f = 0; f < 11; ++f) {
    const double s = 2.0 + 0.1 * f * f;
    for (Vec2 c : {Vec2{0, 0}, Vec2{s, 0}, Vec2{20, 0}, Vec2{20, s}, Vec2{20, 20}, Vec2{20 - s, 20}, Vec2{0, 20},
                   Vec2{0, 20 - s}})
      p.points.push_back(c);
  }
  const std::vector<Polygon> square(11, Polygon{{0, 0}, {20, 0}, {20, 20}, {0, 20}});
  EXPECT_EQ(pruneTemporal(p, square, {1.0, TemporalError::Boundary, {}, {}, {}}).keyframes, (std::vector<int>{0, 10}));
  EXPECT_GT(pruneTemporal(p, square, {1.0, TemporalError::Position, {}, {}, {}}).keyframes.size(), 2u);
}

TEST(PruneTemporal, AnEdgeCuttingAcrossAConcavityIsCaught) {
  // A U whose slot-bottom vertices slide up the walls on the middle frame: every
  // interpolated vertex stays on the walls, but the bottom edge cuts across the slot.
  AnimatedPolygon p;
  p.vertex_count = 8;
  p.frame_count = 3;
  std::vector<Polygon> boundaries;
  for (int f = 0; f < 3; ++f) {
    const double depth = f == 1 ? 30.0 : 2.0;  // the slot is deep only on the middle frame...
    const double y = f == 1 ? 30.0 : 2.0;      // ...and its vertices follow the slot's bottom
    const Polygon shape{{0, 0}, {10, 0}, {10, y}, {22, y}, {22, 0}, {32, 0}, {32, 40}, {0, 40}};
    p.points.insert(p.points.end(), shape.begin(), shape.end());
    boundaries.push_back({{0, 0}, {10, 0}, {10, depth}, {22, depth}, {22, 0}, {32, 0}, {32, 40}, {0, 40}});
  }
  // Interpolating frames 0 and 2 puts the 12 px wide slot's bottom at y = 2 on frame 1:
  // vertices on the walls, the bottom edge's midpoint 6 px from the boundary.
  EXPECT_EQ(pruneTemporal(p, boundaries, {3.0, TemporalError::Boundary, {}, {}, {}}).keyframes, (std::vector<int>{0, 1, 2}));
}

TEST(PruneTemporal, IndexedBoundariesGiveTheSameResult) {
  // A square sliding and bulging: several keys under the boundary error.
  AnimatedPolygon p;
  p.vertex_count = 8;
  p.frame_count = 25;
  std::vector<Polygon> boundaries;
  for (int f = 0; f < 25; ++f) {
    const double b = 6.0 * std::sin(0.4 * f), x = 1.5 * f;
    const Polygon shape{{x, 0}, {x + 10, -b}, {x + 20, 0}, {x + 20 + b, 10}, {x + 20, 20}, {x + 10, 20 + b}, {x, 20}, {x - b, 10}};
    p.points.insert(p.points.end(), shape.begin(), shape.end());
    Polygon dense;  // the same outline, densely sampled
    for (int v = 0; v < 8; ++v)
      for (int k = 0; k < 10; ++k) dense.push_back(lerp(shape[v], shape[(v + 1) % 8], k / 10.0));
    boundaries.push_back(dense);
  }
  const TemporalPruneParams params{0.5, TemporalError::Boundary, {}, {}, {}};
  const TemporalPruneResult bare = pruneTemporal(p, boundaries, params);
  const FrameBoundaries indexed(boundaries);
  const TemporalPruneResult shared = pruneTemporal(p, &indexed, params);
  EXPECT_GT(bare.keyframes.size(), 3u);
  EXPECT_EQ(shared.keyframes, bare.keyframes);
  EXPECT_EQ(shared.max_deviation, bare.max_deviation);
  EXPECT_LE(bare.max_deviation, 0.5);
  EXPECT_THROW(pruneTemporal(p, nullptr, params), std::logic_error);
}

TEST(PruneTemporal, InBetweenCrossingForcesAKey) {
  // Two keys that are each simple but whose halfway interpolation crosses itself (found
  // by a random search); the true middle frame equals the first key, also simple.
  AnimatedPolygon p;
  p.vertex_count = 5;
  p.frame_count = 3;
  const std::vector<Vec2> frames[3] = {{{3, 2}, {4, 6}, {8, 2}, {0, 10}, {3, 4}},
                                       {{3, 2}, {4, 6}, {8, 2}, {0, 10}, {3, 4}},
                                       {{1, 10}, {7, 6}, {8, 4}, {8, 7}, {8.5, 7.5}}};
  ASSERT_FALSE(isSimple(Polygon{{2, 6}, {5.5, 6}, {8, 3}, {4, 8.5}, {5.75, 5.75}}));
  for (const auto& f : frames) p.points.insert(p.points.end(), f.begin(), f.end());
  const TemporalPruneResult r = pruneTemporal(p, {}, {1000.0, TemporalError::Position, {}, {}, {}});
  EXPECT_EQ(r.keyframes, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(r.added_for_crossing, (std::vector<int>{1}));
}

}  // namespace
}  // namespace tutrace

namespace tutrace {
namespace {

TEST(PruneSpatial, ForcedVerticesAreKept) {
  Polygon r;
  for (int x = 0; x < 20; ++x) r.push_back({double(x), 0});
  r.push_back({20, 10});
  r.push_back({0, 10});
  AnimatedPolygon p;
  p.vertex_count = static_cast<int>(r.size());
  p.frame_count = 2;
  p.points.insert(p.points.end(), r.begin(), r.end());
  p.points.insert(p.points.end(), r.begin(), r.end());
  SpatialPruneParams params{5, 0.5, {}};
  const SpatialPruneResult free = pruneSpatial(p, params);
  EXPECT_EQ(std::count(free.kept.begin(), free.kept.end(), 7), 0);
  params.forced = {7, 13};
  const SpatialPruneResult pinned = pruneSpatial(p, params);
  EXPECT_EQ(std::count(pinned.kept.begin(), pinned.kept.end(), 7), 1);
  EXPECT_EQ(std::count(pinned.kept.begin(), pinned.kept.end(), 13), 1);
}

TEST(PruneTemporal, ForcedKeyframesStay) {
  AnimatedPolygon p;
  p.vertex_count = 3;
  p.frame_count = 20;
  for (int f = 0; f < 20; ++f)
    for (Vec2 c : {Vec2{0, 0}, Vec2{10, 0}, Vec2{5, 8}}) p.points.push_back(c + Vec2{1.0 * f, 0});
  TemporalPruneParams params;
  params.error = TemporalError::Position;
  EXPECT_EQ(pruneTemporal(p, {}, params).keyframes, (std::vector<int>{0, 19}));
  params.forced_keyframes = {7, 12};
  EXPECT_EQ(pruneTemporal(p, {}, params).keyframes, (std::vector<int>{0, 7, 12, 19}));
}

// A local re-keying: the held keys stay outside the open span, a forced frame inside it
// is keyed with whatever its two sides need, and nothing outside moves.
TEST(PruneTemporal, HeldKeysStayOutsideOpenSpans) {
  AnimatedPolygon p;
  p.vertex_count = 3;
  p.frame_count = 60;
  for (int f = 0; f < p.frame_count; ++f) {
    const Vec2 shift{20.0 * std::sin(0.35 * f), 6.0 * std::cos(0.2 * f)};
    for (Vec2 c : {Vec2{0, 0}, Vec2{10, 0}, Vec2{5, 8}}) p.points.push_back(c + shift);
  }
  TemporalPruneParams params;
  params.error = TemporalError::Position;
  params.theta_kf = 1.0;
  const std::vector<int> all = pruneTemporal(p, {}, params).keyframes;
  ASSERT_GE(all.size(), 8u);
  // An edit on the frame after a key in the middle: the span is from that key to the next.
  std::size_t k = 2;
  while (k + 2 < all.size() && all[k + 1] - all[k] < 3) ++k;
  const int a = all[k], b = all[k + 1];
  ASSERT_GE(b - a, 3);
  params.held_keyframes = all;
  params.open_spans = {{a, b}};
  params.forced_keyframes = {a + 1};
  const std::vector<int> local = pruneTemporal(p, {}, params).keyframes;
  const auto outside = [&](std::vector<int> keys) {
    std::erase_if(keys, [&](int k) { return k > a && k < b; });
    return keys;
  };
  EXPECT_EQ(outside(local), outside(all));
  EXPECT_NE(std::find(local.begin(), local.end(), a + 1), local.end());
  // Nothing open and nothing forced: the held keys as they were.
  params.open_spans.clear();
  params.forced_keyframes.clear();
  EXPECT_EQ(pruneTemporal(p, {}, params).keyframes, all);
  // A forced key in a held span without an open one is a key all the same.
  params.forced_keyframes = {a + 1};
  std::vector<int> with_forced = all;
  with_forced.insert(std::upper_bound(with_forced.begin(), with_forced.end(), a + 1), a + 1);
  EXPECT_EQ(pruneTemporal(p, {}, params).keyframes, with_forced);
}

// Temporal pruning with the boundary error, written the plain way: every deviation
// from exact distances (every boundary edge), RDP span by span, then crossing keys. The
// stage measures a frame exactly only where bounds leave a decision open; on shapes
// without near-ties it must give the same keys, and the same largest deviation up to
// rounding.
double boundaryDistance(Vec2 p, const Polygon& boundary) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < boundary.size(); ++i)
    best = std::min(best, pointSegmentDistanceSquared(p, boundary[i], boundary[(i + 1) % boundary.size()]));
  return std::sqrt(best);
}

TemporalPruneResult plainPruneTemporal(const AnimatedPolygon& polygon, const std::vector<Polygon>& boundaries,
                                       double theta_kf) {
  const int frames = polygon.frame_count, n = polygon.vertex_count;
  auto sample = [&](const Polygon& shape, int k) {
    const Vec2 v = shape[k / 2], w = shape[(k / 2 + 1) % n];
    return k % 2 == 0 ? v : lerp(v, w, 0.5);
  };
  auto deviation = [&](int a, int b, int f) {
    const double t = static_cast<double>(f - a) / (b - a);
    Polygon shape(n);
    for (int v = 0; v < n; ++v) shape[v] = lerp(polygon.at(v, a), polygon.at(v, b), t);
    const Polygon own = polygon.frame(f);
    double worst = 0.0;
    for (int k = 0; k < 2 * n; ++k)
      worst = std::max(worst, boundaryDistance(sample(shape, k), boundaries[f]) - boundaryDistance(sample(own, k), boundaries[f]));
    return worst;
  };
  std::vector<char> is_key(frames, 0);
  is_key[0] = is_key[frames - 1] = 1;
  std::vector<std::pair<int, int>> todo{{0, frames - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if (b - a < 2) continue;
    int worst_frame = a + 1;
    double worst = deviation(a, b, a + 1);
    for (int f = a + 2; f < b; ++f)
      if (const double d = deviation(a, b, f); d > worst) { worst = d; worst_frame = f; }
    if (worst <= theta_kf) continue;
    is_key[worst_frame] = 1;
    todo.push_back({a, worst_frame});
    todo.push_back({worst_frame, b});
  }
  TemporalPruneResult result;
  auto spanOf = [&](int f, int& a, int& b) {
    a = f; b = f;
    while (!is_key[a]) --a;
    while (!is_key[b]) ++b;
  };
  for (;;) {
    int worst_frame = 0;
    std::size_t worst = 0;
    for (int f = 0; f < frames; ++f) {
      if (is_key[f]) continue;
      int a, b;
      spanOf(f, a, b);
      const double t = static_cast<double>(f - a) / (b - a);
      Polygon shape(n);
      for (int v = 0; v < n; ++v) shape[v] = lerp(polygon.at(v, a), polygon.at(v, b), t);
      if (const std::size_t c = findProperCrossings(shape).size(); c > worst) { worst = c; worst_frame = f; }
    }
    if (worst == 0) break;
    is_key[worst_frame] = 1;
    result.added_for_crossing.push_back(worst_frame);
  }
  for (int f = 0; f < frames; ++f) {
    if (is_key[f]) { result.keyframes.push_back(f); continue; }
    int a, b;
    spanOf(f, a, b);
    result.max_deviation = std::max(result.max_deviation, deviation(a, b, f));
  }
  return result;
}

TEST(PruneTemporal, BoundaryErrorMatchesThePlainComputation) {
  std::mt19937 rng(5);
  int split_cases = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int frames = 6 + trial % 14, n = 10 + trial % 17;
    std::uniform_real_distribution<double> wobble(-1.0, 1.0);
    // A blob that breathes, drifts and turns; its boundary a dense polygon of the same
    // blob, the animated vertices a little off it.
    AnimatedPolygon polygon;
    polygon.vertex_count = n;
    polygon.frame_count = frames;
    std::vector<Polygon> boundaries(frames);
    const double speed = 0.05 + 0.02 * (trial % 5), breathe = 6.0 * (trial % 4);
    for (int f = 0; f < frames; ++f) {
      auto radius = [&](double angle) {
        return 60.0 + breathe * std::sin(0.7 * f) + 12.0 * std::sin(3.0 * angle + speed * f * f);
      };
      const Vec2 centre{200.0 + 3.0 * f, 150.0 + 1.5 * f};
      for (int k = 0; k < 200; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / 200;
        boundaries[f].push_back(centre + radius(angle) * Vec2{std::cos(angle), std::sin(angle)});
      }
      for (int v = 0; v < n; ++v) {
        const double angle = 2.0 * std::numbers::pi * (v + 0.3 * wobble(rng)) / n;
        polygon.points.push_back(centre + (radius(angle) + 0.5 * wobble(rng)) * Vec2{std::cos(angle), std::sin(angle)});
      }
    }
    // Thresholds every 0.3 px: many spans' largest deviation falls just below or above one.
    for (double theta_kf = 0.3; theta_kf < 6.0; theta_kf += 0.3) {
      const TemporalPruneResult plain = plainPruneTemporal(polygon, boundaries, theta_kf);
      TemporalPruneParams params;
      params.theta_kf = theta_kf;
      const TemporalPruneResult stage = pruneTemporal(polygon, boundaries, params);
      EXPECT_EQ(stage.keyframes, plain.keyframes) << "trial " << trial << " theta " << theta_kf;
      EXPECT_EQ(stage.added_for_crossing, plain.added_for_crossing) << "trial " << trial << " theta " << theta_kf;
      EXPECT_NEAR(stage.max_deviation, plain.max_deviation, 1e-9) << "trial " << trial << " theta " << theta_kf;
      split_cases += plain.keyframes.size() > 2 && plain.keyframes.size() < static_cast<std::size_t>(frames);
    }
  }
  EXPECT_GE(split_cases, 40);  // the test means something: keys kept and dropped
}

}  // namespace
}  // namespace tutrace

namespace tutrace {
namespace {

// Spatial pruning written the plain way: every shortcut's exact weight, its crossings
// tested against every edge of every frame, the stage's own minimum circuit and re-solving.
// The stage leaves out shortcuts that cannot win and tests each shortcut only until a
// frame refuses it; it must still give the same circuit and the same total.
// r_crossing counts the shortcuts refused for crossing an edge of the input.
SpatialPruneResult plainPruneSpatial(const AnimatedPolygon& polygon, const SpatialPruneParams& params, int* r_crossing) {
  const int n = polygon.vertex_count, frames = polygon.frame_count;
  const int max_step = std::max(1, std::min(params.l_max, (n + 1) / 2 - 1));
  const double forbidden = std::numeric_limits<double>::infinity();
  std::vector<double> weight(static_cast<std::size_t>(n) * max_step);
  for (int u = 0; u < n; ++u)
    for (int s = 1; s <= max_step; ++s) {
      bool skips_forced = false, crosses = false;
      for (int v : params.forced) skips_forced = skips_forced || (((v - u) % n + n) % n > 0 && ((v - u) % n + n) % n < s);
      for (int f = 0; f < frames && s > 1; ++f)
        for (int e = 0; e < n; ++e)
          crosses = crosses || ((e - u + n) % n >= s && segmentsCrossProperly(polygon.at(u, f), polygon.at((u + s) % n, f),
                                                                            polygon.at(e, f), polygon.at((e + 1) % n, f)));
      *r_crossing += crosses;
      weight[static_cast<std::size_t>(u) * max_step + (s - 1)] =
          skips_forced || crosses ? forbidden : shortcutWeight(polygon, u, s, params.w_base);
    }
  SpatialPruneResult result;
  for (;;) {
    double best_total = forbidden;
    const std::vector<int> best = detail::optimalCircuit(weight, n, max_step, &best_total);
    result.kept = best;
    result.total_weight = best_total;
    const int m = static_cast<int>(best.size());
    std::vector<int> offenders;
    for (int f = 0; f < frames; ++f) {
      Polygon shape(m);
      for (int k = 0; k < m; ++k) shape[k] = polygon.at(best[k], f);
      for (const Crossing& c : findProperCrossings(shape))
        for (int e : {c.edge_a, c.edge_b})
          if (((best[(e + 1) % m] - best[e]) % n + n) % n > 1) offenders.push_back(e);
    }
    std::sort(offenders.begin(), offenders.end());
    offenders.erase(std::unique(offenders.begin(), offenders.end()), offenders.end());
    if (offenders.empty()) return result;
    for (int e : offenders) {
      const int steps = ((best[(e + 1) % m] - best[e]) % n + n) % n;
      weight[static_cast<std::size_t>(best[e]) * max_step + (steps - 1)] = forbidden;
      ++result.forbidden_for_crossing;
    }
  }
}

TEST(PruneSpatial, MatchesThePlainComputation) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int crossing = 0, shortcuts = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // A star-shaped blob with spikes and notches that refuse shortcuts, breathing a
    // little from frame to frame; folded on some trials by jittered angles.
    const int n = 30 + trial * 3, frames = 2 + trial % 4;
    std::vector<double> radius(n);
    for (double& r : radius) r = unit(rng) < 0.15 ? 20.0 + 30.0 * unit(rng) : 40.0 + 2.0 * unit(rng);
    AnimatedPolygon p;
    p.vertex_count = n;
    p.frame_count = frames;
    for (int f = 0; f < frames; ++f)
      for (int v = 0; v < n; ++v) {
        const double jitter = trial % 2 == 0 ? 3.0 * (unit(rng) - 0.5) : 0.0;
        const double angle = 2.0 * std::numbers::pi * (v + jitter) / n, r = radius[v] + 1.5 * unit(rng);
        p.points.push_back({100.0 + r * std::cos(angle), 100.0 + r * std::sin(angle)});
      }
    // w_base also negative (no shortcut is cut up front) and tiny (its square would underflow).
    SpatialPruneParams params{3 + trial % 5, std::vector<double>{0.0, 0.2, 0.5, 2.0, -0.3, 1e-160}[trial % 6], {}};
    if (trial % 5 == 0) params.forced = {trial % n, (trial * 7) % n};
    const SpatialPruneResult fast = pruneSpatial(p, params), plain = plainPruneSpatial(p, params, &crossing);
    EXPECT_EQ(fast.kept, plain.kept) << "trial " << trial;
    EXPECT_EQ(fast.total_weight, plain.total_weight) << "trial " << trial;
    EXPECT_EQ(fast.forbidden_for_crossing, plain.forbidden_for_crossing) << "trial " << trial;
    shortcuts += n - static_cast<int>(plain.kept.size());
  }
  EXPECT_GT(crossing, 100);  // the test means something: shortcuts refused and taken
  EXPECT_GT(shortcuts, 500);
}

}  // namespace
}  // namespace tutrace
