#include "tutrace/geometry.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace tutrace {

double pointSegmentDistanceSquared(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = squaredNorm(ab);
  if (len2 <= 0.0) return squaredNorm(p - a);
  const double t = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return squaredNorm(p - (a + t * ab));
}

namespace {
int orientationSign(Vec2 a, Vec2 b, Vec2 c) {
  double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}
}  // namespace

bool segmentsCrossProperly(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  int o1 = orientationSign(a, b, c);
  int o2 = orientationSign(a, b, d);
  int o3 = orientationSign(c, d, a);
  int o4 = orientationSign(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

double signedArea(const Polygon& polygon) {
  double sum = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) sum += cross(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * sum;
}

double perimeter(const Polygon& polygon) {
  double sum = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) sum += distance(polygon[i], polygon[(i + 1) % n]);
  return sum;
}

std::vector<Crossing> findProperCrossings(const Polygon& polygon) {
  std::vector<Crossing> result;
  const int n = static_cast<int>(polygon.size());
  if (n < 4) return result;
  // Uniform grid over the bounding box; cell size from the mean edge length so each
  // edge touches few cells. Pairs are tested once, from the cell holding the lower
  // corner of their bounding-box overlap.
  double min_x = polygon[0].x, max_x = min_x, min_y = polygon[0].y, max_y = min_y;
  for (Vec2 p : polygon) {
    min_x = std::min(min_x, p.x); max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y); max_y = std::max(max_y, p.y);
  }
  double cell = std::max(perimeter(polygon) / n * 2.0, 1e-9);
  const double span = std::max(max_x - min_x, max_y - min_y);
  cell = std::max(cell, span / 1024.0);  // bounds the grid size
  auto cellOf = [&](double v, double lo) { return static_cast<std::int64_t>((v - lo) / cell); };
  const std::int64_t columns = cellOf(max_x, min_x) + 1;
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  for (int i = 0; i < n; ++i) {
    Vec2 a = polygon[i], b = polygon[(i + 1) % n];
    for (std::int64_t cy = cellOf(std::min(a.y, b.y), min_y); cy <= cellOf(std::max(a.y, b.y), min_y); ++cy)
      for (std::int64_t cx = cellOf(std::min(a.x, b.x), min_x); cx <= cellOf(std::max(a.x, b.x), min_x); ++cx)
        grid[cy * columns + cx].push_back(i);
  }
  for (auto& [key, edges] : grid) {
    const std::int64_t cy = key / columns, cx = key % columns;
    for (std::size_t u = 0; u < edges.size(); ++u) {
      for (std::size_t v = u + 1; v < edges.size(); ++v) {
        int i = std::min(edges[u], edges[v]), j = std::max(edges[u], edges[v]);
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
        Vec2 a = polygon[i], b = polygon[(i + 1) % n], c = polygon[j], d = polygon[(j + 1) % n];
        double lo_x = std::max(std::min(a.x, b.x), std::min(c.x, d.x));
        double lo_y = std::max(std::min(a.y, b.y), std::min(c.y, d.y));
        if (cellOf(lo_x, min_x) != cx || cellOf(lo_y, min_y) != cy) continue;  // reported by another cell
        if (segmentsCrossProperly(a, b, c, d)) result.push_back({i, j});
      }
    }
  }
  std::sort(result.begin(), result.end(),
            [](Crossing l, Crossing r) { return l.edge_a != r.edge_a ? l.edge_a < r.edge_a : l.edge_b < r.edge_b; });
  return result;
}

bool isSimple(const Polygon& polygon) { return findProperCrossings(polygon).empty(); }

}  // namespace tutrace
