// Fitted keys: the least-squares key fit, the fewest copied keys and the key selection,
// against a brute-force search over every key set of short random trajectories.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "prune/copied_keys.h"
#include "prune/key_fit.h"

namespace tutrace {
namespace {

using detail::KeyFitProblem;

// N vertices over F frames, a random walk of the velocity per vertex (shape
// coordinates = image: no transform), with weights from the trajectories' polygons.
// The vertices start 200 px from the centre and move a few px: the polygons never
// cross, so only the bound decides the keys.
KeyFitProblem randomProblem(std::mt19937& rng, int n, int frames) {
  std::normal_distribution<double> step(0.0, 0.5);
  AnimatedPolygon local;
  local.vertex_count = n;
  local.frame_count = frames;
  local.points.resize(static_cast<std::size_t>(n) * frames);
  for (int i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * i / n;
    Vec2 p{300.0 + 200.0 * std::cos(a), 300.0 + 200.0 * std::sin(a)}, velocity{step(rng), step(rng)};
    for (int f = 0; f < frames; ++f) {
      local.at(i, f) = p;
      velocity = velocity + Vec2{step(rng), step(rng)};
      p = p + velocity;
    }
  }
  return KeyFitProblem::make(local, local, {});
}

// Largest distance of any vertex's in-between from its own position: the error bound.
detail::FrameDeviation positionDeviation(const KeyFitProblem& problem) {
  return [&problem](int f, const Polygon& shape) {
    double worst = 0.0;
    for (int i = 0; i < problem.vertices(); ++i) worst = std::max(worst, distance(shape[i], problem.local.at(i, f)));
    return worst;
  };
}

double worstDeviation(const KeyFitProblem& problem, const std::vector<int>& keys, const std::vector<Vec2>& values) {
  double worst = 0.0;
  const auto deviation = positionDeviation(problem);
  for (int f = 0; f < problem.frames(); ++f)
    worst = std::max(worst, deviation(f, detail::fittedInBetween(problem, keys, values, f)));
  return worst;
}

// The weighted squared error the fit minimises.
double fitObjective(const KeyFitProblem& problem, const std::vector<int>& keys, const std::vector<Vec2>& values) {
  double total = 0.0;
  const int n = problem.vertices();
  for (int f = 0; f < problem.frames(); ++f) {
    const Polygon shape = detail::fittedInBetween(problem, keys, values, f);
    for (int i = 0; i < n; ++i) {
      const Vec2 r = shape[i] - problem.local.at(i, f);
      const double* w = &problem.weight[(static_cast<std::size_t>(f) * n + i) * 3];
      total += w[0] * r.x * r.x + 2.0 * w[1] * r.x * r.y + w[2] * r.y * r.y;
    }
  }
  return total;
}

std::vector<Vec2> copiedValues(const KeyFitProblem& problem, const std::vector<int>& keys) {
  std::vector<Vec2> values;
  for (int k : keys)
    for (int i = 0; i < problem.vertices(); ++i) values.push_back(problem.local.at(i, k));
  return values;
}

// The key set of brute-force candidate `mask`: the first and last frames, and frame f
// where bit f - 1 is set.
std::vector<int> keysOfMask(unsigned mask, int frames) {
  std::vector<int> keys{0};
  for (int f = 1; f < frames - 1; ++f)
    if (mask & (1u << (f - 1))) keys.push_back(f);
  keys.push_back(frames - 1);
  return keys;
}

TEST(KeyFit, FittedKeysAreNeverWorseThanCopiedOnes) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const KeyFitProblem problem = randomProblem(rng, 6, 12);
    std::vector<int> keys{0};
    for (int f = 1; f < 11; ++f)
      if (rng() % 3 == 0) keys.push_back(f);
    keys.push_back(11);
    std::vector<Vec2> fitted;
    detail::fitKeys(problem, keys, 0, static_cast<int>(keys.size()) - 1, fitted);
    EXPECT_LE(fitObjective(problem, keys, fitted), fitObjective(problem, keys, copiedValues(problem, keys)) + 1e-9);
  }
}

