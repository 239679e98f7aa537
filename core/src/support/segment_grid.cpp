#include "support/segment_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tutrace::detail {

SegmentGrid::SegmentGrid(const Polygon& polygon, double cell) : polygon_(&polygon) {
  const int n = static_cast<int>(polygon.size());
  if (n == 0) return;
  const Box box = boundingBox(polygon);
  const double min_x = box.min_x, min_y = box.min_y, max_x = box.max_x, max_y = box.max_y;
  // A non-finite coordinate gives no grid (every query answers as for no edge) rather
  // than cell counts out of range.
  if (!std::isfinite(max_x - min_x) || !std::isfinite(max_y - min_y)) return;
  double side = cell > 0.0 ? cell : 2.0 * perimeter(polygon) / n;
  // At most kMaxCellsPerSide + 1 cells a side whatever the spread (CellRange is int16).
  side = std::max({side, (max_x - min_x) / kMaxCellsPerSide, (max_y - min_y) / kMaxCellsPerSide, 1e-6});
  grid_ = GridLayout(min_x, min_y, max_x, max_y, side);
  const std::int64_t columns = grid_.columns;
  // Each vertex's cell once; an edge's cells span its two ends' (a coordinate's cell is
  // monotone, so this is the cell range of the edge's bounding box).
  std::vector<std::int32_t> vertex_cell(2 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    vertex_cell[2 * i] = static_cast<std::int32_t>(grid_.column(polygon[i].x));
    vertex_cell[2 * i + 1] = static_cast<std::int32_t>(grid_.row(polygon[i].y));
  }
  edge_cells_.resize(n);
  double reach_x = 0.0, reach_y = 0.0;
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 < n ? i + 1 : 0;
    const Vec2 ab = polygon[j] - polygon[i];
    reach_x = std::max(reach_x, std::abs(ab.x));
    reach_y = std::max(reach_y, std::abs(ab.y));
    edge_cells_[i] = {static_cast<std::int16_t>(std::min(vertex_cell[2 * i], vertex_cell[2 * j])),
                      static_cast<std::int16_t>(std::min(vertex_cell[2 * i + 1], vertex_cell[2 * j + 1])),
                      static_cast<std::int16_t>(std::max(vertex_cell[2 * i], vertex_cell[2 * j])),
                      static_cast<std::int16_t>(std::max(vertex_cell[2 * i + 1], vertex_cell[2 * j + 1]))};
  }
  // The margin dwarfs any rounding in cell assignment or in the bound itself.
  reach_ = {reach_x + 1e-6 * (1.0 + grid_.cell), reach_y + 1e-6 * (1.0 + grid_.cell)};
  auto forCells = [&](int i, auto&& fn) {
    const CellRange& r = edge_cells_[i];
    if (r.x0 == r.x1 && r.y0 == r.y1) return fn(r.y0 * columns + r.x0);  // most edges
    for (std::int64_t cy = r.y0; cy <= r.y1; ++cy)
      for (std::int64_t cx = r.x0; cx <= r.x1; ++cx) fn(cy * columns + cx);
  };
  cells_.fill(grid_.cellCount(), n, forCells);
  computeDistanceBounds(vertex_cell);
}

