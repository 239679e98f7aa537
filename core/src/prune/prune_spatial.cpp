#include "tutrace/prune_spatial.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "support/parallel.h"
#include "prune/prune_spatial_circuit.h"
#include "support/segment_grid.h"

namespace tutrace {

namespace {

// The largest squared distance, over all frames, of vertices u+1..u+steps-1 to the
// segment from u to u+steps; once it exceeds `cap2`, any value above cap2.
double worstDeviation2(const AnimatedPolygon& polygon, int u, int steps, double cap2) {
  const int n = polygon.vertex_count;
  double worst2 = 0.0;
  for (int f = 0; f < polygon.frame_count && !(worst2 > cap2); ++f) {
    const Vec2 a = polygon.at(u, f), b = polygon.at((u + steps) % n, f);
    for (int k = 1; k < steps; ++k) worst2 = std::max(worst2, pointSegmentDistanceSquared(polygon.at((u + k) % n, f), a, b));
  }
  return worst2;
}

}  // namespace

double shortcutWeight(const AnimatedPolygon& polygon, int u, int steps, double w_base) {
  // The largest squared distance, then one root: sqrt is monotone and correctly
  // rounded, so this is exactly the largest distance.
  return w_base + std::sqrt(worstDeviation2(polygon, u, steps, std::numeric_limits<double>::infinity()));
}

namespace {

constexpr double kForbidden = std::numeric_limits<double>::infinity();

}  // namespace

namespace detail {

std::vector<int> optimalCircuit(const std::vector<double>& weight, int n, int max_step, double* r_total) {
  double best_total = kForbidden;
  std::vector<int> best;
  std::vector<double> cost(n + 1);
  std::vector<int> from(n + 1);
  for (int start = 0; start < std::min(max_step, n); ++start) {
    std::fill(cost.begin(), cost.end(), kForbidden);
    cost[0] = 0.0;
    for (int i = 1; i <= n; ++i) {
      for (int s = 1; s <= std::min(max_step, i); ++s) {
        const int u = (start + i - s) % n;
        const double c = cost[i - s] + weight[static_cast<std::size_t>(u) * max_step + (s - 1)];
        if (c < cost[i]) { cost[i] = c; from[i] = i - s; }
      }
    }
    if (cost[n] < best_total) {
      best_total = cost[n];
      best.clear();
      for (int i = n; i > 0; i = from[i]) best.push_back((start + from[i]) % n);
      std::reverse(best.begin(), best.end());
    }
  }
  *r_total = best_total;
  if (!best.empty()) std::rotate(best.begin(), std::min_element(best.begin(), best.end()), best.end());
  return best;
}

}  // namespace detail

SpatialPruneResult pruneSpatial(const AnimatedPolygon& polygon, const SpatialPruneParams& params,
                                const Progress& progress) {
  const int n = polygon.vertex_count;
  const int frames = polygon.frame_count;
  SpatialPruneResult result;
  // A circuit must keep at least 3 vertices: with steps below n/2 it does.
  const int max_step = std::max(1, std::min(params.l_max, (n + 1) / 2 - 1));
  if (n <= 3 || max_step <= 1) {
    for (int v = 0; v < n; ++v) result.kept.push_back(v);
    result.polygon = polygon;
    result.total_weight = params.w_base * n;
    return result;
  }
  const std::size_t slots = static_cast<std::size_t>(n) * max_step;
  // A shortcut may not skip a forced vertex.
  std::vector<char> is_forced(n, 0);
  for (int v : params.forced)
    if (v >= 0 && v < n) is_forced[v] = 1;
  // Weights first. A shortcut u -> u+s heavier than the s single edges it replaces
  // (w_base each, never forbidden) can never be taken by optimalCircuit: it relaxes
  // s = 1 first, and reaching u+s through those edges already costs less, by a margin
  // (relative, and absolute for sums of up to n + s weights) far above the sums'
  // rounding. Such a shortcut is forbidden outright, which changes no circuit, so
  // neither its exact weight nor its crossing tests are needed.
  const double w_base = params.w_base;
  std::vector<double> weight(slots);
  detail::parallelFor(n, [&](int u) {
    for (int s = 1; s <= max_step; ++s) {
      const std::size_t slot = static_cast<std::size_t>(u) * max_step + (s - 1);
      bool forbidden = false;
      for (int k = 1; k < s && !forbidden; ++k) forbidden = is_forced[(u + k) % n];
      // No cut for a negative or tiny w_base (below 1e-100 the square of the limit would
      // lose its precision to underflow).
      const double limit = w_base == 0.0 || w_base >= 1e-100 ? (s - 1) * w_base + 1e-9 * (n + s) * s * w_base
                                                             : std::numeric_limits<double>::infinity();
      const double cap2 = limit * limit * (1.0 + 1e-6);
      const double worst2 = forbidden ? 0.0 : worstDeviation2(polygon, u, s, cap2);
      weight[slot] = forbidden || worst2 > cap2 ? kForbidden : w_base + std::sqrt(worst2);
    }
  });
  // A shortcut may not cross an edge of the input on any frame (it replaces edges
  // u..u+s-1 and may touch its neighbours' endpoints only). Frames are independent;
  // each tests only the shortcuts still open (allowed so far, s > 1) and closes those it
  // finds crossing. Frames run at once may test one another's just-closed shortcut: the
  // same answer, so the result does not depend on their order. Often no shortcut is
  // open at all (over many frames almost every one is too heavy), and then no frame
  // needs a grid.
  std::vector<char> open(slots, 0);
  for (std::size_t slot = 0; slot < slots; ++slot) open[slot] = slot % max_step != 0 && weight[slot] != kForbidden;
  const bool any_open = std::find(open.begin(), open.end(), 1) != open.end();
  detail::CountedProgress counted(progress, frames, 0.8);
  detail::parallelFor(any_open ? frames : 0, [&](int f) {
    if (progress.cancelled()) throw Cancelled{};
    const Polygon shape = polygon.frame(f);
    const detail::SegmentGrid grid(shape);
    // Per chord u -> u+s, s >= 2: closed (before the test, or by it). Closing a chord
    // that was closed already changes nothing.
    std::vector<char> fan(max_step - 1);
    for (int u = 0; u < n; ++u) {
      char* open_u = open.data() + static_cast<std::size_t>(u) * max_step + 1;
      int last = 0;  // the longest open chord's step
      for (int s = 2; s <= max_step; ++s) {
        fan[s - 2] = !std::atomic_ref<char>(open_u[s - 2]).load(std::memory_order_relaxed);
        if (!fan[s - 2]) last = s;
      }
      if (last == 0) continue;
      grid.fanCrossesOutside(u, last, fan.data());
      for (int s = 2; s <= last; ++s)
        if (fan[s - 2]) std::atomic_ref<char>(open_u[s - 2]).store(0, std::memory_order_relaxed);
    }
    counted.itemDone();
  });
  for (std::size_t slot = 0; slot < slots; ++slot)
    if (slot % max_step != 0 && !open[slot]) weight[slot] = kForbidden;
  // Two shortcuts may still cross each other: forbid the ones involved and re-solve.
  for (;;) {
    result.kept = detail::optimalCircuit(weight, n, max_step, &result.total_weight);
    const int m = static_cast<int>(result.kept.size());
    // Only crossings of shortcuts matter: a circuit of single edges has none.
    bool has_shortcut = false;
    for (int k = 0; k < m && !has_shortcut; ++k) has_shortcut = ((result.kept[(k + 1) % m] - result.kept[k]) % n + n) % n > 1;
    if (!has_shortcut) break;
    // Kept-list positions whose outgoing edge is a crossing shortcut, per frame, then merged.
    std::vector<std::vector<int>> frame_offenders(frames);
    detail::parallelFor(frames, [&](int f) {
      Polygon frame_shape(m);
      for (int k = 0; k < m; ++k) frame_shape[k] = polygon.at(result.kept[k], f);
      for (const Crossing& c : findProperCrossings(frame_shape)) {
        for (int e : {c.edge_a, c.edge_b}) {
          const int steps = ((result.kept[(e + 1) % m] - result.kept[e]) % n + n) % n;
          if (steps > 1) frame_offenders[f].push_back(e);
        }
      }
    });
    std::set<int> offenders;
    for (const std::vector<int>& o : frame_offenders) offenders.insert(o.begin(), o.end());
    if (offenders.empty()) break;
    for (int e : offenders) {
      const int u = result.kept[e];
      const int steps = ((result.kept[(e + 1) % m] - u) % n + n) % n;
      weight[static_cast<std::size_t>(u) * max_step + (steps - 1)] = kForbidden;
      ++result.forbidden_for_crossing;
    }
  }
  result.polygon.vertex_count = static_cast<int>(result.kept.size());
  result.polygon.frame_count = frames;
  result.polygon.points.reserve(result.kept.size() * frames);
  for (int f = 0; f < frames; ++f)
    for (int v : result.kept) result.polygon.points.push_back(polygon.at(v, f));
  progress.report(1.0);
  return result;
}

}  // namespace tutrace
