#include <algorithm>
#include <cmath>
#include <cstring>

#include "prune/copied_keys.h"
#include "prune/key_fit.h"
#include "prune/key_hold.h"
#include "support/parallel.h"
#include "support/segment_grid.h"
#include "tutrace/prune_temporal.h"
#include "tutrace/track.h"

namespace tutrace {

namespace {

// The keyed transforms' in-between at a half frame: the shape's track interpolates
// linearly between consecutive frames' maps only when they are keys, so this is the
// map hosts draw up to the keying tolerance.
Affine2 lerpAffine(const Affine2& a, const Affine2& b) {
  return {0.5 * (a.a + b.a), 0.5 * (a.b + b.b), 0.5 * (a.c + b.c), 0.5 * (a.d + b.d), lerp(a.translate, b.translate, 0.5)};
}

// How a key holds its frame's own shape: held while it strays on its own frame (it may
// still be dropped when its neighbours cover its frames), pinned for good (a forced key,
// or one that keeps a crossing away).
constexpr char kHeld = 1, kPinned = 2;

// Rounds of reweighting a fit towards its worst frames, and the largest factor a round
// applies to a frame's weight.
constexpr int kMinimaxRounds = 3;
constexpr double kMaxWeightStep = 16.0;
// A round whose worst frame strays past this many times the bound ends the rounds: the
// frame all but surely becomes a key (or the removal trial fails) whatever the weights,
// and the wide spans of the first insertions would pay for every round.
constexpr double kHopeless = 4.0;

// Equal coordinates bit for bit (a deviation is a function of them, -0.0 and NaN included).
bool sameBits(const Polygon& a, const Polygon& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0;
}

// Keys by frame index with their fitted values.
struct KeySet {
  std::vector<int> keys;
  std::vector<Vec2> values;  // [keys.size() x N]
  std::vector<char> locked;  // [keys.size()] the key holds its frame's own shape, not a fit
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

FittedKeyResult selectFittedKeys(const KeyFitProblem& problem, const FrameDeviation& deviation,
                                 const TemporalPruneParams& params, const Progress& progress) {
  const int frames = problem.frames(), n = problem.vertices();
  const double theta = params.theta_kf;
  const std::vector<int>& forced = params.forced_keyframes;
  FittedKeyResult result;
  if (frames == 0) return result;
  const KeyHold hold = keyHold(params, frames);
  KeySet set;
  for (int f = 0; f < frames; ++f)
    if (hold.is_key[f]) {
      set.keys.push_back(f);
      set.locked.push_back(0);
    }
  // The first frame open to re-keying where `value` is largest, as std::max_element; -1 when none is.
  auto worstOpen = [&](const auto& value) {
    int worst = -1;
    for (int f = 0; f < frames; ++f)
      if (hold.open[f] && (worst < 0 || value[worst] < value[f])) worst = f;
    return worst;
  };
  auto keyCount = [&] { return static_cast<int>(set.keys.size()); };
  auto isForced = [&](int frame) { return std::find(forced.begin(), forced.end(), frame) != forced.end(); };
  auto inBetween = [&](int f) {
    Polygon shape = fittedInBetween(problem, set.keys, set.values, f);
    if (!problem.frame_transform.empty())
      for (Vec2& p : shape) p = problem.frame_transform[f].apply(p, problem.center);
    return shape;
  };
  auto isLockedKey = [&](int f) {
    const auto at = std::lower_bound(set.keys.begin(), set.keys.end(), f);
    return at != set.keys.end() && *at == f && set.locked[at - set.keys.begin()];
  };
  std::vector<double> dev(frames, 0.0);
  // Each frame's last measured in-between and its deviation: a frame whose keys did not
  // change (a locked neighbour, a run a round left alone, a trial undone) is not
  // measured again. Compared bit for bit, so the reuse is exact.
  std::vector<Polygon> measured_shape(frames);
  std::vector<double> measured_dev(frames, 0.0);
  auto measure = [&](int first, int last) {  // frames [first, last]
    first = std::max(first, 0), last = std::min(last, frames - 1);
    if (first > last) return;
    detail::parallelFor(last - first + 1, [&](int k) {
      const int f = first + k;
      // Keys too: a fitted key is not its frame's own shape. A locked key is (up to the
      // rounding of the transform's round trip, which must not make keys at theta 0).
      if (isLockedKey(f)) {
        dev[f] = 0.0;
        return;
      }
      Polygon shape = inBetween(f);
      if (!sameBits(shape, measured_shape[f])) {
        measured_dev[f] = deviation(f, shape);
        measured_shape[f] = std::move(shape);
      }
      dev[f] = measured_dev[f];
    });
  };
  // Refits keys [first, last] but the locked ones (each run between them on its own:
  // a fixed key decouples the two sides), then measures every frame they touch.
  std::vector<double> frame_weight(frames, 1.0);
  auto refit = [&](int first, int last) {
    first = std::max(first, 0), last = std::min(last, keyCount() - 1);
    const int lo = set.keys[std::max(first - 1, 0)], hi = set.keys[std::min(last + 1, keyCount() - 1)];
    std::fill(frame_weight.begin() + lo, frame_weight.begin() + hi + 1, 1.0);
    // Nothing free (every key held or pinned): the frames are only measured.
    if (std::all_of(set.locked.begin() + first, set.locked.begin() + last + 1, [](char held) { return held != 0; })) {
      measure(lo, hi);
      return;
    }
    double best_worst = 0.0;
    std::ptrdiff_t best_over = 0;
    std::vector<Vec2> best_values;
    std::vector<double> best_dev;
    for (int round = 0;; ++round) {
      for (int j = first; j <= last;) {
        if (set.locked[j]) { ++j; continue; }
        int end = j;
        while (end + 1 <= last && !set.locked[end + 1]) ++end;
        detail::fitKeys(problem, set.keys, j, end, set.values, frame_weight.data());
        if (problem.constrain)
          for (int k = j; k <= end; ++k) problem.constrain(&set.values[static_cast<std::size_t>(k) * n]);
        j = end + 1;
      }
      measure(lo, hi);
      // A round is kept only where it leaves fewer frames over the bound, or as many and
      // a lower worst one: a refit is never worse than the plain least squares.
      const double worst = *std::max_element(dev.begin() + lo, dev.begin() + hi + 1);
      const auto over_count = std::count_if(dev.begin() + lo, dev.begin() + hi + 1, [&](double d) { return d > theta; });
      if (round == 0 || over_count < best_over || (over_count == best_over && worst < best_worst)) {
        best_worst = worst, best_over = over_count;
        best_values.assign(set.values.begin() + static_cast<std::ptrdiff_t>(first) * n,
                           set.values.begin() + static_cast<std::ptrdiff_t>(last + 1) * n);
        best_dev.assign(dev.begin() + lo, dev.begin() + hi + 1);
      }
      // The least squares spreads the error; the bound is on the worst frame. Frames
      // over it weigh more in the next round (towards the fit that minimises the worst).
      if (round == kMinimaxRounds || worst > kHopeless * theta) break;
      bool over = false;
      for (int f = lo; f <= hi; ++f)
        if (dev[f] > theta) {
          over = true;
          frame_weight[f] *= std::min(kMaxWeightStep, (dev[f] / theta) * (dev[f] / theta));
        }
      if (!over) break;
    }
    std::copy(best_values.begin(), best_values.end(), set.values.begin() + static_cast<std::ptrdiff_t>(first) * n);
    std::copy(best_dev.begin(), best_dev.end(), dev.begin() + lo);
  };
  // A key whose removal failed stays a key while nothing its trial reads has changed:
  // the frames, locks and end values of keys j - 3 .. j + 3 (the trial refits j - 2 ..
  // j + 2 between them), so a later pass does not repeat it. By frame, as indices shift.
  std::vector<char> removal_failed(frames, 0);
  auto unsettle = [&](int first, int last) {  // keys [first, last] changed
    for (int k = std::max(first - 3, 0); k <= std::min(last + 3, keyCount() - 1); ++k) removal_failed[set.keys[k]] = 0;
  };
  // Key j takes its own frame's tracked shape.
  const AnimatedPolygon& own = problem.own.points.empty() ? problem.local : problem.own;
  auto lock = [&](int j, char how) {
    unsettle(j, j);
    set.locked[j] = how;
    for (int i = 0; i < n; ++i) set.values[static_cast<std::size_t>(j) * n + i] = own.at(i, set.keys[j]);
  };
  auto insert = [&](int frame) {
    const int j = static_cast<int>(std::upper_bound(set.keys.begin(), set.keys.end(), frame) - set.keys.begin());
    set.keys.insert(set.keys.begin() + j, frame);
    set.locked.insert(set.locked.begin() + j, 0);
    set.values.insert(set.values.begin() + static_cast<std::ptrdiff_t>(j) * n, n, Vec2{});
    unsettle(j - 1, j + 1);  // and the refit of its neighbours that follows
    return j;
  };
  set.values.resize(static_cast<std::size_t>(keyCount()) * n);
  // A forced key is where the artist edits: it holds that frame's own shape.
  for (int j = 0; j < keyCount(); ++j)
    if (isForced(set.keys[j])) lock(j, kPinned);
  refit(0, keyCount() - 1);
  // The worst frame becomes a key until every frame is within theta; a key that strays
  // on its own frame is locked to that frame's shape instead.
  auto insertUntilWithin = [&] {
    for (;;) {
      if (progress.cancelled()) throw Cancelled{};
      const int worst = worstOpen(dev);
      if (worst < 0 || !(dev[worst] > theta)) return;
      const auto at = std::lower_bound(set.keys.begin(), set.keys.end(), worst);
      if (at != set.keys.end() && *at == worst) {
        const int j = static_cast<int>(at - set.keys.begin());
        lock(j, kHeld);
        measure(set.keys[std::max(j - 1, 0)], set.keys[std::min(j + 1, keyCount() - 1)]);
        continue;
      }
      const int j = insert(worst);
      refit(j - 1, j + 1);
      progress.report(std::min(0.8, 0.8 * static_cast<double>(keyCount()) / frames));
    }
  };
  // Passes dropping each key whose neighbours, refitted, keep every frame within theta.
  auto removeWhileWithin = [&] {
    for (bool removed = true; removed;) {
      removed = false;
      for (int j = 1; j + 1 < keyCount();) {
        if (progress.cancelled()) throw Cancelled{};
        if (set.locked[j] == kPinned || isForced(set.keys[j]) || !hold.open[set.keys[j]] || removal_failed[set.keys[j]]) {
          ++j;
          continue;
        }
        // What the trial may change: keys j - 2 .. j + 1 and the frames they touch.
        const int first = std::max(j - 2, 0), last = std::min(j + 2, keyCount() - 1);
        const int lo = set.keys[std::max(first - 1, 0)], hi = set.keys[std::min(last + 1, keyCount() - 1)];
        const int removed_frame = set.keys[j];
        const char removed_lock = set.locked[j];
        const std::vector<Vec2> saved_values(set.values.begin() + static_cast<std::ptrdiff_t>(first) * n,
                                             set.values.begin() + static_cast<std::ptrdiff_t>(last + 1) * n);
        const std::vector<double> saved_dev(dev.begin() + lo, dev.begin() + hi + 1);
        set.keys.erase(set.keys.begin() + j);
        set.locked.erase(set.locked.begin() + j);
        set.values.erase(set.values.begin() + static_cast<std::ptrdiff_t>(j) * n,
                         set.values.begin() + static_cast<std::ptrdiff_t>(j + 1) * n);
        refit(j - 2, j + 1);
        bool within = true;
        for (int f = lo; f <= hi && within; ++f) within = !(dev[f] > theta);
        if (within) {  // the next key moved to index j
          removal_failed[removed_frame] = 0;
          unsettle(j - 2, j + 1);
          removed = true;
          continue;
        }
        removal_failed[removed_frame] = 1;
        set.keys.insert(set.keys.begin() + j, removed_frame);
        set.locked.insert(set.locked.begin() + j, removed_lock);
        set.values.insert(set.values.begin() + static_cast<std::ptrdiff_t>(j) * n, n, Vec2{});
        std::copy(saved_values.begin(), saved_values.end(), set.values.begin() + static_cast<std::ptrdiff_t>(first) * n);
        std::copy(saved_dev.begin(), saved_dev.end(), dev.begin() + lo);
        ++j;
      }
    }
  };
  // A key shape or an in-between that crosses itself, as the hosts will draw it (in the
  // image, through the transform): the key is locked to its frame's (crossing-free)
  // shape, the worst crossing in-between becomes such a key. True when anything changed.
  std::vector<std::size_t> crossings(frames, 0);
  // What hosts draw at `frame`: the keys around it as AnimatedShape::evaluate picks them.
  auto drawnCrossings = [&](double frame) {
    const auto after = std::upper_bound(set.keys.begin(), set.keys.end(), frame,
                                        [](double at, int key) { return at < key; });
    int j = static_cast<int>(after - set.keys.begin()) - 1, k = j + 1;
    if (after == set.keys.begin()) j = k = 0;                 // held before the first key
    if (after == set.keys.end()) j = k = keyCount() - 1;      // and after the last
    return problem.drawn_crossings(set.keys[j], &set.values[static_cast<std::size_t>(j) * n], set.keys[k],
                                   &set.values[static_cast<std::size_t>(k) * n], frame);
  };
  // Hosts draw between frames too (motion blur): frame f's count includes the half
  // frame after it. Between two locked keys nothing better is at hand.
  auto recount = [&](int first, int last) {
    detail::parallelFor(last - first + 1, [&](int k) {
      const int f = first + k;
      const bool half_frame = f + 1 < frames && !(isLockedKey(f) && isLockedKey(f + 1));
      if (problem.drawn_crossings) {
        crossings[f] = (isLockedKey(f) ? 0 : drawnCrossings(f)) + (half_frame ? drawnCrossings(f + 0.5) : 0);
        return;
      }
      std::size_t count = isLockedKey(f) ? 0 : findProperCrossings(inBetween(f)).size();
      if (half_frame) {
        Polygon half = fittedInBetween(problem, set.keys, set.values, f);
        const Polygon next = fittedInBetween(problem, set.keys, set.values, f + 1);
        for (int i = 0; i < n; ++i) half[i] = lerp(half[i], next[i], 0.5);
        if (!problem.frame_transform.empty()) {
          for (Vec2& p : half) p = lerpAffine(problem.frame_transform[f], problem.frame_transform[f + 1]).apply(p, problem.center);
        }
        count += findProperCrossings(half).size();
      }
      crossings[f] = count;
    });
  };
  auto repairCrossings = [&] {
    bool changed = false;
    recount(0, frames - 1);
    for (;;) {
      if (progress.cancelled()) throw Cancelled{};
      const int worst = worstOpen(crossings);
      if (worst < 0 || crossings[worst] == 0) return changed;
      changed = true;
      // The frame itself, or (it is already a locked key, the crossing is at its half
      // frame) the frame after it, becomes a locked key.
      int frame = worst;
      if (isLockedKey(frame) && frame + 1 < frames) frame = worst + 1;
      const auto at = std::lower_bound(set.keys.begin(), set.keys.end(), frame);
      int j = static_cast<int>(at - set.keys.begin());
      if (at == set.keys.end() || *at != frame) {
        j = insert(frame);
        result.added_for_crossing.push_back(frame);
      }
      lock(j, kPinned);
      const int lo = set.keys[std::max(j - 1, 0)], hi = set.keys[std::min(j + 1, keyCount() - 1)];
      recount(std::max(lo - 1, 0), hi);
      measure(lo, hi);
    }
  };
  // Pins and the keys inserted for crossings only grow, so this ends (at worst with every
  // frame a pinned key).
  auto settle = [&] {
    do {
      insertUntilWithin();
      removeWhileWithin();
    } while (repairCrossings());
  };
  settle();
  // The greedy choice depends on the order it meets the frames in; the fewest copied
  // keys are exact. Where those are fewer, they are the start instead: held (so still
  // refitted or dropped where their neighbours allow), and settled alike. A local
  // re-keying keeps its held keys, so it has no other start.
  const bool whole_shot = params.held_keyframes.empty();
  const std::vector<int> copied =
      whole_shot ? detail::fewestCopiedKeys(problem, own, deviation, theta, forced) : std::vector<int>{};
  if (whole_shot && copied.size() < set.keys.size()) {
    KeySet greedy = std::move(set);
    const std::vector<double> greedy_dev = dev;
    const std::vector<int> greedy_added = result.added_for_crossing;
    set = KeySet{copied, std::vector<Vec2>(copied.size() * static_cast<std::size_t>(n)), std::vector<char>(copied.size(), 0)};
    result.added_for_crossing.clear();
    std::fill(removal_failed.begin(), removal_failed.end(), 0);
    for (int j = 0; j < keyCount(); ++j) lock(j, isForced(set.keys[j]) ? kPinned : kHeld);
    measure(0, frames - 1);
    settle();
    if (set.keys.size() > greedy.keys.size()) {
      set = std::move(greedy);
      dev = greedy_dev;
      result.added_for_crossing = greedy_added;
    }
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
    // Sample k: vertex k / 2 (even) or the midpoint after it (odd); the midpoints catch
    // an edge that cuts a corner while its vertices slide along the sides.
    const int samples = 2 * n;
    return detail::pairedStray(samples, [&](int k, double floor) {
      const int i = k / 2;
      const Vec2 p = shape[i];
      const Vec2 sample = k % 2 == 0 ? p : lerp(p, shape[(i + 1) % n], 0.5);
      const double o = own[static_cast<std::size_t>(f) * samples + k];
      return grids[f].distanceTo(sample, floor + o) - o;
    });
  };
  return detail::selectFittedKeys(problem, deviation, params, progress);
}

}  // namespace tutrace
