#include "track/boundary_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tutrace::detail {

namespace {
constexpr int kCandidatesPerSide = 4;
constexpr long kFineReach = 2;  // boundary points either side of the carried position
constexpr double kTrustPx = 4.0;  // distance off the boundary at which a carried position's pull falls to 1/e
}  // namespace

void ChordCost::assign(const Polygon& boundary) {
  m_ = static_cast<int>(boundary.size());
  origin_ = {0.0, 0.0};
  for (Vec2 p : boundary) origin_ = origin_ + p;
  if (m_ > 0) origin_ = (1.0 / m_) * origin_;
  points_.clear();
  for (Vec2 p : boundary) points_.push_back(p - origin_);
  const std::size_t total = 2 * static_cast<std::size_t>(m_) + 1;
  sums_.resize(total);
  sums_[0] = {0, 0, 0, 0, 0};
  for (std::size_t k = 0; k + 1 < total; ++k) {
    const Vec2 p = points_[k < static_cast<std::size_t>(m_) ? k : k - static_cast<std::size_t>(m_)];
    const Sums& s = sums_[k];
    sums_[k + 1] = {s.x + p.x, s.y + p.y, s.xx + p.x * p.x, s.xy + p.x * p.y, s.yy + p.y * p.y};
  }
}

// Candidates stay within a turn or two of [0, m): a few adds beat two divisions in
// the dynamic programme's inner loop.
long ChordCost::wrap(long k) const {
  const long m = m_;
  while (k < 0) k += m;
  while (k >= m) k -= m;
  return k;
}

Vec2 ChordCost::point(long k) const { return points_[static_cast<std::size_t>(wrap(k))] + origin_; }

double ChordCost::cost(long u, long v) const {
  if (v - u < 2) return 0.0;
  const long base = wrap(u);
  const std::size_t lo = static_cast<std::size_t>(base + 1), hi = static_cast<std::size_t>(base + (v - u));  // [lo, hi)
  const double count = static_cast<double>(hi - lo);
  const Vec2 a = points_[static_cast<std::size_t>(base)], b = points_[static_cast<std::size_t>(wrap(v))];
  const Vec2 d = b - a;
  const double length = norm(d);
  const Sums &top = sums_[hi], &bottom = sums_[lo];
  const double sx = top.x - bottom.x, sy = top.y - bottom.y;
  const double sxx = top.xx - bottom.xx, sxy = top.xy - bottom.xy, syy = top.yy - bottom.yy;
  // Scatter about a: sum (p - a)(p - a)^T.
  const double cxx = sxx - 2.0 * a.x * sx + count * a.x * a.x;
  const double cxy = sxy - a.x * sy - a.y * sx + count * a.x * a.y;
  const double cyy = syy - 2.0 * a.y * sy + count * a.y * a.y;
  if (!(length > 0.0)) return std::max(0.0, cxx + cyy);  // a closed loop: distances to the point
  const double nx = -d.y / length, ny = d.x / length;
  return std::max(0.0, nx * nx * cxx + 2.0 * nx * ny * cxy + ny * ny * cyy);
}

double chordStray(const Polygon& boundary, long u, long v) {
  const long m = static_cast<long>(boundary.size());
  if (m == 0 || v - u < 2) return 0.0;
  auto at = [&](long k) { return boundary[static_cast<std::size_t>(((k % m) + m) % m)]; };
  const Vec2 a = at(u), b = at(v);
  double worst = 0.0;
  for (long k = u + 1; k < v && k - u < m; ++k) worst = std::max(worst, pointSegmentDistanceSquared(at(k), a, b));
  return std::sqrt(worst);
}

