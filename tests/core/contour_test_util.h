// Test helpers for the contour, raster and metrics tests: synthetic masks with known
// geometry, a reference cleaner, and brute-force geometric checks.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "tutrace/bitmask.h"
#include "tutrace/geometry.h"

namespace tutrace::testutil {

inline BitMask maskFrom(int width, int height, const std::function<bool(int, int)>& inside) {
  BitMask mask(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (inside(x, y)) mask.set(x, y);
  return mask;
}

inline BitMask rectangleMask(int width, int height, int x0, int y0, int w, int h) {
  return maskFrom(width, height, [=](int x, int y) { return x >= x0 && x < x0 + w && y >= y0 && y < y0 + h; });
}

// Pixels whose centre is within r of (cx, cy).
inline BitMask diskMask(int width, int height, double cx, double cy, double r) {
  return maskFrom(width, height, [=](int x, int y) { return std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= r; });
}

// Reference cleaning: the 8-connected component of the first foreground pixel in raster
// order, with the 4-connected background components not touching the border filled.
inline BitMask cleanReference(const BitMask& mask) {
  const int w = mask.width(), h = mask.height();
  BitMask out(w, h);
  std::vector<int> stack;
  int first = -1;
  for (int i = 0; i < w * h && first < 0; ++i)
    if (mask.get(i % w, i / w)) first = i;
  if (first < 0) return out;
  stack.push_back(first);
  out.set(first % w, first / w);
  while (!stack.empty()) {
    int i = stack.back();
    stack.pop_back();
    int x = i % w, y = i / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (mask.get(x + dx, y + dy) && !out.get(x + dx, y + dy)) {
          out.set(x + dx, y + dy);
          stack.push_back((y + dy) * w + x + dx);
        }
  }
  // Background reachable (4-connected) from the border stays background.
  BitMask outside(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if ((x == 0 || y == 0 || x == w - 1 || y == h - 1) && !out.get(x, y) && !outside.get(x, y)) {
        outside.set(x, y);
        stack.push_back(y * w + x);
        while (!stack.empty()) {
          int i = stack.back();
          stack.pop_back();
          int px = i % w, py = i / w;
          const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
          for (auto& o : d) {
            int nx = px + o[0], ny = py + o[1];
            if (nx < 0 || ny < 0 || nx >= w || ny >= h || out.get(nx, ny) || outside.get(nx, ny)) continue;
            outside.set(nx, ny);
            stack.push_back(ny * w + nx);
          }
        }
      }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (!outside.get(x, y)) out.set(x, y);
  return out;
}

// A wobbly star-shaped blob (radius modulated by a few harmonics), cleaned.
inline BitMask randomBlob(int width, int height, double radius, unsigned seed, int harmonics = 5,
                          double amplitude = 0.12) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> amp, phase;
  for (int k = 0; k < harmonics; ++k) {
    amp.push_back(amplitude * unit(rng) / (1.0 + 0.3 * k));
    phase.push_back(6.283185307179586 * unit(rng));
  }
  const double cx = width * (0.4 + 0.2 * unit(rng)), cy = height * (0.4 + 0.2 * unit(rng));
  BitMask mask = maskFrom(width, height, [&](int x, int y) {
    double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
    double theta = std::atan2(dy, dx), r = radius;
    for (int k = 0; k < harmonics; ++k) r += radius * amp[k] * std::cos((k + 2) * theta + phase[k]);
    return std::hypot(dx, dy) <= r;
  });
  return cleanReference(mask);
}

// Distance from p to the closed polygon's outline.
inline double distanceToPolygon(Vec2 p, const Polygon& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
    best = std::min(best, pointSegmentDistance(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  return best;
}

// Points every `step` px along the closed polygon's outline.
inline std::vector<Vec2> sampleOutline(const Polygon& polygon, double step) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    int k = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    for (int s = 0; s < k; ++s) out.push_back(lerp(a, b, static_cast<double>(s) / k));
  }
  return out;
}

// Symmetric Hausdorff distance between two closed polylines, sampled every `step` px.
inline double hausdorff(const Polygon& a, const Polygon& b, double step = 0.05) {
  double h = 0.0;
  for (Vec2 p : sampleOutline(a, step)) h = std::max(h, distanceToPolygon(p, b));
  for (Vec2 p : sampleOutline(b, step)) h = std::max(h, distanceToPolygon(p, a));
  return h;
}

inline double maxEdge(const Polygon& polygon) {
  double m = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) m = std::max(m, distance(polygon[i], polygon[(i + 1) % polygon.size()]));
  return m;
}

// Brute force, stricter than isSimple: no two non-adjacent edges touch at all, adjacent
// edges only share their common vertex, and no edge has zero length.
inline bool strictlySimple(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  auto orient = [](Vec2 a, Vec2 b, Vec2 c) {
    double v = cross(b - a, c - a);
    return (v > 0.0) - (v < 0.0);
  };
  auto onSeg = [](Vec2 p, Vec2 a, Vec2 b) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
  };
  auto touch = [&](Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && onSeg(c, a, b)) || (o2 == 0 && onSeg(d, a, b)) || (o3 == 0 && onSeg(a, c, d)) ||
           (o4 == 0 && onSeg(b, c, d));
  };
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 a = polygon[i], b = polygon[(i + 1) % n];
    if (a == b) return false;
    // Adjacent edge (b, c): folding back onto (a, b) is a contact beyond the shared vertex.
    Vec2 c = polygon[(i + 2) % n];
    if (orient(a, b, c) == 0 && dot(a - b, c - b) > 0.0) return false;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (touch(a, b, polygon[j], polygon[(j + 1) % n])) return false;
    }
  }
  return true;
}

}  // namespace tutrace::testutil
