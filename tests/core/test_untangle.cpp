#include "tutrace/untangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "tutrace/error.h"
#include "untangle/untangle_repair.h"

namespace tutrace {
namespace {

// Sum over consecutive animated vertices of the forward key-index offset on frame f:
// exactly one turn (n_f) when the cycle respects the key cycle's circular order.
int turnsTimesSize(const AnimatedCycle& cycle, const TutraceComplex& complex, int f) {
  const int n = complex.cycleSize(f), m = cycle.vertexCount();
  int sum = 0;
  for (int v = 0; v < m; ++v) sum += ((cycle.at((v + 1) % m, f) - cycle.at(v, f)) % n + n) % n;
  return sum;
}

FrameMatch identityMatch(int n) {
  FrameMatch m;
  for (int i = 0; i < n; ++i) { m.forward.push_back(i); m.backward.push_back(i); }
  return m;
}

// The paper's Fig. 5: a and b (frame 0) both match c (frame 1), which matches d and e
// (frame 2). Choosing a->c->e with b->c->d would twist.
TEST(Untangle, Figure5CrossingCaseHasNoTwist) {
  // Frame 0: square corners plus a, b on the top edge; frame 1: c replaces them;
  // frame 2: d, e again.
  Polygon f0{{0, 0}, {3, 0} /*a*/, {6, 0} /*b*/, {10, 0}, {10, 10}, {0, 10}};
  Polygon f1{{0, 0}, {4.5, 0} /*c*/, {10, 0}, {10, 10}, {0, 10}};
  Polygon f2{{0, 0}, {3, 0} /*d*/, {6, 0} /*e*/, {10, 0}, {10, 10}, {0, 10}};
  FrameMatch m01, m12;
  m01.forward = {0, 1, 1, 2, 3, 4};
  m01.backward = {0, 1, 3, 4, 5};
  m12.forward = {0, 1, 3, 4, 5};
  m12.backward = {0, 1, 1, 2, 3, 4};
  const TutraceComplex complex = buildComplex({f0, f1, f2}, {m01, m12});
  EXPECT_EQ(countPaths(complex, 1000), 8);  // 4 through c, plus 4 corners
  const UntangleResult r = untanglePaper(complex, {});
  EXPECT_EQ(r.path_count, 8);
  for (int f = 0; f < 3; ++f) EXPECT_EQ(turnsTimesSize(r.cycle, complex, f), complex.cycleSize(f)) << "frame " << f;
  // The paper's preferred pair a->c->d and b->c->e is kept, and the twisting pair
  // a->c->e with b->c->d never appears together.
  auto has = [&](int k0, int k1, int k2) {
    for (int v = 0; v < r.cycle.vertexCount(); ++v)
      if (r.cycle.at(v, 0) == k0 && r.cycle.at(v, 1) == k1 && r.cycle.at(v, 2) == k2) return true;
    return false;
  };
  EXPECT_TRUE(has(1, 1, 1) && has(2, 1, 2));
  EXPECT_FALSE(has(1, 1, 2) && has(2, 1, 1));
  // Both details survive: the cycle visits a and b on frame 0 and d and e on frame 2.
  bool seen_a = false, seen_b = false, seen_d = false, seen_e = false;
  for (int v = 0; v < r.cycle.vertexCount(); ++v) {
    seen_a |= r.cycle.at(v, 0) == 1; seen_b |= r.cycle.at(v, 0) == 2;
    seen_d |= r.cycle.at(v, 2) == 1; seen_e |= r.cycle.at(v, 2) == 2;
  }
  EXPECT_TRUE(seen_a && seen_b && seen_d && seen_e);
  const AnimatedPolygon positions = cyclePositions(r.cycle, complex);
  for (int f = 0; f < 3; ++f) EXPECT_TRUE(isSimple(positions.frame(f)));
}

TEST(Untangle, OneToOneMatchesGiveTheKeyCycles) {
  Polygon square{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}};
  std::vector<Polygon> cycles;
  std::vector<FrameMatch> matches;
  for (int f = 0; f < 6; ++f) {
    Polygon moved = square;
    for (Vec2& p : moved) p = p + Vec2{1.0 * f, 0.5 * f};
    cycles.push_back(moved);
    if (f > 0) matches.push_back(identityMatch(5));
  }
  const TutraceComplex complex = buildComplex(cycles, matches);
  const UntangleResult r = untanglePaper(complex, {});
  ASSERT_EQ(r.cycle.vertexCount(), 5);
  for (int v = 0; v < 5; ++v)
    for (int f = 0; f < 6; ++f) EXPECT_EQ(r.cycle.at(v, f), r.cycle.at(0, f) == 0 ? v : (r.cycle.at(0, f) + v) % 5);
}

TEST(Untangle, PathCapRefusesWithPipelineLimit) {
  // Every vertex matches both its own index and the next: 2^(F-1) paths per start.
  Polygon square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  std::vector<Polygon> cycles(12, square);
  std::vector<FrameMatch> matches;
  for (int f = 0; f < 11; ++f) {
    FrameMatch m;
    for (int i = 0; i < 4; ++i) { m.forward.push_back(i); m.backward.push_back((i + 3) % 4); }
    matches.push_back(m);
  }
  const TutraceComplex complex = buildComplex(cycles, matches);
  EXPECT_EQ(countPaths(complex, 1LL << 40), 4LL << 11);
  EXPECT_EQ(countPaths(complex, 100), 100);  // saturates
  UntangleParams params;
  params.path_cap = 1000;
  try {
    untanglePaper(complex, params);
    FAIL() << "expected the cap to refuse";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::PipelineLimit);
    EXPECT_NE(std::string(e.what()).find("--untangle-cap"), std::string::npos);
  }
}