// Where the candidates left several vertices on one boundary point, moves them apart
// onto consecutive points, in order, as little as possible: the least-squares
// non-decreasing fit of t_i = k_i - i (pool adjacent violators), cut where the cycle
// has its widest gap; k_i = i + round(t_i) then rises strictly.
void spreadSharedPoints(std::vector<long>& placed, long m) {
  const int n = static_cast<int>(placed.size());
  int cut = 0;
  long widest = -1;
  for (int i = 0; i < n; ++i) {
    const long next = i + 1 < n ? placed[i + 1] : placed[0] + m;
    if (next - placed[i] > widest) widest = next - placed[i], cut = (i + 1) % n;
  }
  std::vector<long> k(n);
  for (int i = 0; i < n; ++i) k[i] = placed[(cut + i) % n] + ((cut + i) >= n ? m : 0);
  struct Block {
    double sum;
    int count;
  };
  std::vector<Block> blocks;
  for (int i = 0; i < n; ++i) {
    blocks.push_back({static_cast<double>(k[i] - i), 1});
    while (blocks.size() > 1 && blocks[blocks.size() - 2].sum / blocks[blocks.size() - 2].count >
                                    blocks.back().sum / blocks.back().count) {
      blocks[blocks.size() - 2].sum += blocks.back().sum;
      blocks[blocks.size() - 2].count += blocks.back().count;
      blocks.pop_back();
    }
  }
  std::vector<long> spread;
  for (const Block& b : blocks)
    for (int j = 0; j < b.count; ++j)
      spread.push_back(static_cast<long>(spread.size()) + std::lround(b.sum / b.count));
  if (spread.back() >= spread.front() + m) return;  // no room on this boundary: keep them
  for (int i = 0; i < n; ++i) placed[(cut + i) % n] = spread[i] - ((cut + i) >= n ? m : 0);
}

