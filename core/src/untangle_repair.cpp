// Crossing repair shared by both untangling methods (see repairCrossings in untangle.h).
#include <algorithm>
#include <set>

#include "tutrace/untangle.h"

namespace tutrace {

namespace {

// Key index at the arc-length middle of the forward interval [from, from + steps] of cycle f.
int middleKey(const Polygon& cycle, int from, int steps) {
  const int n = static_cast<int>(cycle.size());
  if (steps <= 1) return from;
  double total = 0.0;
  for (int k = 0; k < steps; ++k) total += distance(cycle[(from + k) % n], cycle[(from + k + 1) % n]);
  double walked = 0.0;
  for (int k = 0; k < steps; ++k) {
    walked += distance(cycle[(from + k) % n], cycle[(from + k + 1) % n]);
    if (walked >= 0.5 * total) return (from + std::min(k + 1, steps - 1)) % n;
  }
  return (from + steps / 2) % n;
}

}  // namespace

int repairCrossings(AnimatedCycle& cycle, const TutraceComplex& complex) {
  const int frames = cycle.frame_count;
  int inserted = 0;
  for (;;) {
    const int m = cycle.vertexCount();
    if (m < 2) return inserted;
    // Chords (edge u -> u+1 of the cycle) that cross on some frame and can be split there.
    std::set<int> split;
    Polygon shape(m);
    for (int f = 0; f < frames; ++f) {
      const Polygon& kc = complex.key_cycles[f];
      const int n = static_cast<int>(kc.size());
      for (int v = 0; v < m; ++v) shape[v] = kc[cycle.at(v, f)];
      for (const Crossing& c : findProperCrossings(shape))
        for (int e : {c.edge_a, c.edge_b})
          if (((cycle.at((e + 1) % m, f) - cycle.at(e, f)) % n + n) % n >= 2) split.insert(e);
    }
    if (split.empty()) return inserted;
    std::vector<int> keys;
    keys.reserve(cycle.key_index.size() + split.size() * frames);
    for (int v = 0; v < m; ++v) {
      keys.insert(keys.end(), cycle.key_index.begin() + static_cast<std::ptrdiff_t>(v) * frames,
                  cycle.key_index.begin() + static_cast<std::ptrdiff_t>(v + 1) * frames);
      if (!split.count(v)) continue;
      for (int f = 0; f < frames; ++f) {
        const Polygon& kc = complex.key_cycles[f];
        const int n = static_cast<int>(kc.size());
        const int from = cycle.at(v, f);
        keys.push_back(middleKey(kc, from, ((cycle.at((v + 1) % m, f) - from) % n + n) % n));
      }
      ++inserted;
    }
    cycle.key_index.swap(keys);
  }
}

}  // namespace tutrace