// Blocks of kBoundBlock x kBoundBlock cells: a quarter of the cells to fill, for bounds
// only a few px looser (the floors they are checked against are mostly far larger).
// A block holding a boundary vertex is bounded by the vertex's farthest block corner
// (every point of the block is at most that far from it); an empty block by one step
// more than a neighbour. Propagated as a chamfer: along each row, then down and up over
// the rows from the three neighbours above (below), with steps rounded up so that float
// sums never drop below the true bound.
void SegmentGrid::computeDistanceBounds(const std::vector<std::int32_t>& vertex_cell) {
  const std::int64_t columns = grid_.columns, rows = grid_.rows;
  const std::size_t w = bound_columns_ = static_cast<std::size_t>((columns + kBoundBlock - 1) / kBoundBlock);
  const std::size_t h = static_cast<std::size_t>((rows + kBoundBlock - 1) / kBoundBlock);
  const double size = kBoundBlock * grid_.cell;
  bound_.assign(w * h, std::numeric_limits<float>::infinity());
  const Polygon& polygon = *polygon_;
  // Every fourth vertex: they are under a pixel apart, so hardly a block the boundary
  // crosses is missed (and one that were would only get a neighbour's looser bound).
  for (std::size_t i = 0; i < polygon.size(); i += 4) {
    const std::size_t bx = static_cast<std::size_t>(vertex_cell[2 * i] / kBoundBlock);
    const std::size_t by = static_cast<std::size_t>(vertex_cell[2 * i + 1] / kBoundBlock);
    const double x0 = grid_.min_x + static_cast<double>(bx) * size, y0 = grid_.min_y + static_cast<double>(by) * size;
    const double dx = std::max(std::abs(polygon[i].x - x0), std::abs(x0 + size - polygon[i].x));
    const double dy = std::max(std::abs(polygon[i].y - y0), std::abs(y0 + size - polygon[i].y));
    float& slot = bound_[by * w + bx];
    // The slack covers the float rounding and distanceTo's own (see distanceBound).
    slot = std::min(slot, static_cast<float>(std::sqrt(dx * dx + dy * dy) * (1.0 + 1e-6) + 1e-6));
  }
  const float step = static_cast<float>(size * 1.0001), diagonal = static_cast<float>(size * 1.4143);
  for (std::size_t by = 0; by < h; ++by) {
    float* row = bound_.data() + by * w;
    for (std::size_t bx = 1; bx < w; ++bx) row[bx] = std::min(row[bx], row[bx - 1] + step);
    for (std::size_t bx = w - 1; bx-- > 0;) row[bx] = std::min(row[bx], row[bx + 1] + step);
  }
  auto pass = [&](const float* from, float* to) {
    to[0] = std::min({to[0], from[0] + step, w > 1 ? from[1] + diagonal : to[0]});
    for (std::size_t bx = 1; bx + 1 < w; ++bx)
      to[bx] = std::min(std::min(to[bx], from[bx] + step), std::min(from[bx - 1], from[bx + 1]) + diagonal);
    if (w > 1) to[w - 1] = std::min({to[w - 1], from[w - 1] + step, from[w - 2] + diagonal});
  };
  float* map = bound_.data();
  for (std::size_t by = 1; by < h; ++by) pass(map + (by - 1) * w, map + by * w);
  for (std::size_t by = h - 1; by-- > 0;) pass(map + (by + 1) * w, map + by * w);
}

// Inline: the distance queries' innermost step (a call costs a fifth of it).
inline double SegmentGrid::squaredDistance(Vec2 p, int e) const {
  const Polygon& polygon = *polygon_;
  const Vec2 a = polygon[static_cast<std::size_t>(e)];
  const Vec2 ab = polygon[static_cast<std::size_t>(e) + 1 < polygon.size() ? static_cast<std::size_t>(e) + 1 : 0] - a;
  return segmentDistanceSquared(p, a, ab, squaredNorm(ab));
}

void SegmentGrid::candidates(Vec2 a, Vec2 b, std::vector<int>& r_edges) const {
  r_edges.clear();
  forEachCandidate(a, b, [&](int e) {
    r_edges.push_back(e);
    return false;
  });
}

bool SegmentGrid::crossesOutside(Vec2 a, Vec2 b, int skip_first, int skip_count) const {
  if (edge_cells_.empty()) return false;
  const Polygon& polygon = *polygon_;
  const int n = static_cast<int>(polygon.size());
  skip_first = (skip_first % n + n) % n;
  const std::int64_t columns = grid_.columns;
  // Straight over the box's cells, without de-duplication: an edge met twice gets the
  // same answer twice, which is cheaper than finding out it was seen.
  const std::int64_t x0 = grid_.column(std::min(a.x, b.x)), x1 = grid_.column(std::max(a.x, b.x));
  const std::int64_t y0 = grid_.row(std::min(a.y, b.y)), y1 = grid_.row(std::max(a.y, b.y));
  for (std::int64_t cy = y0; cy <= y1; ++cy)
    for (std::int64_t c = cy * columns + x0, end = cy * columns + x1; c <= end; ++c)
      for (int k = cells_.start[c]; k < cells_.start[c + 1]; ++k) {
        const int e = cells_.items[k];
        int offset = e - skip_first;  // both in [0, n): one wrap at most
        if (offset < 0) offset += n;
        if (offset < skip_count) continue;
        if (segmentsCrossProperly(a, b, polygon[e], polygon[e + 1 < n ? e + 1 : 0])) return true;
      }
  return false;
}

