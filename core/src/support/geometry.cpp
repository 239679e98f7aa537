#include "tutrace/geometry.h"

#include <algorithm>
#include <cstdint>

#include "support/simd.h"
#include "support/uniform_grid.h"

namespace tutrace {

// The closing edge outside the loops: no modulo per vertex, same terms in the same order.
double signedArea(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) sum += cross(polygon[i], polygon[i + 1]);
  sum += cross(polygon[n - 1], polygon[0]);
  return 0.5 * sum;
}

double perimeter(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) sum += distance(polygon[i], polygon[i + 1]);
  sum += distance(polygon[n - 1], polygon[0]);
  return sum;
}

// Min and max are exact, so for finite coordinates any order gives the same box: two
// accumulators and, with SSE2, x and y in one register, instead of four chains of
// dependent scalar min/max. (With a NaN the SSE2 and scalar paths may differ.)
Box boundingBox(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  Box box;
  if (n == 0) return box;
#if TUTRACE_SSE2
  __m128d lo0 = _mm_loadu_pd(&polygon[0].x), hi0 = lo0, lo1 = lo0, hi1 = lo0;
  std::size_t i = 1;
  for (; i + 1 < n; i += 2) {
    const __m128d a = _mm_loadu_pd(&polygon[i].x), b = _mm_loadu_pd(&polygon[i + 1].x);
    lo0 = _mm_min_pd(lo0, a); hi0 = _mm_max_pd(hi0, a);
    lo1 = _mm_min_pd(lo1, b); hi1 = _mm_max_pd(hi1, b);
  }
  if (i < n) {
    const __m128d a = _mm_loadu_pd(&polygon[i].x);
    lo0 = _mm_min_pd(lo0, a); hi0 = _mm_max_pd(hi0, a);
  }
  alignas(16) double lo[2], hi[2];
  _mm_store_pd(lo, _mm_min_pd(lo0, lo1));
  _mm_store_pd(hi, _mm_max_pd(hi0, hi1));
  box = {lo[0], lo[1], hi[0], hi[1]};
#else
  box = {polygon[0].x, polygon[0].y, polygon[0].x, polygon[0].y};
  for (std::size_t i = 1; i < n; ++i) {
    box.min_x = std::min(box.min_x, polygon[i].x); box.max_x = std::max(box.max_x, polygon[i].x);
    box.min_y = std::min(box.min_y, polygon[i].y); box.max_y = std::max(box.max_y, polygon[i].y);
  }
#endif
  return box;
}

