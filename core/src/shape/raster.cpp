// Scanline rasterization of a closed polygon, even-odd rule, sampled at pixel centres.
#include "tutrace/raster.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tutrace {

BitMask rasterizePolygon(const Polygon& polygon, int width, int height) {
  BitMask mask(std::max(width, 0), std::max(height, 0));
  const std::size_t n = polygon.size();
  if (n < 3 || mask.empty()) return mask;

  // One (row, x) crossing per edge and pixel-centre row it spans. Half-open rule on y:
  // an edge covers the centre rows y = j + 0.5 with y_min <= y < y_max, so a vertex lying
  // exactly on a centre row is counted once when the boundary passes through it and
  // zero or two times at a local extremum; horizontal edges never count.
  std::vector<std::pair<int, double>> crossings;
  crossings.reserve(n * 4);
  for (std::size_t k = 0; k < n; ++k) {
    Vec2 a = polygon[k], b = polygon[(k + 1) % n];
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) continue;
    if (a.y == b.y) continue;
    if (a.y > b.y) std::swap(a, b);
    // Rows j with a.y <= j + 0.5 < b.y, clipped to the image.
    const double first = std::max(std::ceil(a.y - 0.5), 0.0);
    const double last = std::min(std::ceil(b.y - 0.5) - 1.0, static_cast<double>(height - 1));
    const double slope = (b.x - a.x) / (b.y - a.y);
    for (double j = first; j <= last; j += 1.0) {
      const double y = j + 0.5;
      crossings.emplace_back(static_cast<int>(j), a.x + (y - a.y) * slope);
    }
  }
  std::sort(crossings.begin(), crossings.end());

  // Within a row, the crossings pair up (even-odd); fill centres x = i + 0.5 in [x0, x1).
  for (std::size_t k = 0; k + 1 < crossings.size();) {
    const int row = crossings[k].first;
    if (crossings[k + 1].first != row) {  // cannot happen for a closed polygon; be safe
      ++k;
      continue;
    }
    const double x0 = crossings[k].second, x1 = crossings[k + 1].second;
    const double lo = std::max(std::ceil(x0 - 0.5), 0.0);
    const double hi = std::min(std::ceil(x1 - 0.5) - 1.0, static_cast<double>(width - 1));
    if (lo <= hi) mask.setSpan(row, static_cast<int>(lo), static_cast<int>(hi) + 1);  // both within [0, width)
    k += 2;
  }
  return mask;
}

}  // namespace tutrace