void SegmentGrid::fanCrossesOutside(int u, int max_step, char* r_crosses) const {
  const int chords = max_step - 1;
  if (edge_cells_.empty() || chords <= 0) return;
  const Polygon& polygon = *polygon_;
  const int n = static_cast<int>(polygon.size());
  u = (u % n + n) % n;
  constexpr int kMaxChords = 64;  // on the stack; spatial pruning asks for l_max - 1 (4 by default)
  if (chords > kMaxChords) {
    for (int s = 2; s <= max_step; ++s)
      if (!r_crosses[s - 2]) r_crosses[s - 2] = crossesOutside(polygon[u], polygon[(u + s) % n], u, s);
    return;
  }
  // Each edge registered in a cell of the open chords' joint box is met once (from the
  // top-left cell it shares with it) and tested against each open chord whose bounding
  // box its own meets, as segmentsCrossProperly requires: an edge crossesOutside() would
  // find crossing a chord meets that chord's box, so its cells meet the joint box.
  struct Chord {
    Vec2 b;
    double min_x, min_y, max_x, max_y;
  };
  Chord chord[kMaxChords];
  const Vec2 a = polygon[u];
  double all_min_x = a.x, all_min_y = a.y, all_max_x = a.x, all_max_y = a.y;
  int open = 0;  // chords not yet known to cross
  for (int s = 2; s <= max_step; ++s) {
    if (r_crosses[s - 2]) continue;
    ++open;
    const Vec2 b = polygon[(u + s) % n];
    chord[s - 2] = {b, std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
    all_min_x = std::min(all_min_x, b.x); all_max_x = std::max(all_max_x, b.x);
    all_min_y = std::min(all_min_y, b.y); all_max_y = std::max(all_max_y, b.y);
  }
  if (open == 0) return;
  const std::int64_t columns = grid_.columns;
  const std::int64_t x0 = grid_.column(all_min_x), x1 = grid_.column(all_max_x);
  const std::int64_t y0 = grid_.row(all_min_y), y1 = grid_.row(all_max_y);
  for (std::int64_t cy = y0; cy <= y1; ++cy)
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      const std::int64_t c = cy * columns + cx;
      for (int k = cells_.start[c]; k < cells_.start[c + 1]; ++k) {
        const int e = cells_.items[k];
        const CellRange& r = edge_cells_[e];
        if (std::max<std::int64_t>(r.x0, x0) != cx || std::max<std::int64_t>(r.y0, y0) != cy) continue;  // met before
        int offset = e - u;  // both in [0, n): one wrap at most
        if (offset < 0) offset += n;
        if (offset < 2) continue;  // replaced by every chord
        const Vec2 p = polygon[e], q = polygon[e + 1 < n ? e + 1 : 0];
        const double min_x = std::min(p.x, q.x), max_x = std::max(p.x, q.x);
        const double min_y = std::min(p.y, q.y), max_y = std::max(p.y, q.y);
        if (max_x < all_min_x || min_x > all_max_x || max_y < all_min_y || min_y > all_max_y) continue;
        for (int i = 0, last = std::min(chords, offset - 1); i < last; ++i) {
          const Chord& h = chord[i];
          if (r_crosses[i] || max_x < h.min_x || min_x > h.max_x || max_y < h.min_y || min_y > h.max_y) continue;
          if (segmentsCrossProperly(a, h.b, p, q)) {
            r_crosses[i] = 1;
            if (--open == 0) return;
          }
        }
      }
    }
}

