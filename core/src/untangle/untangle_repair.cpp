// Crossing repair shared by both untangling methods (see repairCrossings in untangle.h).
#include <algorithm>
#include <bit>
#include <cstdint>

#include "untangle/untangle_repair.h"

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

namespace detail {

// Marks in `split` the chords of `shape` (edges whose key interval on this frame spans
// two key edges or more: step[e] >= 2) that findProperCrossings(shape) pairs with
// some edge. Only those matter: a crossing of two single key edges splits nothing.
// A chord (a few per frame) is tested against every edge with the same predicate,
// chord first (the predicate is symmetric in the two segments, and its box test makes
// the answer independent of findProperCrossings' grid). A frame with many chords
// (over 32: a broken correspondence, not the usual few) goes to findProperCrossings.
void markCrossedChords(const Polygon& shape, const std::vector<int>& step, const std::vector<int>& chords,
                       std::vector<double>& side, std::vector<char>& split) {
  const int m = static_cast<int>(shape.size());
  if (m < 4 || chords.empty()) return;  // findProperCrossings reports nothing below 4 edges
  if (chords.size() > 32) {
    for (const Crossing& c : findProperCrossings(shape))
      for (int e : {c.edge_a, c.edge_b})
        if (step[e] >= 2) split[e] = 1;
    return;
  }
  const int padded = (m + 7) / 8 * 8;
  side.resize(padded + 1);
  for (const int e : chords) {
    const Vec2 a = shape[e], b = shape[e + 1 < m ? e + 1 : 0];
    const Vec2 ab = b - a;
    // Line side of each vertex, as segmentsCrossProperly(a, b, c, d) computes it; only
    // edges whose ends lie strictly on opposite sides can cross. Few do: blocks of
    // eight edges are skipped on their sign bits (branch-free), padded with vertex 0.
    for (int k = 0; k < m; ++k) side[k] = cross(ab, shape[k] - a);
    std::fill(side.begin() + m, side.end(), side[0]);
    for (int block = 0; block < m; block += 8) {
      std::uint64_t differ = 0;
      for (int j = block; j < block + 8; ++j)
        differ |= std::bit_cast<std::uint64_t>(side[j]) ^ std::bit_cast<std::uint64_t>(side[j + 1]);
      if ((differ >> 63) == 0) continue;
      for (int j = block; j < block + 8 && j < m; ++j) {
        if (!strictlyOpposite(side[j], side[j + 1])) continue;
        const int j1 = j + 1 < m ? j + 1 : 0;
        if (j == e || j1 == e || j == (e + 1 < m ? e + 1 : 0)) continue;  // the chord and its adjacent edges
        const Vec2 c = shape[j], d = shape[j1];
        if (!segmentsCrossProperly(a, b, c, d)) continue;
        split[e] = 1;  // a chord
        if (step[j] >= 2) split[j] = 1;
      }
    }
  }
}

}  // namespace detail

int repairCrossings(AnimatedCycle& cycle, const TutraceComplex& complex, std::vector<int>* inserted_at) {
  const int frames = cycle.frame_count;
  int inserted = 0;
  std::vector<char> added(static_cast<std::size_t>(cycle.vertexCount()), 0);  // per vertex: inserted here
  auto done = [&] {
    if (inserted_at) {
      inserted_at->clear();
      for (std::size_t v = 0; v < added.size(); ++v)
        if (added[v]) inserted_at->push_back(static_cast<int>(v));
    }
    return inserted;
  };
  for (;;) {
    const int m = cycle.vertexCount();
    if (m < 2) return done();
    // Chords (edge u -> u+1 of the cycle) that cross on some frame and can be split there.
    std::vector<char> split(m, 0);
    Polygon shape(m);
    std::vector<int> step(m), chords;
    std::vector<double> side;
    for (int f = 0; f < frames; ++f) {
      const Polygon& kc = complex.key_cycles[f];
      const int n = static_cast<int>(kc.size());
      chords.clear();
      for (int v = 0; v < m; ++v) {
        shape[v] = kc[cycle.at(v, f)];
        step[v] = ((cycle.at((v + 1) % m, f) - cycle.at(v, f)) % n + n) % n;
        if (step[v] >= 2) chords.push_back(v);
      }
      detail::markCrossedChords(shape, step, chords, side, split);
    }
    if (std::find(split.begin(), split.end(), 1) == split.end()) return done();
    std::vector<char> added_next;
    std::vector<int> keys;
    keys.reserve(cycle.key_index.size() + static_cast<std::size_t>(std::count(split.begin(), split.end(), 1)) * frames);
    for (int v = 0; v < m; ++v) {
      keys.insert(keys.end(), cycle.key_index.begin() + static_cast<std::ptrdiff_t>(v) * frames,
                  cycle.key_index.begin() + static_cast<std::ptrdiff_t>(v + 1) * frames);
      added_next.push_back(added[static_cast<std::size_t>(v)]);
      if (!split[v]) continue;
      added_next.push_back(1);
      for (int f = 0; f < frames; ++f) {
        const Polygon& kc = complex.key_cycles[f];
        const int n = static_cast<int>(kc.size());
        const int from = cycle.at(v, f);
        keys.push_back(middleKey(kc, from, ((cycle.at((v + 1) % m, f) - from) % n + n) % n));
      }
      ++inserted;
    }
    cycle.key_index.swap(keys);
    added.swap(added_next);
  }
}

}  // namespace tutrace