std::vector<long> placeOnBoundary(const ChordCost& chords, std::vector<long> anchors, const std::vector<long>* centres,
                                  int window, const Vec2* predictions, double material_weight,
                                  const std::vector<char>* released) {
  const int n = static_cast<int>(anchors.size());
  const long m = chords.size();
  if (n == 0 || m < 3) return anchors;
  for (int i = 1; i < n; ++i) anchors[i] = std::max(anchors[i], anchors[i - 1]);
  for (int i = 0; i < n; ++i) anchors[i] = std::min(anchors[i], anchors[0] + m - 1);
  // Each vertex's candidates: the boundary points within `window` of its untangled
  // position and of its carried centre, every `stride` points, and every point within
  // kFineReach of the centre (a vertex with nothing anchoring it must be able to stay
  // exactly on its point of the object; re-placement refines the rest afterwards).
  const int stride = std::max(1, (window + kCandidatesPerSide - 1) / kCandidatesPerSide);
  std::vector<long> candidates;
  std::vector<int> first(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    for (long k = anchors[i] - window; k <= anchors[i] + window; k += stride) candidates.push_back(k);
    if (centres) {
      const long c = (*centres)[i];
      for (long k = c - window; k <= c + window; k += stride) candidates.push_back(k);
      for (long k = c - kFineReach; k <= c + kFineReach; ++k) candidates.push_back(k);
    }
    std::sort(candidates.begin() + first[i], candidates.end());
    candidates.erase(std::unique(candidates.begin() + first[i], candidates.end()), candidates.end());
    first[i + 1] = static_cast<int>(candidates.size());
  }
  // A carried position off the boundary is a poor guess (that part moved otherwise than
  // the whole): its pull fades with its distance to the nearest candidate.
  std::vector<double> pull(n, material_weight);
  if (predictions)
    for (int i = 0; i < n; ++i) {
      double nearest2 = 1e300;
      for (int c = first[i]; c < first[i + 1]; ++c)
        nearest2 = std::min(nearest2, squaredNorm(chords.point(candidates[c]) - predictions[i]));
      pull[i] = released && (*released)[i] ? 0.0 : material_weight * std::exp(-nearest2 / (kTrustPx * kTrustPx));
    }
  auto unary = [&](int i, long k) {
    return predictions ? pull[i] * squaredNorm(chords.point(k) - predictions[i]) : 0.0;
  };
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<double> cost(candidates.size());
  std::vector<int> from(candidates.size(), -1);
  // Each chord from a candidate of vertex i - 1 to one of vertex i, kept the first time a
  // pass needs it: every pass (up to four) asks again for most. NaN until then (a chord
  // costs a number, zero or more). Kept per thread: a fresh one a frame would page in.
  thread_local std::vector<double> chord_costs;
  std::vector<int> chord_base(candidates.size(), 0);
  {
    std::size_t pairs = 0;
    for (int i = 1; i < n; ++i)
      for (int c = first[i]; c < first[i + 1]; ++c)
        chord_base[c] = static_cast<int>(pairs), pairs += static_cast<std::size_t>(first[i] - first[i - 1]);
    chord_costs.assign(pairs, std::numeric_limits<double>::quiet_NaN());
  }
  // Consecutive vertices stand on distinct boundary points when there are enough: two
  // on one point look like a single point to an artist and cannot be pulled apart.
  long gap = m >= 2L * n ? 1 : 0;
  // One pass along the chain 0..n-1, vertex 0 free or fixed at `fixed_first`.
  auto pass = [&](bool fixed, long fixed_first) {
    for (int c = first[0]; c < first[1]; ++c)
      cost[c] = fixed && candidates[c] != fixed_first ? kInfinity : unary(0, candidates[c]);
    for (int i = 1; i < n; ++i) {
      for (int c = first[i]; c < first[i + 1]; ++c) {
        const long k = candidates[c];
        double best = kInfinity;
        int best_from = -1;
        // The nearest candidates first: their chords are cheap, so the paths they give
        // bound the rest early. A chord costs nothing or more, so a path dearer already
        // cannot win; of equal ones the first candidate does.
        for (int p = first[i] - 1; p >= first[i - 1]; --p) {
          const long q = candidates[p];
          if (cost[p] == kInfinity || cost[p] > best || q > k - gap || k - q >= m) continue;
          double& chord = chord_costs[static_cast<std::size_t>(chord_base[c] + (p - first[i - 1]))];
          if (std::isnan(chord)) chord = chords.cost(q, k);
          const double total = cost[p] + chord;
          if (total < best || (total == best && total != kInfinity)) best = total, best_from = p;
        }
        cost[c] = best == kInfinity ? kInfinity : best + unary(i, k);
        from[c] = best_from;
      }
    }
  };
  auto backtrack = [&](int last) {
    std::vector<long> placed(n);
    for (int i = n - 1, c = last; i >= 0; --i) {
      placed[i] = candidates[c];
      if (i > 0) c = from[c];
    }
    return placed;
  };
  // First the open chain, to choose vertex 0; then the cycle closed through it.
  pass(false, 0);
  int last = -1;
  double best = kInfinity;
  const auto chooseLast = [&] {
    for (int c = first[n - 1]; c < first[n]; ++c)
      if (cost[c] < best) best = cost[c], last = c;
  };
  chooseLast();
  if (last < 0 && gap > 0) {  // the candidates leave no room for distinct points: allow sharing
    gap = 0;
    pass(false, 0);
    chooseLast();
  }
  if (last < 0) return anchors;
  const long start = backtrack(last)[0];
  const auto close = [&] {
    pass(true, start);
    last = -1;
    best = kInfinity;
    for (int c = first[n - 1]; c < first[n]; ++c) {
      const long k = candidates[c];
      if (cost[c] == kInfinity || k > start + m - gap) continue;
      const double total = cost[c] + chords.cost(k, start + m);
      if (total < best) best = total, last = c;
    }
  };
  close();
  if (last < 0 && gap > 0) {
    gap = 0;
    close();
  }
  if (last < 0) return anchors;
  std::vector<long> placed = backtrack(last);
  if (gap == 0 && m >= 2L * n) spreadSharedPoints(placed, m);
  return placed;
}

}  // namespace tutrace::detail
