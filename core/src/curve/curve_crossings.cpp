#include "curve/curve_crossings.h"

#include <algorithm>
#include <cmath>

#include "support/uniform_grid.h"

namespace tutrace::detail {

namespace {

// The outline's flatness (AnimatedShape::outline): a check at any other would miss
// what it draws, or see what it does not.
constexpr double kDrawnFlatness = 0.02;
// Curved pieces nearer than this to a non-adjacent piece touch it: drawn with other
// rounding (another host, single precision) they may cross. Far above the rounding of
// pixel coordinates in double precision, far below anything a mask resolves.
constexpr double kContactPx = 1e-3;

double segmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segmentsCrossProperly(a, b, c, d)) return 0.0;
  return std::sqrt(std::min({pointSegmentDistanceSquared(a, c, d), pointSegmentDistanceSquared(b, c, d),
                             pointSegmentDistanceSquared(c, a, b), pointSegmentDistanceSquared(d, a, b)}));
}

// Calls cross(i, j) for the pairs of non-adjacent edges of `flat` that cross properly
// (as findProperCrossings reports them), and touch(i, j) for those within kContactPx
// of each other of which one at least is `curved`, each pair once or more. For
// touching, edges joined through a run of zero-length ones (stacked anchors) count as
// adjacent: they share their point. One grid over the edges of positive length finds
// both: a zero-length edge crosses nothing.
template <class Cross, class Touch>
void forEachCrossingOrContact(const Polygon& flat, const std::vector<char>& curved, Cross&& cross, Touch&& touch) {
  // The edges of positive length, each by its index in `flat`.
  std::vector<int> edges;
  const int count = static_cast<int>(flat.size());
  for (int e = 0; e < count; ++e)
    if (!(flat[e] == flat[(e + 1) % count])) edges.push_back(e);
  const int n = static_cast<int>(edges.size());
  if (n < 2) return;
  const bool crossings = count >= 4, contacts = n >= 4;  // below, neither query reports anything
  const Box box = boundingBox(flat);
  double length = 0.0;
  for (int e : edges) length += distance(flat[e], flat[(e + 1) % count]);
  const double width = box.max_x - box.min_x, height = box.max_y - box.min_y;
  const double span = std::max(width, height);
  const GridLayout grid(box.min_x - kContactPx, box.min_y - kContactPx, box.max_x + kContactPx, box.max_y + kContactPx,
                        // no smaller than the reach, or a collapsed candidate's edges would each
                        // cover millions of cells; nor than gives some 8 cells an edge, mostly
                        // empty ones where the curve is flattened into short edges (any grid
                        // finds the same pairs)
                        std::max({2.0 * length / n, span / 1024.0, kContactPx, std::sqrt(width * height / (8.0 * n))}));
  const Vec2 reach{kContactPx, kContactPx};
  auto cellsOf = [&](int k, auto&& add) {
    const Vec2 a = flat[edges[k]], b = flat[(edges[k] + 1) % count];
    const Vec2 lo{std::min(a.x, b.x), std::min(a.y, b.y)}, hi{std::max(a.x, b.x), std::max(a.y, b.y)};
    grid.anyCellUnder(lo - reach, hi + reach, [&](int cell) {
      add(static_cast<std::size_t>(cell));
      return false;
    });
  };
  CellBuckets cells;
  cells.fill(grid.cellCount(), n, cellsOf);
  // Edges whose boxes are farther apart than this cannot be within kContactPx, however
  // their distance rounds.
  constexpr double kApart = 2.0 * kContactPx;
  const std::size_t cell_count = grid.cellCount();
  for (std::size_t c = 0; c < cell_count; ++c)
    for (int u = cells.start[c], last = cells.start[c + 1]; u < last; ++u)
      for (int v = u + 1; v < last; ++v) {
        const int i = cells.items[static_cast<std::size_t>(u)], j = cells.items[static_cast<std::size_t>(v)];
        const int e = edges[i], f = edges[j];
        const Vec2 a = flat[e], b = flat[(e + 1) % count], p = flat[f], q = flat[(f + 1) % count];
        // Most pairs sharing a cell are neighbours along the curve whose boxes are
        // apart: they neither cross (segmentsCrossProperly wants the boxes to meet)
        // nor touch.
        if (std::min(p.x, q.x) - std::max(a.x, b.x) > kApart || std::min(a.x, b.x) - std::max(p.x, q.x) > kApart ||
            std::min(p.y, q.y) - std::max(a.y, b.y) > kApart || std::min(a.y, b.y) - std::max(p.y, q.y) > kApart)
          continue;
        if (crossings && f != e + 1 && !(e == 0 && f == count - 1) && segmentsCrossProperly(a, b, p, q)) cross(e, f);
        if (!contacts || j == i + 1 || (i == 0 && j == n - 1)) continue;
        if (!curved[e] && !curved[f]) continue;
        if (segmentDistance(a, b, p, q) < kContactPx) touch(e, f);
      }
}

// Farther than any frame is wide (px).
constexpr double kFarthestControl = 1e6;

}  // namespace

std::vector<int> crossingSegments(const Polygon& controls) {
  const int m = static_cast<int>(controls.size() / 3);
  std::vector<int> segments;
  // A candidate key far off any frame (a least-squares fit through a near-singular
  // transform) counts as crossing everywhere: flattened, its loops would cross each
  // other millions of times.
  const bool absurd = std::any_of(controls.begin(), controls.end(), [](Vec2 p) {
    return !(std::abs(p.x) <= kFarthestControl && std::abs(p.y) <= kFarthestControl);
  });
  if (absurd) {
    for (int i = 0; i < m; ++i) segments.push_back(i);
    return segments;
  }
  for (const Crossing& c : findProperCrossings(controls))
    for (int edge : {c.edge_a, c.edge_b}) segments.push_back(edge % 3 == 0 ? (edge / 3 + m - 1) % m : edge / 3);
  Polygon flat;
  std::vector<int> segment_of;  // of each flattened edge
  std::vector<char> curved;     // the edge's segment has handles
  const int count = 3 * m;
  for (int i = 0; i < m; ++i) {
    const Vec2 p0 = controls[3 * i + 1], p1 = controls[3 * i + 2];
    const Vec2 p2 = controls[(3 * i + 3) % count], p3 = controls[(3 * i + 4) % count];
    appendFlattenedSegment(p0, p1, p2, p3, kDrawnFlatness, flat);
    segment_of.resize(flat.size(), i);
    curved.resize(flat.size(), !(p1 == p0 && p2 == p3));
  }
  forEachCrossingOrContact(
      flat, curved,
      [&](int e, int f) {
        for (int edge : {e, f}) segments.push_back(segment_of[edge]);
      },
      [&](int e, int f) {
        for (int edge : {e, f})
          if (curved[edge]) segments.push_back(segment_of[edge]);
      });
  std::sort(segments.begin(), segments.end());
  segments.erase(std::unique(segments.begin(), segments.end()), segments.end());
  return segments;
}

}  // namespace tutrace::detail
