#include <algorithm>
#include <cmath>

#include "prune/key_fit.h"
#include "support/parallel.h"
#include "support/segment_grid.h"
#include "tutrace/prune_temporal.h"
#include "tutrace/track.h"

namespace tutrace {

namespace {

// Keys by frame index with their fitted values.
struct KeySet {
  std::vector<int> keys;
  std::vector<Vec2> values;  // [keys.size() x N]
};

}  // namespace

namespace detail {

Polygon fittedInBetween(const detail::KeyFitProblem& problem, const std::vector<int>& keys,
                        const std::vector<Vec2>& values, int f) {
  const int n = problem.vertices();
  Polygon shape(n);
  const int j = std::clamp(static_cast<int>(std::upper_bound(keys.begin(), keys.end(), f) - keys.begin()) - 1, 0,
                           static_cast<int>(keys.size()) - 2);
  if (keys.size() == 1) std::copy(values.begin(), values.begin() + n, shape.begin());
  else detail::interpolate(keys, values, n, j, f, shape.data());
  return shape;
}

FittedKeyResult selectFittedKeys(const detail::KeyFitProblem& problem, const FrameDeviation& deviation, double theta,
                                 const std::vector<int>& forced, const Progress& progress) {
  const int frames = problem.frames(), n = problem.vertices();
  FittedKeyResult result;
  KeySet set;
  for (int f = 0; f < frames; ++f)
    if (f == 0 || f == frames - 1 || std::find(forced.begin(), forced.end(), f) != forced.end()) set.keys.push_back(f);
  auto toImage = [&](int f, Polygon& shape) {
    if (problem.frame_transform.empty()) return;
    const Affine2& m = problem.frame_transform[f];
    for (Vec2& p : shape) p = m.apply(p, problem.center);
  };
  auto inBetween = [&](int f) {
    Polygon shape = fittedInBetween(problem, set.keys, set.values, f);
    toImage(f, shape);
    return shape;
  };
  std::vector<double> dev(frames, 0.0);
  auto measure = [&](int first, int last) {  // frames [first, last]
    first = std::max(first, 0), last = std::min(last, frames - 1);
    if (first > last) return;
    detail::parallelFor(last - first + 1, [&](int k) {
      const int f = first + k;
      dev[f] = std::binary_search(set.keys.begin(), set.keys.end(), f) ? 0.0 : deviation(f, inBetween(f));
    });
  };
  if (frames == 0) return result;
  detail::fitKeys(problem, set.keys, 0, static_cast<int>(set.keys.size()) - 1, set.values);
  measure(0, frames - 1);
  // The key holding frame j's position in the list, and the frames its refit touches.
  auto refitAround = [&](int j, int reach) {
    const int first = std::max(j - reach, 0), last = std::min(j + reach, static_cast<int>(set.keys.size()) - 1);
    detail::fitKeys(problem, set.keys, first, last, set.values);
    measure(set.keys[std::max(first - 1, 0)], set.keys[std::min(last + 1, static_cast<int>(set.keys.size()) - 1)]);
  };
  // Insert the worst frame as a key until every frame is within theta.
  for (;;) {
    if (progress.cancelled()) throw Cancelled{};
    const int worst = static_cast<int>(std::max_element(dev.begin(), dev.end()) - dev.begin());
    if (!(dev[worst] > theta)) break;
    const int j = static_cast<int>(std::upper_bound(set.keys.begin(), set.keys.end(), worst) - set.keys.begin());
    set.keys.insert(set.keys.begin() + j, worst);
    set.values.insert(set.values.begin() + static_cast<std::ptrdiff_t>(j) * n, n, Vec2{});
    refitAround(j, 1);
    progress.report(std::min(0.8, 0.8 * static_cast<double>(set.keys.size()) / frames));
  }
  // One pass removing the keys whose neighbours, refitted, keep every frame within theta.
  for (int j = 1; j + 1 < static_cast<int>(set.keys.size());) {
    if (progress.cancelled()) throw Cancelled{};
    const int frame = set.keys[j];
    if (std::find(forced.begin(), forced.end(), frame) != forced.end()) { ++j; continue; }
    const KeySet saved = set;
    const std::vector<double> saved_dev = dev;
    set.keys.erase(set.keys.begin() + j);
    set.values.erase(set.values.begin() + static_cast<std::ptrdiff_t>(j) * n,
                     set.values.begin() + static_cast<std::ptrdiff_t>(j + 1) * n);
    const int first = std::max(j - 2, 0), last = std::min(j + 1, static_cast<int>(set.keys.size()) - 1);
    detail::fitKeys(problem, set.keys, first, last, set.values);
    const int lo = set.keys[std::max(first - 1, 0)], hi = set.keys[std::min(last + 1, static_cast<int>(set.keys.size()) - 1)];
    measure(lo, hi);
    bool within = true;
    for (int f = lo; f <= hi && within; ++f) within = !(dev[f] > theta);
    if (within) continue;  // the next key moved to index j
    set = saved;
    dev = saved_dev;
    ++j;
  }
  // A key shape or an in-between that crosses itself: the key takes its own tracked
  // position (crossing-free), the worst crossing in-between frame becomes such a key.
  auto copied = [&](int j) {
    for (int i = 0; i < n; ++i) set.values[static_cast<std::size_t>(j) * n + i] = problem.local.at(i, set.keys[j]);
  };
  for (int j = 0; j < static_cast<int>(set.keys.size()); ++j)
    if (!findProperCrossings(fittedInBetween(problem, set.keys, set.values, set.keys[j])).empty()) copied(j);
  std::vector<std::size_t> crossings(frames, 0);
  auto recount = [&](int first, int last) {
    detail::parallelFor(last - first + 1, [&](int k) {
      const int f = first + k;
      crossings[f] = std::binary_search(set.keys.begin(), set.keys.end(), f)
                         ? 0
                         : findProperCrossings(fittedInBetween(problem, set.keys, set.values, f)).size();
    });
  };
  recount(0, frames - 1);
  for (;;) {
    if (progress.cancelled()) throw Cancelled{};
    const int worst = static_cast<int>(std::max_element(crossings.begin(), crossings.end()) - crossings.begin());
    if (crossings[worst] == 0) break;
    const int j = static_cast<int>(std::upper_bound(set.keys.begin(), set.keys.end(), worst) - set.keys.begin());
    set.keys.insert(set.keys.begin() + j, worst);
    set.values.insert(set.values.begin() + static_cast<std::ptrdiff_t>(j) * n, n, Vec2{});
    copied(j);
    result.added_for_crossing.push_back(worst);
    recount(set.keys[j - 1], set.keys[j + 1]);
    measure(set.keys[j - 1], set.keys[j + 1]);
  }
  result.keyframes = set.keys;
  for (std::size_t j = 0; j < set.keys.size(); ++j)
    result.key_points.emplace_back(set.values.begin() + static_cast<std::ptrdiff_t>(j) * n,
                                   set.values.begin() + static_cast<std::ptrdiff_t>(j + 1) * n);
  result.max_deviation = *std::max_element(dev.begin(), dev.end());
  progress.report(1.0);
  return result;
}

}  // namespace detail

FittedKeyResult pruneTemporalFitted(const TrackResult& track, const FrameBoundaries& boundaries,
                                    const TemporalPruneParams& params, const Progress& progress) {
  detail::KeyFitProblem problem = detail::KeyFitProblem::make(track.local, track.image, track.frame_transform);
  problem.center = track.transform.center;
  const int n = problem.vertices(), frames = problem.frames();
  const auto& grids = boundaries.index().grids;
  // Each sample's own distance to its frame's boundary: only what the interpolation
  // adds to it counts (vertices and edge midpoints, as the boundary error).
  std::vector<double> own(static_cast<std::size_t>(frames) * 2 * n);
  detail::parallelFor(frames, [&](int f) {
    for (int i = 0; i < n; ++i) {
      const Vec2 p = track.image.at(i, f), q = track.image.at((i + 1) % n, f);
      own[(static_cast<std::size_t>(f) * n + i) * 2] = grids[f].distanceTo(p);
      own[(static_cast<std::size_t>(f) * n + i) * 2 + 1] = grids[f].distanceTo(lerp(p, q, 0.5));
    }
  });
  const detail::FrameDeviation deviation = [&](int f, const Polygon& shape) {
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      const Vec2 p = shape[i], q = shape[(i + 1) % n];
      const double* o = &own[(static_cast<std::size_t>(f) * n + i) * 2];
      worst = std::max(worst, grids[f].distanceTo(p, worst + o[0]) - o[0]);
      worst = std::max(worst, grids[f].distanceTo(lerp(p, q, 0.5), worst + o[1]) - o[1]);
    }
    return worst;
  };
  return detail::selectFittedKeys(problem, deviation, params.theta_kf, params.forced_keyframes, progress);
}

}  // namespace tutrace
