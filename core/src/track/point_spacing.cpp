#include "track/point_spacing.h"

#include <algorithm>
#include <cmath>

namespace tutrace::detail {

namespace {

// The point at arc length s along the polyline q (arc: its cumulative lengths).
Vec2 pointAlong(const std::vector<Vec2>& q, const std::vector<double>& arc, double s) {
  std::size_t k = static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  k = std::clamp<std::size_t>(k, 1, q.size() - 1);
  const double length = arc[k] - arc[k - 1];
  const double t = length > 0.0 ? std::clamp((s - arc[k - 1]) / length, 0.0, 1.0) : 0.0;
  return q[k - 1] + t * (q[k] - q[k - 1]);
}

// Places `count` vertices along the outline from arc length `from`, each at least
// `step` along it and `min_gap` in a straight line after the one before (across a sharp
// corner the straight line is the shorter); returns the arc length of each.
std::vector<double> placeAlong(const std::vector<Vec2>& q, const std::vector<double>& arc, double from, int count,
                               double step, double min_gap) {
  constexpr double kWalkPx = 0.05;  // how finely the walk past a corner looks
  std::vector<double> at{from};
  Vec2 previous = pointAlong(q, arc, from);
  while (static_cast<int>(at.size()) < count) {
    double s = at.back() + step;
    while (s < arc.back() && norm(pointAlong(q, arc, s) - previous) < min_gap) s += kWalkPx;
    at.push_back(s);
    previous = pointAlong(q, arc, s);
  }
  return at;
}

// The least-squares non-decreasing fit of `values` (pool adjacent violators), as
// (mean, count) blocks in order.
std::vector<std::pair<double, int>> poolAdjacentViolators(const std::vector<double>& values) {
  std::vector<std::pair<double, int>> blocks;  // (sum, count) while pooling
  for (double v : values) {
    blocks.push_back({v, 1});
    while (blocks.size() > 1) {
      auto& [sum_a, count_a] = blocks[blocks.size() - 2];
      const auto [sum_b, count_b] = blocks.back();
      if (sum_a / count_a <= sum_b / count_b) break;
      sum_a += sum_b, count_a += count_b;
      blocks.pop_back();
    }
  }
  for (auto& [sum, count] : blocks) sum /= count;
  return blocks;
}

// One pass: the blocks of vertices that must move, found at the narrowest step that
// lets them apart, move; a block that no step lets apart stays. Returns whether any
// vertex moved.
bool spreadOnce(Polygon& frame, double min_gap) {
  const int n = static_cast<int>(frame.size());
  auto at = [&](int i) { return frame[static_cast<std::size_t>(((i % n) + n) % n)]; };
  int cut = 0;  // the vertex after the widest gap, in whose middle the cycle is opened
  double widest = -1.0;
  bool stacked = false;
  for (int i = 0; i < n; ++i) {
    const double gap = norm(at(i + 1) - at(i));
    stacked = stacked || gap < min_gap;
    if (gap > widest) widest = gap, cut = (i + 1) % n;
  }
  if (!stacked) return false;
  // The outline from the middle of the widest gap round to it again, and each vertex's
  // place along it (vertex cut + r at arc[r + 1]).
  const Vec2 middle = 0.5 * (at(cut - 1) + at(cut));
  std::vector<Vec2> outline{middle};
  std::vector<double> arc{0.0};
  for (int r = 0; r <= n; ++r) {
    outline.push_back(r < n ? at(cut + r) : middle);
    arc.push_back(arc.back() + norm(outline.back() - outline[outline.size() - 2]));
  }
  const double perimeter = arc.back();
  Polygon spread(frame);
  std::vector<char> settled(n, 0);  // moved by an accepted block: fixed from then on
  auto gapOk = [&](int i) { return norm(spread[static_cast<std::size_t>((i + 1) % n)] - spread[static_cast<std::size_t>(i)]) >= min_gap; };
  bool any = false;
  // A block that lands too close to a neighbour outside it tries wider steps, then
  // shifts by half a step.
  for (double step = min_gap; step <= 2.0 * min_gap; step *= 1.25) {
    if (n * step > perimeter) break;
    std::vector<double> slack(n);
    for (int r = 0; r < n; ++r) slack[r] = arc[static_cast<std::size_t>(r) + 1] - r * step;
    // Lays vertices [begin, end) of the opened cycle along the outline about `centre`;
    // false (and nothing moved) when they land too close to a neighbour.
    auto tryBlock = [&](int begin, int end, double centre) {
      for (int r = begin; r < end; ++r)
        if (settled[(cut + r) % n]) return false;
      const int count = end - begin;
      const std::vector<double> trial = placeAlong(outline, arc, centre, count, step, min_gap);
      const double span = trial.back() - trial.front();
      for (double shift : {0.0, 0.5 * step, -0.5 * step}) {
        // A block at either end of the opened cycle stays within it.
        const double lo = std::clamp(centre - 0.5 * span + shift, 0.0, std::max(0.0, perimeter - span));
        const std::vector<double> placed = placeAlong(outline, arc, lo, count, step, min_gap);
        if (placed.back() > perimeter) continue;
        for (int r = begin; r < end; ++r)
          spread[static_cast<std::size_t>((cut + r) % n)] = pointAlong(outline, arc, placed[static_cast<std::size_t>(r - begin)]);
        bool apart = true;
        for (int r = begin - 1; r < end && apart; ++r) apart = gapOk(((cut + r) % n + n) % n);
        if (apart) {
          for (int r = begin; r < end; ++r) settled[(cut + r) % n] = 1;
          return true;
        }
        for (int r = begin; r < end; ++r) spread[static_cast<std::size_t>((cut + r) % n)] = at(cut + r);
      }
      return false;
    };
    int first = 0;
    for (const auto& [mean, count] : poolAdjacentViolators(slack)) {
      const int begin = first;
      first += count;
      if (count == 1) continue;  // had room: stays exactly where it was
      if (tryBlock(begin, first, mean + 0.5 * (begin + first - 1) * step)) {
        any = true;
        continue;
      }
      // Hemmed in by its neighbours: the block takes them along, more each time.
      for (int grow = 1; grow <= 8; grow *= 2) {
        const int from = std::max(0, begin - grow), to = std::min(n, first + grow);
        double centre = 0.0;
        for (int r = from; r < to; ++r) centre += arc[static_cast<std::size_t>(r) + 1];
        if (tryBlock(from, to, centre / (to - from))) {
          any = true;
          break;
        }
      }
    }
    bool done = true;
    for (int i = 0; i < n && done; ++i) done = gapOk(i);
    if (done) break;
  }
  if (any) frame = spread;
  return any;
}

}  // namespace

bool spreadStackedPoints(Polygon& frame, double min_gap) {
  if (frame.size() < 3) return false;
  // A block moved in one pass leaves room that lets a stuck neighbour apart in the next.
  constexpr int kPasses = 4;
  Polygon spread = frame;
  bool moved = false;
  for (int pass = 0; pass < kPasses && spreadOnce(spread, min_gap); ++pass) moved = true;
  if (!moved || !isSimple(spread)) return false;
  frame = spread;
  return true;
}

}  // namespace tutrace::detail