double SegmentGrid::distanceTo(Vec2 p, double floor) const {
  double best = std::numeric_limits<double>::infinity();  // squared until the end
  if (edge_cells_.empty()) return best;
  const double floor2 = floor < 0.0 ? -1.0 : floor * floor;
  const std::int64_t columns = grid_.columns, rows = grid_.rows;
  const std::int64_t px = grid_.column(p.x), py = grid_.row(p.y);
  // Cells are visited ring by ring in a fixed order, and the search returns at the
  // first edge within the floor, so the answer depends on that order. A cell is skipped
  // only when none of its edges could lower `best` (nor, best being above the floor,
  // end the search): its edges meet it, so they lie within it grown by reach_, and the
  // squared distance from p to that box bounds theirs from below.
  auto gap = [](double lo, double hi, double v) {
    const double d = std::max({0.0, lo - v, v - hi});
    return d * d;
  };
  auto rowGap = [&](std::int64_t cy) {
    const double lo = grid_.min_y + static_cast<double>(cy) * grid_.cell;
    return gap(lo - reach_.y, lo + grid_.cell + reach_.y, p.y);
  };
  auto columnGap = [&](std::int64_t cx) {
    const double lo = grid_.min_x + static_cast<double>(cx) * grid_.cell;
    return gap(lo - reach_.x, lo + grid_.cell + reach_.x, p.x);
  };
  // Scans cell (cx, cy) whose row gap is dy2; true when the floor ends the search.
  auto visit = [&](std::int64_t cx, std::int64_t cy, double dy2) {
    const std::int64_t c = cy * columns + cx;
    const int end = cells_.start[c + 1];
    int k = cells_.start[c];
    if (k == end || columnGap(cx) + dy2 > best) return false;
    for (; k < end; ++k) {
      best = std::min(best, squaredDistance(p, cells_.items[k]));
      if (best <= floor2) return true;
    }
    return false;
  };
  // Once the rings up to r are scanned, an edge not seen yet meets none of their cells,
  // so it lies beyond the border of their block (within the grid: there are no cells
  // past it) and is at least as far from p as that border; `best` is then final. For p
  // outside the grid (its cell clamped) the ring bound of the loop below holds instead.
  const bool inside = p.x >= grid_.min_x && p.x < grid_.min_x + static_cast<double>(columns) * grid_.cell && p.y >= grid_.min_y &&
                      p.y < grid_.min_y + static_cast<double>(rows) * grid_.cell;
  auto cleared = [&](std::int64_t r) {  // squared, or -1 when p is outside
    if (!inside) return -1.0;
    double d = std::numeric_limits<double>::infinity();
    if (px - r > 0) d = std::min(d, p.x - (grid_.min_x + static_cast<double>(px - r) * grid_.cell));
    if (px + r + 1 < columns) d = std::min(d, grid_.min_x + static_cast<double>(px + r + 1) * grid_.cell - p.x);
    if (py - r > 0) d = std::min(d, p.y - (grid_.min_y + static_cast<double>(py - r) * grid_.cell));
    if (py + r + 1 < rows) d = std::min(d, grid_.min_y + static_cast<double>(py + r + 1) * grid_.cell - p.y);
    d -= 1e-9 * (1.0 + grid_.cell);  // far above any rounding of the cells or the distances
    return d > 0.0 ? d * d : 0.0;
  };
  // Ring 0, p's own cell, is always scanned, so no bound is worth computing for it.
  {
    const std::int64_t c = py * columns + px;
    for (int k = cells_.start[c]; k < cells_.start[c + 1]; ++k) {
      best = std::min(best, squaredDistance(p, cells_.items[k]));
      if (best <= floor2) return std::sqrt(best);
    }
  }
  // Ring 1, its eight cells in the same order as the general loop below.
  if (best <= cleared(0)) return std::sqrt(best);
  for (std::int64_t cy = std::max<std::int64_t>(py - 1, 0); cy <= std::min(py + 1, rows - 1); ++cy) {
    const std::int64_t base = cy * columns;
    const std::int64_t x0 = std::max<std::int64_t>(px - 1, 0), x1 = std::min(px + 1, columns - 1);
    if (cells_.start[base + x0] == cells_.start[base + x1 + 1]) continue;
    const double dy2 = rowGap(cy);
    if (dy2 > best) continue;
    for (std::int64_t cx = x0; cx <= x1; ++cx)
      if ((cx != px || cy != py) && visit(cx, cy, dy2)) return std::sqrt(best);
  }
  const std::int64_t rings = std::max(columns, rows);
  for (std::int64_t r = 2; r <= rings; ++r) {
    // Outside the grid: cells at Chebyshev ring r hold points at least (r - 1) * cell
    // away (clamping only moves p's cell towards every grid cell).
    const double ring = std::max(0.0, (static_cast<double>(r) - 1.0) * grid_.cell);
    if (best <= (inside ? cleared(r - 1) : ring * ring)) break;
    const std::int64_t x0 = std::max<std::int64_t>(px - r, 0), x1 = std::min(px + r, columns - 1);
    // A row's emptiness first, in O(1) per stretch of cells (the CSR starts are
    // non-decreasing, so equal starts at both ends of a stretch mean it is empty): far
    // queries cross many empty rings. The sides cell by cell, skipped whole when their
    // column is already farther than `best`. Rows in ascending order: the first, the
    // two sides, the last.
    auto scanRow = [&](std::int64_t cy) {
      const std::int64_t base = cy * columns;
      if (cells_.start[base + x0] == cells_.start[base + x1 + 1]) return false;
      const double dy2 = rowGap(cy);
      if (dy2 > best) return false;  // the whole row is too far
      for (std::int64_t cx = x0; cx <= x1; ++cx)
        if (visit(cx, cy, dy2)) return true;
      return false;
    };
    const std::int64_t left = px - r, right = px + r;
    const std::int64_t side0 = std::max<std::int64_t>(py - r + 1, 0), side1 = std::min(py + r - 1, rows - 1);
    if (py - r >= 0 && scanRow(py - r)) return std::sqrt(best);
    // The sides: a column as far as `best` or beyond holds nothing nearer.
    const bool left_open = left >= 0 && columnGap(left) <= best, right_open = right < columns && columnGap(right) <= best;
    if (left_open || right_open)
      for (std::int64_t cy = side0; cy <= side1; ++cy) {
        const std::int64_t base = cy * columns;
        const bool has_left = left_open && cells_.start[base + left] != cells_.start[base + left + 1];
        const bool has_right = right_open && cells_.start[base + right] != cells_.start[base + right + 1];
        if (!has_left && !has_right) continue;
        const double dy2 = rowGap(cy);
        if (dy2 > best) continue;
        if (has_left && visit(left, cy, dy2)) return std::sqrt(best);
        if (has_right && visit(right, cy, dy2)) return std::sqrt(best);
      }
    if (py + r < rows && scanRow(py + r)) return std::sqrt(best);
  }
  return std::sqrt(best);
}

}  // namespace tutrace::detail