TEST(Untangle, BrokenChainIsBadInput) {
  Polygon square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  FrameMatch none;
  none.forward.assign(4, -1);
  none.backward.assign(4, -1);
  const TutraceComplex complex = buildComplex({square, square}, {none});
  try {
    untanglePaper(complex, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
}

TEST(Untangle, CapFromBudgetScalesWithFrames) {
  EXPECT_GT(pathCapForBudget(10, 512LL << 20), 5'000'000);
  EXPECT_LT(pathCapForBudget(100, 512LL << 20), pathCapForBudget(10, 512LL << 20));
}

}  // namespace
}  // namespace tutrace

namespace tutrace {
namespace {

TutraceComplex complexWithMotion(const std::vector<Polygon>& cycles) {
  std::vector<FrameMatch> matches;
  for (std::size_t f = 1; f < cycles.size(); ++f) matches.push_back(matchContours(cycles[f - 1], cycles[f], {}));
  return buildComplex(cycles, matches);
}

Polygon sampledSquare(double size, int per_side, Vec2 offset) {
  Polygon p;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < per_side; ++k) {
      const double t = size * k / per_side;
      const Vec2 corner[4] = {{0, 0}, {size, 0}, {size, size}, {0, size}};
      const Vec2 dir[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
      p.push_back(corner[side] + t * dir[side] + offset);
    }
  return p;
}

TEST(UntangleSequential, TranslatingShapeKeepsOneVertexPerKeyVertex) {
  std::vector<Polygon> cycles;
  for (int f = 0; f < 8; ++f) cycles.push_back(sampledSquare(40, 5, {2.0 * f, 1.0 * f}));
  const TutraceComplex complex = complexWithMotion(cycles);
  UntangleParams params;
  params.retire_tolerance = -1.0;  // keep every animated vertex
  const UntangleResult r = untangleSequential(complex, params);
  EXPECT_EQ(r.splits, 0);
  ASSERT_EQ(r.cycle.vertexCount(), 20);
  for (int f = 0; f < 8; ++f) EXPECT_EQ(turnsTimesSize(r.cycle, complex, f), 20) << f;
  for (int v = 0; v < 20; ++v)
    for (int f = 1; f < 8; ++f) EXPECT_EQ(r.cycle.at(v, f), r.cycle.at(v, 0)) << "vertex " << v << " slid";
}

TEST(UntangleSequential, ABumpThatAppearsSplitsAndIsFollowed) {
  // Frames 0-2: a square; frames 3-5: a 6 px bump grows out of the top side.
  std::vector<Polygon> cycles;
  for (int f = 0; f < 6; ++f) {
    Polygon p = sampledSquare(40, 4, {0, 0});
    if (f >= 3) p.insert(p.begin() + 2, Vec2{25, -6.0});  // between (20,0) and (30,0)
    cycles.push_back(p);
  }
  const TutraceComplex complex = complexWithMotion(cycles);
  const UntangleResult r = untangleSequential(complex, {});
  for (int f = 0; f < 6; ++f) EXPECT_EQ(turnsTimesSize(r.cycle, complex, f), complex.cycleSize(f)) << f;
  // Some animated vertex sits on the bump's tip on every frame that has it.
  bool tip = false;
  for (int v = 0; v < r.cycle.vertexCount(); ++v) tip |= r.cycle.at(v, 3) == 2 && r.cycle.at(v, 5) == 2;
  EXPECT_TRUE(tip);
  // Nothing of the shape is lost: every key vertex of every frame lies on the animated
  // polygon or within the skip tolerance of it.
  const AnimatedPolygon shape = cyclePositions(r.cycle, complex);
  for (int f = 0; f < 6; ++f) {
    const Polygon frame = shape.frame(f);
    for (Vec2 k : complex.key_cycles[f]) {
      double nearest = 1e9;
      for (std::size_t e = 0; e < frame.size(); ++e)
        nearest = std::min(nearest, pointSegmentDistance(k, frame[e], frame[(e + 1) % frame.size()]));
      EXPECT_LE(nearest, UntangleParams{}.skip_tolerance + 1e-9) << "frame " << f;
    }
  }
  const AnimatedPolygon positions = cyclePositions(r.cycle, complex);
  for (int f = 0; f < 6; ++f) EXPECT_TRUE(isSimple(positions.frame(f)));
}

// A skip tolerance beyond every deviation allows every jump of the window, however it
// is written: a huge or infinite one (no squared test) gives the same cycle as 1e6 px.
TEST(UntangleSequential, UnboundedSkipToleranceAllowsEveryJump) {
  // Every other frame has extra key vertices 0.7 px off the top side, for the jumps to
  // skip (refusing every jump of more than one key edge changes the cycle).
  std::vector<Polygon> cycles;
  for (int f = 0; f < 6; ++f) {
    Polygon p = sampledSquare(40, 4, {0, 0});
    if (f % 2 == 1)
      for (int k = 3; k >= 0; --k) p.insert(p.begin() + k + 1, Vec2{10.0 * k + 5.0, -0.7});
    cycles.push_back(p);
  }
  const TutraceComplex complex = complexWithMotion(cycles);
  auto cycleWith = [&](double tolerance) {
    UntangleParams params;
    params.skip_tolerance = tolerance;
    params.retire_tolerance = -1.0;
    return untangleSequential(complex, params).cycle;
  };
  const auto reference = cycleWith(1e6);
  for (const double tolerance : {1e200, std::numeric_limits<double>::infinity()}) {
    const auto cycle = cycleWith(tolerance);
    ASSERT_EQ(cycle.vertexCount(), reference.vertexCount()) << tolerance;
    for (int v = 0; v < cycle.vertexCount(); ++v)
      for (int f = 0; f < 6; ++f) EXPECT_EQ(cycle.at(v, f), reference.at(v, f)) << tolerance << " vertex " << v;
  }
}

TEST(UntangleSequential, StraightRunsAreRetired) {
  // 10 px spacing along straight sides: only the corners carry shape.
  std::vector<Polygon> cycles(5, sampledSquare(40, 4, {0, 0}));
  const TutraceComplex complex = complexWithMotion(cycles);
  const UntangleResult r = untangleSequential(complex, {});
  EXPECT_EQ(r.cycle.vertexCount(), 4);
  EXPECT_EQ(r.retired, 12);
}

TEST(UntangleSequential, MatchesThePaperOnFigure5) {
  Polygon f0{{0, 0}, {3, 0}, {6, 0}, {10, 0}, {10, 10}, {0, 10}};
  Polygon f1{{0, 0}, {4.5, 0}, {10, 0}, {10, 10}, {0, 10}};
  const TutraceComplex complex = complexWithMotion({f0, f1, f0});
  UntangleParams params;
  params.skip_tolerance = 0.0;  // keep the collinear detail vertices
  params.retire_tolerance = -1.0;
  const UntangleResult r = untangleSequential(complex, params);
  for (int f = 0; f < 3; ++f) EXPECT_EQ(turnsTimesSize(r.cycle, complex, f), complex.cycleSize(f)) << f;
  EXPECT_GE(r.cycle.vertexCount(), 6);
}

// Crossing repair marks the chords (edges skipping key vertices) that cross on a frame;
// it tests only chords, against every edge. On folded random shapes (stars with their
// angles shuffled locally) with random key steps: the same marks as reading every pair
// findProperCrossings reports.
TEST(UntangleRepair, ChordSearchMarksWhatTheFullCrossingSearchFinds) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> radius(20.0, 100.0), jitter(-2.5, 2.5);
  int crossing_cases = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 4 + trial % 60;
    Polygon shape;
    for (int k = 0; k < m; ++k) {
      const double angle = 2.0 * std::numbers::pi * (k + jitter(rng)) / m, r = radius(rng);
      shape.push_back({200.0 + r * std::cos(angle), 200.0 + r * std::sin(angle)});
    }
    std::vector<int> step(m), chords;
    for (int e = 0; e < m; ++e) {
      step[e] = 1 + static_cast<int>(rng() % 4);
      if (step[e] >= 2) chords.push_back(e);
    }
    std::vector<char> expected(m, 0), split(m, 0);
    for (const Crossing& c : findProperCrossings(shape))
      for (int e : {c.edge_a, c.edge_b})
        if (step[e] >= 2) expected[e] = 1;
    std::vector<double> side;
    detail::markCrossedChords(shape, step, chords, side, split);
    ASSERT_EQ(split, expected) << "trial " << trial;
    crossing_cases += std::count(expected.begin(), expected.end(), 1) > 0;
  }
  EXPECT_GT(crossing_cases, 200);  // the test means something
}

}  // namespace
}  // namespace tutrace
