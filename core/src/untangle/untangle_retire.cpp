// Retirement of redundant animated vertices (the end of sequential untangling): a
// vertex within the tolerance of its neighbours' chord on every frame adds no shape.
#include "untangle/untangle_retire.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>
#include <vector>

namespace tutrace::detail {

int retireRedundant(AnimatedCycle& cycle, const TutraceComplex& complex, double tolerance, AnimatedCycle* retired_out) {
  const int frames = cycle.frame_count;
  const int count = cycle.vertexCount();
  if (count <= 3 || tolerance < 0.0) return 0;
  std::vector<int> prev(count), next(count), version(count, 0);
  for (int v = 0; v < count; ++v) { prev[v] = (v + count - 1) % count; next[v] = (v + 1) % count; }
  std::vector<char> alive(count, 1);
  auto deviation = [&](int v) {
    double worst = 0.0;
    for (int f = 0; f < frames && worst <= tolerance; ++f) {
      const Polygon& kc = complex.key_cycles[f];
      worst = std::max(worst, pointSegmentDistance(kc[cycle.at(v, f)], kc[cycle.at(prev[v], f)], kc[cycle.at(next[v], f)]));
    }
    return worst;
  };
  using Entry = std::tuple<double, int, int>;  // deviation, vertex, version
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  for (int v = 0; v < count; ++v)
    if (const double d = deviation(v); d <= tolerance) heap.emplace(d, v, 0);
  int alive_count = count, retired = 0;
  while (!heap.empty() && alive_count > 3) {
    auto [d, v, ver] = heap.top();
    heap.pop();
    if (!alive[v] || ver != version[v]) continue;
    alive[v] = 0;
    --alive_count;
    ++retired;
    next[prev[v]] = next[v];
    prev[next[v]] = prev[v];
    for (int u : {prev[v], next[v]}) {
      ++version[u];
      if (const double du = deviation(u); du <= tolerance) heap.emplace(du, u, version[u]);
    }
  }
  std::vector<int> kept, gone;
  for (int v = 0; v < count; ++v) {
    std::vector<int>& to = alive[v] ? kept : gone;
    to.insert(to.end(), cycle.key_index.begin() + static_cast<std::ptrdiff_t>(v) * frames,
              cycle.key_index.begin() + static_cast<std::ptrdiff_t>(v + 1) * frames);
  }
  cycle.key_index.swap(kept);
  if (retired_out) {
    retired_out->frame_count = frames;
    retired_out->key_index.swap(gone);
  }
  return retired;
}

}  // namespace tutrace::detail
