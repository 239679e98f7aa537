#include "tutrace/prune_spatial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "parallel.h"
#include "segment_grid.h"

namespace tutrace {

double shortcutWeight(const AnimatedPolygon& polygon, int u, int steps, double w_base) {
  const int n = polygon.vertex_count;
  // The largest squared distance, then one root: sqrt is monotone and correctly
  // rounded, so this is exactly the largest distance.
  double worst2 = 0.0;
  for (int f = 0; f < polygon.frame_count; ++f) {
    const Vec2 a = polygon.at(u, f), b = polygon.at((u + steps) % n, f);
    for (int k = 1; k < steps; ++k) worst2 = std::max(worst2, pointSegmentDistanceSquared(polygon.at((u + k) % n, f), a, b));
  }
  return w_base + std::sqrt(worst2);
}

namespace {

constexpr double kForbidden = std::numeric_limits<double>::infinity();

// Minimum-weight circuit over weight[u * max_step + (s - 1)] (shortcut u -> u+s).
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

}  // namespace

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
  // A shortcut may not cross an edge of the input on any frame (it replaces edges
  // u..u+s-1 and may touch its neighbours' endpoints only). Frames are independent.
  const std::size_t slots = static_cast<std::size_t>(n) * max_step;
  std::vector<char> crosses(static_cast<std::size_t>(frames) * slots, 0);
  detail::CountedProgress counted(progress, frames, 0.8);
  detail::parallelFor(frames, [&](int f) {
    if (progress.cancelled()) throw Cancelled{};
    const Polygon shape = polygon.frame(f);
    const detail::SegmentGrid grid(shape);
    char* flags = crosses.data() + static_cast<std::size_t>(f) * slots;
    for (int u = 0; u < n; ++u) grid.fanCrossesOutside(u, max_step, flags + static_cast<std::size_t>(u) * max_step + 1);
    counted.itemDone();
  });
  // A shortcut may not skip a forced vertex.
  std::vector<char> is_forced(n, 0);
  for (int v : params.forced)
    if (v >= 0 && v < n) is_forced[v] = 1;
  std::vector<double> weight(slots);
  detail::parallelFor(n, [&](int u) {
    for (int s = 1; s <= max_step; ++s) {
      const std::size_t slot = static_cast<std::size_t>(u) * max_step + (s - 1);
      bool forbidden = false;
      for (int k = 1; k < s && !forbidden; ++k) forbidden = is_forced[(u + k) % n];
      for (int f = 0; f < frames && !forbidden; ++f) forbidden = crosses[static_cast<std::size_t>(f) * slots + slot];
      weight[slot] = forbidden ? kForbidden : shortcutWeight(polygon, u, s, params.w_base);
    }
  });
  // Two shortcuts may still cross each other: forbid the ones involved and re-solve.
  for (;;) {
    result.kept = optimalCircuit(weight, n, max_step, &result.total_weight);
    const int m = static_cast<int>(result.kept.size());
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
