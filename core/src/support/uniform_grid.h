// Private: what the core's uniform grids share, square cells of one side over a box
// (row-major) and items bucketed into the cells they cover, each cell's items in
// ascending order. The boundary index (segment_grid.h), the nearest-point index (knn.h)
// and the decimator's edge grid (edge_grid.h) lay their cells out with GridLayout; the
// static ones, and the crossing search of geometry.cpp, bucket with CellBuckets. The
// ring searches stay with their indexes: KnnIndex2 stops at the k-th neighbour found,
// and SegmentGrid's visiting order is part of its floored distances.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "tutrace/geometry.h"

namespace tutrace::detail {

struct GridLayout {
  double min_x = 0.0, min_y = 0.0;  // the corner of cell (0, 0)
  double cell = 1.0;                // side
  int columns = 0, rows = 0;

  GridLayout() = default;
  // The cells over [min_x, max_x] x [min_y, max_y] (finite, max >= min, at most INT_MAX
  // cells a side): cellsOver(extent) of them each way.
  GridLayout(double min_x_, double min_y_, double max_x, double max_y, double cell_)
      : min_x(min_x_), min_y(min_y_), cell(cell_), columns(cellsOver(max_x - min_x_, cell_)),
        rows(cellsOver(max_y - min_y_, cell_)), last_column_(columns - 1), last_row_(rows - 1) {}
  static int cellsOver(double extent, double cell) { return static_cast<int>(std::floor(extent / cell)) + 1; }

  std::size_t cellCount() const { return static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows); }
  // floor((x - min_x) / cell) clamped to the grid (0 for NaN). Clamped before the
  // conversion, so any x converts safely; in range, floor is truncation.
  int column(double x) const { return clampedCell((x - min_x) / cell, last_column_); }
  int row(double y) const { return clampedCell((y - min_y) / cell, last_row_); }

  // Calls f(cell index) for the cells under the box of [a, b], row by row; stops and
  // returns true as soon as f does.
  template <class F>
  bool anyCellUnder(Vec2 a, Vec2 b, F f) const {
    const int c0 = column(std::min(a.x, b.x)), c1 = column(std::max(a.x, b.x));
    const int r0 = row(std::min(a.y, b.y)), r1 = row(std::max(a.y, b.y));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (f(r * columns + c)) return true;
    return false;
  }

 private:
  // std::max(0.0, q) is 0 for a NaN q. Branchless: about every query computes cells.
  static int clampedCell(double q, double last) { return static_cast<int>(std::min(last, std::max(0.0, q))); }
  double last_column_ = 0.0, last_row_ = 0.0;  // the highest cell indices
};

// Items 0 .. count - 1 by cell, in CSR form: cell c holds items[start[c], start[c + 1]),
// ascending.
struct CellBuckets {
  std::vector<int> start;  // [cells + 1]
  std::vector<int> items;

  // forCells(i, add) calls add(c) once for each cell c that item i covers.
  template <class ForCells>
  void fill(std::size_t cells, int count, ForCells&& forCells) {
    // Counting sort. Counts go to each cell's end; filling backwards then moves every end
    // to its cell's start and keeps each cell's items ascending.
    start.assign(cells + 1, 0);
    for (int i = 0; i < count; ++i) forCells(i, [&](std::size_t c) { ++start[c]; });
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    items.resize(static_cast<std::size_t>(start.back()));
    for (int i = count - 1; i >= 0; --i)
      forCells(i, [&](std::size_t c) { items[static_cast<std::size_t>(--start[c])] = i; });
  }
};

}  // namespace tutrace::detail