TEST(KeyFit, FewestCopiedKeysMatchABruteForceSearch) {
  std::mt19937 rng(3);
  const int frames = 11;
  for (int trial = 0; trial < 40; ++trial) {
    const KeyFitProblem problem = randomProblem(rng, 4, frames);
    const detail::FrameDeviation deviation = positionDeviation(problem);
    const double theta = 0.5 + 0.25 * (trial % 4);
    // A forced frame on every other trial: no span may pass over it.
    const std::vector<int> forced = trial % 2 == 0 ? std::vector<int>{} : std::vector<int>{1 + trial % (frames - 2)};
    const std::vector<int> keys = detail::fewestCopiedKeys(problem, problem.local, deviation, theta, forced);
    ASSERT_GE(keys.size(), 2u);
    EXPECT_EQ(keys.front(), 0);
    EXPECT_EQ(keys.back(), frames - 1);
    for (int f : forced) EXPECT_TRUE(std::binary_search(keys.begin(), keys.end(), f)) << "trial " << trial;
    EXPECT_LE(worstDeviation(problem, keys, copiedValues(problem, keys)), theta + 1e-9) << "trial " << trial;
    int best = frames;
    for (unsigned mask = 0; mask < (1u << (frames - 2)); ++mask) {
      const std::vector<int> candidate = keysOfMask(mask, frames);
      const int count = static_cast<int>(candidate.size());
      if (count >= best) continue;
      bool holds_forced = true;
      for (int f : forced) holds_forced = holds_forced && std::binary_search(candidate.begin(), candidate.end(), f);
      if (holds_forced && worstDeviation(problem, candidate, copiedValues(problem, candidate)) <= theta) best = count;
    }
    // Exact unless a span holds again after failing kSpanFailures times in a row, which
    // these smooth walks do not.
    EXPECT_EQ(static_cast<int>(keys.size()), best) << "trial " << trial;
  }
}

TEST(KeyFit, SelectionMatchesABruteForceSearch) {
  std::mt19937 rng(5);
  const int frames = 10, trials = 60;
  const double theta = 1.0;
  int equal = 0, worse_than_copied = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const KeyFitProblem problem = randomProblem(rng, 4, frames);
    const detail::FrameDeviation deviation = positionDeviation(problem);
    TemporalPruneParams params;
    params.theta_kf = theta;
    const FittedKeyResult selected = detail::selectFittedKeys(problem, deviation, params);
    // The bound holds with the keys it chose.
    std::vector<Vec2> values;
    for (const Polygon& key : selected.key_points) values.insert(values.end(), key.begin(), key.end());
    EXPECT_LE(worstDeviation(problem, selected.keyframes, values), theta + 1e-9);
    // Every key set holding the first and last frames, fitted and copied.
    int best_fitted = frames, best_copied = frames;
    for (unsigned mask = 0; mask < (1u << (frames - 2)); ++mask) {
      const std::vector<int> keys = keysOfMask(mask, frames);
      const int count = static_cast<int>(keys.size());
      if (count >= best_fitted && count >= best_copied) continue;
      std::vector<Vec2> fitted;
      detail::fitKeys(problem, keys, 0, count - 1, fitted);
      if (worstDeviation(problem, keys, fitted) <= theta) best_fitted = std::min(best_fitted, count);
      if (worstDeviation(problem, keys, copiedValues(problem, keys)) <= theta) best_copied = std::min(best_copied, count);
    }
    const int ours = static_cast<int>(selected.keyframes.size());
    EXPECT_LE(ours, best_fitted + 1) << "trial " << trial;
    if (ours == best_fitted) ++equal;
    if (ours > best_copied) ++worse_than_copied;
  }
  std::printf("fitted key selection: the brute-force minimum on %d of %d trajectories, more keys than copied keys' minimum on %d\n",
              equal, trials, worse_than_copied);
  // Greedy insertion then removal: never more than one key above the optimum, mostly on
  // it; never more than the fewest copied keys, which are its start where fewer.
  EXPECT_GE(equal, trials * 2 / 3);
  EXPECT_EQ(worse_than_copied, 0);
}

// A local re-keying of fitted keys: the held keys outside the open span stay keys, no
// frame outside it becomes one.
TEST(KeyFit, HeldKeysStayOutsideOpenSpans) {
  std::mt19937 rng(11);
  const KeyFitProblem problem = randomProblem(rng, 4, 40);
  const detail::FrameDeviation deviation = positionDeviation(problem);
  TemporalPruneParams params;
  params.theta_kf = 0.5;
  const std::vector<int> all = detail::selectFittedKeys(problem, deviation, params).keyframes;
  ASSERT_GE(all.size(), 6u);
  const int a = all[2], b = all[3];
  ASSERT_GE(b - a, 2);
  params.held_keyframes = all;
  params.open_spans = {{a, b}};
  params.forced_keyframes = {a + 1};
  const std::vector<int> local = detail::selectFittedKeys(problem, deviation, params).keyframes;
  const auto outside = [&](std::vector<int> keys) {
    std::erase_if(keys, [&](int k) { return k > a && k < b; });
    return keys;
  };
  EXPECT_EQ(outside(local), outside(all));
  EXPECT_NE(std::find(local.begin(), local.end(), a + 1), local.end());
}

}  // namespace
}  // namespace tutrace