namespace {

// Calls fn(i, j) for each pair of non-adjacent edges i < j that cross properly, in no
// particular order, until fn returns true. Uniform grid over the bounding box; cell
// size from the mean edge length so each edge touches few cells. Pairs are tested
// once, from the cell holding the lower corner of their bounding-box overlap.
template <typename Fn>
void forEachProperCrossing(const Polygon& polygon, Fn&& fn) {
  const int n = static_cast<int>(polygon.size());
  if (n < 4) return;
  const Box box = boundingBox(polygon);
  const double min_x = box.min_x, min_y = box.min_y, max_x = box.max_x, max_y = box.max_y;
  double cell = std::max(perimeter(polygon) / n * 2.0, 1e-9);
  const double span = std::max(max_x - min_x, max_y - min_y);
  cell = std::max(cell, span / 1024.0);  // bounds the grid size
  // Cells no smaller than fit the dense grid below: a curve flattened into short edges
  // would otherwise spread over a sparse grid of many empty cells, and sorting its
  // entries costs more than the few more pairs each larger cell tests. (Any grid
  // reports the same pairs.)
  const double limit = 8.0 * n + 64.0, w = max_x - min_x, h = max_y - min_y;
  if ((w / cell + 1.0) * (h / cell + 1.0) > limit) {
    // The cell side where (w / cell + 1) (h / cell + 1) = limit, a little wider.
    const double per = w * h > 0.0 ? (std::sqrt((w + h) * (w + h) + 4.0 * w * h * (limit - 1.0)) - (w + h)) / (2.0 * w * h)
                                    : (limit - 1.0) / (w + h);
    cell = std::max(cell, 1.001 / per);
  }
  // One function places edges in cells and picks the cell that reports a pair, so any
  // monotone one keeps every pair whose boxes meet (the only ones segmentsCrossProperly
  // accepts) reported exactly once: a product, not a division.
  const double per_cell = 1.0 / cell;
  auto cellOf = [&](double v, double lo) { return static_cast<std::int64_t>((v - lo) * per_cell); };
  const std::int64_t columns = cellOf(max_x, min_x) + 1;
  const std::int64_t rows = cellOf(max_y, min_y) + 1;
  // Each cell's edges ascending, as they are listed. Small grids (the usual case: a
  // few hundred cells for a few hundred edges) by counting sort into dense cells,
  // others by sorting (cell, edge) entries, never a hash map of vectors.
  auto edgeCells = [&](int i, auto&& add) {
    const Vec2 a = polygon[i], b = polygon[i + 1 < n ? i + 1 : 0];
    for (std::int64_t cy = cellOf(std::min(a.y, b.y), min_y); cy <= cellOf(std::max(a.y, b.y), min_y); ++cy)
      for (std::int64_t cx = cellOf(std::min(a.x, b.x), min_x); cx <= cellOf(std::max(a.x, b.x), min_x); ++cx)
        add(cy * columns + cx);
  };
  // Tests the pairs of one cell's edges; true when fn asked to stop.
  auto testCell = [&](std::int64_t key, const int* edges, std::size_t count) {
    const std::int64_t cy = key / columns, cx = key % columns;
    for (std::size_t u = 0; u < count; ++u) {
      for (std::size_t v = u + 1; v < count; ++v) {
        const int i = edges[u], j = edges[v];
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
        const Vec2 a = polygon[i], b = polygon[i + 1 < n ? i + 1 : 0], c = polygon[j], d = polygon[j + 1 < n ? j + 1 : 0];
        const double lo_x = std::max(std::min(a.x, b.x), std::min(c.x, d.x));
        const double lo_y = std::max(std::min(a.y, b.y), std::min(c.y, d.y));
        if (cellOf(lo_x, min_x) != cx || cellOf(lo_y, min_y) != cy) continue;  // reported by another cell
        if (segmentsCrossProperly(a, b, c, d) && fn(i, j)) return true;
      }
    }
    return false;
  };
  if (columns * rows <= 8 * static_cast<std::int64_t>(n) + 64) {
    detail::CellBuckets cells;
    cells.fill(static_cast<std::size_t>(columns * rows), n, edgeCells);
    const int* const start = cells.start.data();
    for (std::int64_t key = 0; key < columns * rows; ++key)
      if (start[key + 1] - start[key] > 1 && testCell(key, cells.items.data() + start[key], start[key + 1] - start[key]))
        return;
    return;
  }
  struct Entry {
    std::int64_t key;
    int edge;
  };
  std::vector<Entry> entries;
  entries.reserve(2 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) edgeCells(i, [&](std::int64_t key) { entries.push_back({key, i}); });
  std::sort(entries.begin(), entries.end(),
            [](const Entry& l, const Entry& r) { return l.key != r.key ? l.key < r.key : l.edge < r.edge; });
  std::vector<int> edges;
  for (std::size_t first = 0; first < entries.size();) {
    std::size_t last = first + 1;
    while (last < entries.size() && entries[last].key == entries[first].key) ++last;
    edges.clear();
    for (std::size_t k = first; k < last; ++k) edges.push_back(entries[k].edge);
    if (testCell(entries[first].key, edges.data(), edges.size())) return;
    first = last;
  }
}

}  // namespace

std::vector<Crossing> findProperCrossings(const Polygon& polygon) {
  std::vector<Crossing> result;
  forEachProperCrossing(polygon, [&](int i, int j) {
    result.push_back({i, j});
    return false;
  });
  std::sort(result.begin(), result.end(),
            [](Crossing l, Crossing r) { return l.edge_a != r.edge_a ? l.edge_a < r.edge_a : l.edge_b < r.edge_b; });
  return result;
}

bool isSimple(const Polygon& polygon) {
  bool simple = true;
  forEachProperCrossing(polygon, [&](int, int) {
    simple = false;
    return true;  // one is enough
  });
  return simple;
}

}  // namespace tutrace
